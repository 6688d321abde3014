// Frames for the video export (ui/video.js): the 3D view drawn now, at a chosen size, for one frame
// index, with where each shown name lands in that picture. Contract: begin(shown) sizes the drawing
// buffer to width x height at pixel ratio 1 and puts canvas `shown` (the video's frame as it is
// encoded) in the view's place; draw(i) poses frame i and draws it synchronously (read the canvas
// before yielding); end() gives the view its own size, pose and picture back.
import * as THREE from 'three';
import { anchorOf, obstacleBoxes } from './labels.js';

// The look of a label element, read once from the page's CSS (names are text, never HTML).
function styleOf(el) {
  const cs = getComputedStyle(el);
  const stale = el.classList.contains('stale');
  return {
    kind: ['body', 'marker', 'axis', 'tick'].find((k) => el.classList.contains(k)) ?? 'tick',
    text: el.textContent + (stale && el.classList.contains('body') ? ' · not tracked' : ''),
    color: cs.color,
    border: cs.borderTopColor,
    fontSize: Number.parseFloat(cs.fontSize) || 13,
    fontWeight: cs.fontWeight || '400',
    anchor: anchorOf(cs.translate),
    stale,
  };
}

// view: scene/view.js; labels: scene/labels.js; pose(i): sets the content (and a follow) to frame
// i without drawing; restore(): the view back at the playhead's frame.
export function createVideoFrames(view, labels, { width, height, pose, restore }) {
  const { renderer } = view;
  const camera = new THREE.PerspectiveCamera();
  const v = new THREE.Vector3();
  const looks = new Map(); // label -> styleOf(label.el), read at first sight
  let saved = null;
  let shownCanvas = null; // the canvas shown in the view's place while frames are drawn

  function names() {
    const out = [];
    for (const l of labels.entries()) {
      if (!l.visible) continue;
      v.copy(l.position).project(camera);
      if (v.z > 1 || v.z < -1 || Math.abs(v.x) > 1.2 || Math.abs(v.y) > 1.2) continue;
      let look = looks.get(l);
      if (!look) looks.set(l, (look = styleOf(l.el)));
      // Being stale changes over time: read it each frame.
      const stale = l.el.classList.contains('stale');
      if (stale !== look.stale) looks.set(l, (look = styleOf(l.el)));
      out.push({ ...look, x: ((v.x + 1) / 2) * width, y: ((1 - v.y) / 2) * height, dx: l.dx, dy: l.dy, declutter: l.declutter, background: l.background, stack: l.stack });
    }
    out.keepOff = obstacleBoxes(labels.obstacles(), camera, width, height); // the bodies ticks keep off
    return out;
  }

  return {
    width,
    height,
    canvas: renderer.domElement,
    // shown: a canvas of the video's frames (names and time on them) to show meanwhile, or null.
    begin(shown = null) {
      saved = { ratio: renderer.getPixelRatio(), size: renderer.getSize(new THREE.Vector2()) };
      renderer.setPixelRatio(1);
      renderer.setSize(width, height, false);
      // The canvas would show the video's frames stretched to the view, and the names stay where
      // the view last drew them: both are hidden, and `shown` is drawn in their place at the
      // video's proportions (video.css), so the view behind the dialog shows what is encoded.
      renderer.domElement.parentElement?.classList.add('video-exporting');
      if (shown) {
        shown.classList.add('video-shown');
        renderer.domElement.after(shown); // under the toolbar and notices, as the canvas is
        shownCanvas = shown;
      }
    },
    // Frame i drawn into `canvas` now; returns the names shown, in output pixels:
    // [{ text, kind, color, border, fontSize, fontWeight, anchor, x, y, dx, dy, declutter, background, stack }],
    // with keepOff: the boxes background names keep out of (the bodies).
    draw(i) {
      if (renderer.domElement.width !== width || renderer.domElement.height !== height) {
        renderer.setPixelRatio(1); // the view was resized meanwhile
        renderer.setSize(width, height, false);
      }
      pose(i);
      camera.copy(view.camera);
      camera.clearViewOffset(); // the toolbar is not in the video
      camera.aspect = width / height;
      camera.updateProjectionMatrix();
      renderer.render(view.scene, camera);
      return names();
    },
    end() {
      if (!saved) return;
      renderer.setPixelRatio(saved.ratio);
      renderer.setSize(saved.size.x, saved.size.y, false);
      saved = null;
      renderer.domElement.parentElement?.classList.remove('video-exporting');
      shownCanvas?.remove();
      shownCanvas = null;
      view.resize();
      restore();
      view.render();
    },
  };
}
