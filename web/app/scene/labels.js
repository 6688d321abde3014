// Names in the 3D view: DOM labels placed at projected world positions, text by textContent only.
// A label added with { declutter: true } shows only where it overlaps no label shown before it; one
// whose `first` is set (the selected or followed item's) is placed before all the others, and one
// added with { background: true } (a grid tick) after all the others, decluttered, and only where
// it lies wholly inside the view and clear of the obstacles (addObstacle: a body's glyph, as a
// sphere): ticks give way to names, axis letters and bodies, and are never cut. One added with
// { stack: true } (a body's name) always shows, moved up clear of the names before it where it
// can be (placeLabel). No label shows where it would fall under one of `overlays()` (the controls
// drawn over the view, such as the toolbar and the scale badge), so no name or tick is half
// covered. Each shown label is its own composited layer (will-change: transform in
// styles/viewport.css), moved by transform alone, and a style is written only when it changes:
// playing repaints no label.
import * as THREE from 'three';

// A label's widest, as its CSS (styles/viewport.css) has it: 24 of its ems and 45% of the view's
// width, its text cut with an ellipsis past that.
export const LABEL_MAX_EM = 24;
export const LABEL_MAX_SHARE = 0.45;

// "-50% -100%" (a label's CSS translate) as fractions of its box, [-0.5, -1].
export function anchorOf(translate) {
  const parts = String(translate || '').split(/\s+/).map((p) => (p.endsWith('%') ? Number.parseFloat(p) / 100 : 0));
  return [parts[0] || 0, parts[1] || 0];
}

const intersects = (a, b) => a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];

// A label's box at (x0, y0), w x h, with the margin kept between labels: [x0, y0, x1, y1].
const boxOf = (x0, y0, w, h) => [x0 - 2, y0 - 1, x0 + w + 2, y0 + h + 1];

// How many times a stacked label may move up to clear what is in its way.
const STACK_STEPS = 3;

// Where label l (its `background`, `declutter` and `stack`), with its box at (x0, y0), w x h,
// shows in a picture of width x height: the top of its box (y0, or higher for a stacked label),
// or null where it does not show. None shows where its box meets one of `zones` (the controls
// over the view); a background label shows only wholly inside the picture; a decluttered one only
// clear of the boxes in `placed`, which gets the box of each label that shows. A stacked one (a
// body's name, always shown) moves up to just above what is in its way, a name placed before it
// or a control, up to STACK_STEPS times, and where that finds no clear place it stays where it
// was, over the other names: two bodies side by side are both named. The view's rule and the
// video export's (ui/video.js).
export function placeLabel(l, x0, y0, w, h, width, height, placed, zones = []) {
  if (l.background && (x0 < 0 || y0 < 0 || x0 + w > width || y0 + h > height)) return null;
  const crowded = l.declutter || l.stack;
  for (let k = 0, top = y0; ; k++) {
    const box = boxOf(x0, top, w, h);
    const zone = zones.find((z) => intersects(box, z));
    const name = crowded && !zone ? placed.find((b) => intersects(box, b)) : undefined;
    if (!zone && !name) {
      placed.push(box);
      return top;
    }
    if (!l.stack || k === STACK_STEPS) break;
    top = (zone ?? name)[1] - h - 2; // the box's bottom (top + h + 1) a pixel above it
    if (top < 0) break; // not above the picture
  }
  if (!l.stack) return null;
  const box = boxOf(x0, y0, w, h);
  if (zones.some((z) => intersects(box, z))) return null;
  placed.push(box);
  return y0;
}

const ov = new THREE.Vector3(), edge = new THREE.Vector3(), right = new THREE.Vector3();

// The boxes ([x0, y0, x1, y1] in pixels of a width x height picture) that background labels keep
// out of: a square about each visible obstacle's projected disc, its radius measured along the
// camera's right (row 0 of the view matrix). The view's and the video export's.
export function obstacleBoxes(obstacles, camera, width, height) {
  const out = [];
  const m = camera.matrixWorldInverse.elements;
  right.set(m[0], m[4], m[8]).normalize();
  for (const o of obstacles) {
    if (!o.visible || !(o.radius > 0)) continue;
    ov.copy(o.position).project(camera);
    if (ov.z > 1 || ov.z < -1) continue;
    edge.copy(o.position).addScaledVector(right, o.radius).project(camera);
    const x = ((ov.x + 1) / 2) * width, y = ((1 - ov.y) / 2) * height;
    const r = Math.hypot(((edge.x - ov.x) / 2) * width, ((edge.y - ov.y) / 2) * height);
    out.push([x - r, y - r, x + r, y + r]);
  }
  return out;
}

