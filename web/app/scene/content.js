// Everything the 3D view draws for one capture: the floor and axes sized to the data, the bodies
// and the markers. Built once when a capture opens; update(i) only writes into its buffers;
// detach() takes it out of the scene, dispose() releases it all (geometries, materials, labels).
import * as THREE from 'three';
import { createBodies } from './bodies.js';
import { buildAxes, buildGrid } from './grid.js';
import { createMarkers } from './markers.js';

const TRAIL_MAX_SECONDS = 10;
const TRAIL_MAX_SEGMENTS = 3000; // per body; longer windows are sampled with a stride
const SAMPLES_FOR_BOUNDS = 4000; // per item
export const DEFAULT_BOUNDS = new THREE.Box3(new THREE.Vector3(-1000, -1000, 0), new THREE.Vector3(1000, 1000, 1000));

// Bounds of every tracked position, sampled.
function dataBounds(capture) {
  const box = new THREE.Box3();
  const point = new THREE.Vector3();
  const items = [...(capture.bodies ?? []), ...(capture.markers ?? [])];
  for (const it of items) {
    const n = it.x.length;
    const stride = Math.max(1, Math.floor(n / SAMPLES_FOR_BOUNDS));
    for (let i = 0; i < n; i += stride) {
      if (!it.tracked[i]) continue;
      const x = it.x[i];
      const y = it.y[i];
      const z = it.z[i];
      if (Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)) box.expandByPoint(point.set(x, y, z));
    }
  }
  return box;
}

// model: the store's model; scene: the THREE.Scene to add to; viewWidth: the view's CSS width.
export function buildContent(model, { scene, labels, dotTexture, viewWidth }) {
  const capture = model.capture;
  const disposables = [];
  const root = new THREE.Group();
  scene.add(root);

  const box = dataBounds(capture);
  const bounds = box.isEmpty() ? DEFAULT_BOUNDS.clone() : box.clone();
  const grid = buildGrid(bounds, labels, disposables);
  root.add(grid.grid);
  // Frame the data together with the floor right under it, so the view shows where things
  // are, not only how they move.
  const frameBox = bounds.clone();
  const c = new THREE.Vector3();
  bounds.getCenter(c);
  frameBox.expandByPoint(new THREE.Vector3(c.x, c.y, grid.zFloor));
  root.add(buildAxes(bounds, grid, labels, disposables));

  // Body models: sized from the data, not from the file (it says nothing about the object).
  const size = new THREE.Vector3();
  bounds.getSize(size);
  const bodySize = Math.min(1500, Math.max(120, size.length() * 0.36)); // a glyph's size (scene/shapes.js)
  const frames = capture.time.length;
  const freq = model.frequency > 0 ? model.frequency : frames > 1 ? (frames - 1) / Math.max(1e-9, model.duration) : 100;
  const trailCapacity = Math.min(TRAIL_MAX_SEGMENTS, Math.ceil(TRAIL_MAX_SECONDS * freq) + 1);
  const common = { capture, root, labels, disposables };
  const bodies = createBodies({ ...common, items: model.items.filter((it) => it.type === 'body'), size: bodySize, trailCapacity });
  const markerItems = model.items.filter((it) => it.type === 'marker');
  const markers = markerItems.length
    ? createMarkers({ ...common, items: markerItems, pointSize: viewWidth < 600 ? 8 : 11, dotTexture, trailCapacity })
    : null;

  return {
    bounds,
    frameBox,
    scale: { step: grid.step, major: grid.major },
    update(i, settings) {
      bodies.update(i, settings, capture.time);
      markers?.update(i, settings, capture.time);
    },
    // Everything that can be pointed at at frame i: { item, x, y, z[, ghost] } (mm).
    pickables(i) {
      const out = [];
      bodies.pickables(i, out);
      markers?.pickables(i, out);
      return out;
    },
    // Writes where item `id` is at frame i into `out`; false when it is not drawn now.
    position(id, i, out) {
      const found = bodies.position(id, out);
      if (found !== null) return found;
      return markers?.position(id, i, out) ?? false;
    },
    bodies,
    describe: () => ({ ...bodies.describe(), markers: markers?.describe() ?? null }),
    detach: () => scene.remove(root),
    dispose() {
      scene.remove(root);
      for (const d of disposables) d.dispose();
      labels.clear();
    },
  };
}
