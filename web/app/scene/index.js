// The 3D view: QTM's own frame as it is (right-handed, X forward, Y left, Z up, millimetres).
// Composes the drawing surface, the capture's content, names, pointing and framing; it draws on
// demand (playhead, camera or setting changes), and releases a capture's objects when replaced.
import { buildContent } from './content.js';
import { createFraming } from './framing.js';
import { createLabelLayer } from './labels.js';
import { createPicker } from './picking.js';
import { circleTexture } from './shapes.js';
import { unavailableScene } from './unavailable.js';
import { createVideoFrames } from './video-frames.js';
import { createView } from './view.js';
import { onThemeChange } from '../theme.js';

const DEFAULT_SCALE = { step: 100, major: 500 };

// About 90 lines: the composition of the parts and the store and playhead listeners that drive
// them, which share the current capture's content; each part's own work is in its module.
export function createScene(container, { store, playhead, onNotice }) {
  let labels = null;
  let picker = null;
  const view = createView(container, {
    afterRender() {
      labels.update(view.camera, view.width(), view.height());
      picker.refresh();
    },
  });
  if (!view) {
    onNotice?.('The 3D view needs WebGL2, which this browser does not provide; the plots still work.');
    return unavailableScene();
  }
  labels = createLabelLayer(container);
  const dotTexture = circleTexture();
  let content = null; // the open capture's objects (scene/content.js)
  let currentIndex = 0;
  picker = createPicker(container, view, { store, pickables: () => content?.pickables(currentIndex) ?? [] });
  const framing = createFraming(view, {
    store,
    followed: (out) => !!store.settings.follow && !!content && content.position(store.settings.follow, currentIndex, out),
  });

  function clear() {
    picker.clear();
    content?.dispose();
    content = null;
  }

  function build(model) {
    clear();
    view.resize(); // the layout may have just changed (a capture with or without 3D data)
    content = buildContent(model, { scene: view.scene, labels, dotTexture, viewWidth: view.width(), overlay: container });
    framing.setBounds(content.bounds, content.frameBox);
    fit();
    update(playhead.index);
  }

  // Poses for frame index i.
  function update(i) {
    if (!content) return;
    currentIndex = i;
    content.update(i, store.settings);
    framing.follow();
    view.requestRender();
  }

  const fit = () => framing.setView('home');
  view.canvas.addEventListener('dblclick', fit);

  const offCapture = store.on('capture', build);
  const offSettings = store.on('settings', (s, key) => {
    if (key === 'follow') framing.refollow();
    update(currentIndex);
  });
  const offTime = playhead.on('time', (i) => update(i));
  const offTheme = onThemeChange(() => update(currentIndex)); // trails fade into the background
  const offCamera = store.on('camera', (p, from) => {
    if (from !== 'scene') framing.applyPose(p);
  });

  return {
    available: true,
    canvas: view.canvas,
    fit,
    setView: framing.setView,
    requestRender: view.requestRender,
    render: view.render,
    camera: framing.pose,
    // Where a body's or segment's origin, a marker or a plate's centre of pressure is drawn now,
    // in client pixels ({ x, y }), or null when it is not drawn (untracked, behind the camera, no such item).
    screenPoint: picker.screenPoint,
    get scale() {
      return content?.scale ?? DEFAULT_SCALE;
    },
    snapshot: view.snapshot,
    captureStream: view.captureStream,
    // Frames drawn now at width x height for the video export (scene/video-frames.js).
    videoFrames: (width, height) =>
      createVideoFrames(view, labels, {
        width,
        height,
        pose: (i) => content && (content.update(i, store.settings), framing.follow()),
        restore: () => update(playhead.index),
      }),
    dispose() {
      offCapture();
      offSettings();
      offTime();
      offTheme();
      offCamera();
      clear();
      dotTexture.dispose();
      view.dispose();
    },
  };
}