// overlays(): the elements drawn over the view that labels keep out from (default none);
// onResize(): asks for a new frame once the layer or an overlay changed size, as the layout of
// the last one is then stale (the view shown again after a capture without 3D data).
export function createLabelLayer(parent, { overlays = () => [], onResize = () => {} } = {}) {
  const layer = document.createElement('div');
  layer.className = 'scene-labels';
  parent.appendChild(layer);
  const labels = new Set();
  const obstacles = new Set(); // { position, radius (mm), visible }: what ticks keep off
  const v = new THREE.Vector3();
  // The overlays' boxes ([x0, y0, x1, y1] in the layer's pixels), measured before a frame's first
  // write; and every label's size again: both change only when the layer or an overlay is resized
  // (a new window size, presentation mode's larger type, a longer scale text).
  let zones = null;
  let drawn = true; // whether the layer has a box (not while hidden, as during a video export)
  const observed = new WeakSet();
  const resized = typeof ResizeObserver === 'function' ? new ResizeObserver((entries) => {
    for (const e of entries) if (e.target === layer) drawn = e.contentRect.width > 0 && e.contentRect.height > 0;
    zones = null;
    for (const l of labels) l.sized = false;
    if (drawn) onResize();
  }) : null;
  resized?.observe(layer);
  function measureZones() {
    const origin = layer.getBoundingClientRect();
    zones = [];
    for (const el of overlays()) {
      if (resized && !observed.has(el)) {
        resized.observe(el);
        observed.add(el);
      }
      const r = el.getBoundingClientRect();
      if (r.width > 0 && r.height > 0) zones.push([r.left - origin.left, r.top - origin.top, r.right - origin.left, r.bottom - origin.top]);
    }
  }
  // Labels to be shown and not measured yet (new, or after a resize): shown, then measured
  // together, one layout for all. Sizes are read once: a label's text never changes.
  function measure() {
    if (!drawn) return;
    const fresh = [];
    for (const l of labels) if (l.visible && !l.sized) fresh.push(l);
    for (const l of fresh) l.el.style.display = '';
    for (const l of fresh) {
      l.sized = true;
      l.w = l.el.offsetWidth;
      l.h = l.el.offsetHeight;
      [l.ax, l.ay] = anchorOf(getComputedStyle(l.el).translate);
    }
  }
  return {
    add(text, className = '', { declutter = false, background = false, stack = false } = {}) {
      const el = document.createElement('span');
      el.className = `scene-label ${className}`;
      el.textContent = text;
      layer.appendChild(el);
      const label = { el, position: new THREE.Vector3(), visible: true, dx: 0, dy: 0, declutter: declutter || background, background, stack: stack && !declutter && !background, first: false, sized: false, w: 0, h: 0, ax: 0, ay: 0, at: '' };
      labels.add(label);
      return label;
    },
    remove(label) {
      label.el.remove();
      labels.delete(label);
    },
    // A sphere drawn in the view ({ position, radius in mm, visible }, set by the caller each
    // frame) that no background label (grid tick) covers.
    addObstacle() {
      const o = { position: new THREE.Vector3(), radius: 0, visible: false };
      obstacles.add(o);
      return o;
    },
    removeObstacle: (o) => obstacles.delete(o),
    // Every label ({ el, position, visible, dx, dy, declutter, background, stack }) and every
    // obstacle, for scene/video-frames.js.
    entries: () => labels,
    obstacles: () => obstacles,
    clear() {
      for (const l of labels) l.el.remove();
      labels.clear();
      obstacles.clear();
    },
    // The same layer with add(), addObstacle() and clear() of its own labels only (one capture's).
    scope() {
      const own = new Set();
      const ownObstacles = new Set();
      const layerApi = this;
      return {
        add(...a) {
          const l = layerApi.add(...a);
          own.add(l);
          return l;
        },
        addObstacle() {
          const o = layerApi.addObstacle();
          ownObstacles.add(o);
          return o;
        },
        remove(l) {
          own.delete(l);
          layerApi.remove(l);
        },
        clear() {
          for (const l of own) layerApi.remove(l);
          own.clear();
          for (const o of ownObstacles) layerApi.removeObstacle(o);
          ownObstacles.clear();
        },
      };
    },
    update(camera, width, height) {
      if (!zones) measureZones();
      measure();
      const placed = []; // boxes of the labels shown so far
      // The zones and, for background labels, the obstacles' boxes too.
      const behind = obstacles.size ? zones.concat(obstacleBoxes(obstacles, camera, width, height)) : zones;
      const hide = (l) => {
        if (l.el.style.display !== 'none') l.el.style.display = 'none';
      };
      const place = (l) => {
        if (!l.visible) return hide(l);
        v.copy(l.position).project(camera);
        if (v.z > 1 || v.z < -1 || Math.abs(v.x) > 1.2 || Math.abs(v.y) > 1.2) return hide(l);
        const x = ((v.x + 1) / 2) * width + l.dx;
        const y = ((1 - v.y) / 2) * height + l.dy;
        const x0 = x + l.ax * l.w, y0 = y + l.ay * l.h;
        const top = placeLabel(l, x0, y0, l.w, l.h, width, height, placed, l.background ? behind : zones);
        if (top === null) return hide(l);
        if (l.el.style.display !== '') l.el.style.display = '';
        const at = `translate(${x.toFixed(0)}px, ${(y + top - y0).toFixed(0)}px)`;
        if (at !== l.at) l.el.style.transform = l.at = at;
      };
      for (const l of labels) if (l.first) place(l);
      for (const l of labels) if (!l.first && !l.background) place(l);
      for (const l of labels) if (!l.first && l.background) place(l);
    },
  };
}
