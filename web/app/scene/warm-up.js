// Shader programs of every kind of item, made while the page is idle after its first capture: a
// two-frame capture with a swarm of bodies (scene/bodies.js: their triads are lines), a marker, a
// skeleton segment and a force plate is built by the same code as any capture, drawn once, and
// kept (never shown again), so that its materials keep their programs alive and the first open of
// another kind (markers after the 6D demo) compiles none.
import { buildModel } from '../state/model.js';
import { givePlateLoad } from '../state/plate-load.js';
import { SWARM_FROM } from './bodies.js';
import { buildContent } from './content.js';
import { createLabelLayer } from './labels.js';

const FORCE = ['Force_X', 'Force_Y', 'Force_Z', 'Moment_X', 'Moment_Y', 'Moment_Z', 'COP_X', 'COP_Y', 'COP_Z'];

// Two frames 10 ms apart of one of each item kind (bodies: a swarm's), tracked, in the shape
// web/lib's reader gives.
export function warmCapture() {
  const f = (...v) => Float64Array.from(v);
  const tracked = () => Uint8Array.from([1, 1]);
  const identity = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  const angles = () => [f(0, 0), f(0, 0), f(0, 10)];
  return {
    kind: '6d',
    metadata: { frequency: 100, keys: [] },
    events: [],
    warnings: [],
    frame: Int32Array.from([1, 2]),
    time: f(0, 0.01),
    bodies: Array.from({ length: SWARM_FROM }, (_, n) => ({
      name: `body ${n}`, x: f(0, 10), y: f(300 * n, 300 * n), z: f(100, 100), residual: f(0, 0),
      angles: { names: ['Roll', 'Pitch', 'Yaw'], values: angles() },
      rotation: Float64Array.from([...identity, ...identity]), tracked: tracked(),
    })),
    markers: [{ name: 'marker', x: f(200, 210), y: f(0, 0), z: f(100, 100), type: null, tracked: tracked() }],
    channels: FORCE.map((name, k) => ({ name, values: f(k < 3 ? 100 : 0, k < 3 ? 100 : 0) })),
    segments: [
      {
        name: 'segment', x: f(-200, -190), y: f(0, 0), z: f(100, 100),
        quaternion: f(0, 0, 0, 1, 0, 0, 0, 1), tracked: tracked(), angles: { sequence: 'XYZ', values: angles() },
      },
    ],
    skeletonName: 'warm-up',
    forcePlates: [
      {
        name: 'plate', type: '', model: '', length: 600, width: 400, offset: [0, 0, 0], coordinates: 'lab',
        corners: [[300, 200, 0], [-300, 200, 0], [-300, -200, 0], [300, -200, 0]],
        force: [0, 1, 2], moment: [3, 4, 5], cop: [6, 7, 8],
      },
    ],
    typeNames: [],
  };
}

// Builds, draws and detaches the warm-up capture's content in view (scene/view.js) with names off
// the page; the caller redraws the view's own scene in the same task, so nothing of it is seen.
// Returns the content: keep it to keep the programs.
export function warmPrograms(view, { dotTexture }) {
  const capture = warmCapture();
  // Its plate loaded at both samples (the reaction, up), as the C++ would say of a longer capture.
  givePlateLoad(capture, capture.forcePlates[0], { baseline: { force: [0, 0, 0] }, sign: 1, contacts: [{ on: 0, off: 2 }] });
  const model = buildModel(capture, { name: 'warm-up' });
  const offPage = document.createElement('div');
  const content = buildContent(model, { scene: view.scene, labels: createLabelLayer(offPage), dotTexture, viewWidth: view.width(), overlay: offPage });
  content.update(1, { labels: true, trailSeconds: 1, selected: '', follow: '' });
  view.renderer.render(view.scene, view.camera);
  content.detach();
  return content;
}
