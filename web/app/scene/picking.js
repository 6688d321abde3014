// Pointing in the 3D view: the nearest drawn body origin or marker within a few pixels of the
// pointer (on screen, so a far marker is as easy to hit as a near one) gets a tooltip with its name
// and position; a click or tap on it selects and plots it (store.reveal), and the container gets a
// SCENE_PICKED event naming it, on every click, also on the item already selected (the selection
// itself does not change then, so the store says nothing). After each drawing the container gets a
// SCENE_DRAWN event, for what is kept beside an item as the view moves (ui/pick-actions.js).
import * as THREE from 'three';
import { fixed } from '../format.js';

const PICK_PX = 12;
const PICK_PX_TOUCH = 24;
const CLICK_MAX_PX = 5;
const CLICK_MAX_MS = 600;

const mm = (v) => fixed(v, 1, '', '–');

export const SCENE_DRAWN = 'scene-drawn';
export const SCENE_PICKED = 'scene-picked'; // a CustomEvent; detail: { id } of the item clicked

// The tooltip: name (user text: never HTML), position in mm, and a hint where it is not plotted
// (or, for a compared item with no match, that it has no plot here).
function createTip(container) {
  const tip = document.createElement('div');
  tip.className = 'scene-tip';
  tip.hidden = true;
  const name = document.createElement('strong');
  const pos = document.createElement('span');
  const hint = document.createElement('span');
  hint.className = 'scene-tip-hint';
  tip.append(name, pos, hint);
  container.appendChild(tip);
  return {
    el: tip,
    // Beside the item at (sx, sy) in canvas pixels, kept inside a view `width` wide.
    show(hovered, plotted, width) {
      name.textContent = hovered.item.label;
      pos.textContent = `${mm(hovered.x)}, ${mm(hovered.y)}, ${mm(hovered.z)} mm${hovered.stale ? ', last seen' : ''}`;
      const none = pickGroup(hovered.item) === null;
      hint.textContent = none ? 'not in the open capture' : plotted ? '' : 'click to plot';
      hint.hidden = plotted && !none;
      tip.hidden = false;
      const x = Math.min(hovered.sx + 14, width - tip.offsetWidth - 4);
      const y = Math.max(4, hovered.sy - tip.offsetHeight - 10);
      tip.style.transform = `translate(${Math.max(4, x).toFixed(0)}px, ${y.toFixed(0)}px)`;
    },
  };
}

// The plot group a click on an item shows: its own pickGroup (a force plate's force), else its
// position; null for an item with no plot (a compared item that matches none of the open capture's).
export const pickGroup = (item) => (item.pickGroup === undefined ? `${item.id}:position` : item.pickGroup);

// toScreen(x, y, z): a world point's position in canvas pixels ({ sx, sy }), null behind the camera.
function projector(camera, width, height) {
  const projected = new THREE.Vector3();
  return (x, y, z) => {
    projected.set(x, y, z).project(camera);
    if (projected.z < -1 || projected.z > 1) return null;
    return { sx: ((projected.x + 1) / 2) * width(), sy: ((1 - projected.y) / 2) * height() };
  };
}

// The point drawn nearest (px, py) within `radius` pixels, with its screen position; or null.
function nearest(points, toScreen, px, py, radius) {
  let best = null;
  let bestD = radius * radius;
  for (const p of points) {
    const s = toScreen(p.x, p.y, p.z);
    if (!s) continue;
    const d = (s.sx - px) ** 2 + (s.sy - py) ** 2;
    if (d <= bestD) {
      bestD = d;
      best = { ...p, ...s };
    }
  }
  return best;
}

// view: scene/view.js; pickables(): [{ item, x, y, z, stale }] drawn now.
export function createPicker(container, view, { store, pickables }) {
  const { canvas, camera, width, height } = view;
  const tipBox = createTip(container);
  const tip = tipBox.el;
  let pointer = null; // { x, y, radius } in canvas pixels while the pointer is over the view
  let hovered = null; // { item, x, y, z, sx, sy }
  const toScreen = projector(camera, width, height);
  const pick = (px, py, radius) => nearest(pickables(), toScreen, px, py, radius);

  function showTip() {
    hovered = pointer ? pick(pointer.x, pointer.y, pointer.radius) : null;
    canvas.style.cursor = hovered ? 'pointer' : '';
    if (!hovered) {
      tip.hidden = true;
      return;
    }
    tipBox.show(hovered, store.isVisible(pickGroup(hovered.item)), width());
  }

  const canvasXY = (e) => {
    const r = canvas.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  };
  const radiusFor = (e) => (e.pointerType === 'touch' ? PICK_PX_TOUCH : PICK_PX);
  let down = null;
  canvas.addEventListener('pointermove', (e) => {
    if (e.buttons) {
      // Orbiting or panning: no tip while the view moves under the pointer.
      if (!tip.hidden) tip.hidden = true;
      return;
    }
    pointer = { ...canvasXY(e), radius: radiusFor(e) };
    showTip();
  });
  canvas.addEventListener('pointerleave', () => {
    pointer = null;
    showTip();
  });
  canvas.addEventListener('pointerdown', (e) => {
    down = { ...canvasXY(e), t: performance.now() };
  });
  canvas.addEventListener('pointerup', (e) => {
    const at = canvasXY(e);
    const click = down && Math.hypot(at.x - down.x, at.y - down.y) < CLICK_MAX_PX && performance.now() - down.t < CLICK_MAX_MS;
    down = null;
    if (!click) return;
    pointer = { ...at, radius: radiusFor(e) };
    showTip();
    if (hovered && pickGroup(hovered.item) !== null) {
      store.set('selected', hovered.item.id); // highlighted in the view (markers.js)
      container.dispatchEvent(new CustomEvent(SCENE_PICKED, { detail: { id: hovered.item.id } }));
      store.reveal(pickGroup(hovered.item));
      showTip(); // the hint goes: it is plotted now
    }
  });

  return {
    // After each drawing: the item under a still pointer moves with the playhead, and what is
    // beside an item follows it (screenPoint).
    refresh() {
      if (pointer) showTip();
      container.dispatchEvent(new Event(SCENE_DRAWN));
    },
    clear() {
      hovered = null;
      tip.hidden = true;
    },
    // Where item `id` is drawn now, in client pixels ({ x, y }), or null when it is not drawn.
    screenPoint(id) {
      const p = pickables().find((q) => q.item.id === id);
      const s = p && toScreen(p.x, p.y, p.z);
      if (!s) return null;
      const r = canvas.getBoundingClientRect();
      return { x: r.left + s.sx, y: r.top + s.sy };
    },
  };
}
