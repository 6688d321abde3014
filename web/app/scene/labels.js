// Names in the 3D view: DOM labels placed at projected world positions, text by textContent only.
// A label added with { declutter: true } shows only where it overlaps no such label shown before it;
// one whose `first` is set (the selected or followed item's) is placed before all the others.
// Each shown label is its own composited layer (will-change: transform in styles/viewport.css),
// moved by transform alone, and a style is written only when it changes: playing repaints no label.
import * as THREE from 'three';

export function createLabelLayer(parent) {
  const layer = document.createElement('div');
  layer.className = 'scene-labels';
  parent.appendChild(layer);
  const labels = new Set();
  const v = new THREE.Vector3();
  return {
    add(text, className = '', { declutter = false } = {}) {
      const el = document.createElement('span');
      el.className = `scene-label ${className}`;
      el.textContent = text;
      layer.appendChild(el);
      const label = { el, position: new THREE.Vector3(), visible: true, dx: 0, dy: 0, declutter, first: false, w: 0, h: 0, at: '' };
      labels.add(label);
      return label;
    },
    remove(label) {
      label.el.remove();
      labels.delete(label);
    },
    // Every label ({ el, position, visible, dx, dy, declutter }), for scene/video-frames.js.
    entries: () => labels,
    clear() {
      for (const l of labels) l.el.remove();
      labels.clear();
    },
    // The same layer with add() and clear() of its own labels only (one capture's).
    scope() {
      const own = new Set();
      const layerApi = this;
      return {
        add(...a) {
          const l = layerApi.add(...a);
          own.add(l);
          return l;
        },
        remove(l) {
          own.delete(l);
          layerApi.remove(l);
        },
        clear() {
          for (const l of own) layerApi.remove(l);
          own.clear();
        },
      };
    },
    update(camera, width, height) {
      const placed = []; // [x0, y0, x1, y1] of the decluttered labels shown so far
      const hide = (l) => {
        if (l.el.style.display !== 'none') l.el.style.display = 'none';
      };
      const place = (l) => {
        if (!l.visible) return hide(l);
        v.copy(l.position).project(camera);
        if (v.z > 1 || v.z < -1 || Math.abs(v.x) > 1.2 || Math.abs(v.y) > 1.2) return hide(l);
        const x = ((v.x + 1) / 2) * width + l.dx;
        const y = ((1 - v.y) / 2) * height + l.dy;
        if (l.declutter) {
          if (!l.w) {
            // Measured once, the first time it is shown (the text never changes).
            l.el.style.display = '';
            l.w = l.el.offsetWidth;
            l.h = l.el.offsetHeight;
          }
          const box = [x - 2, y - 1, x + l.w + 2, y + l.h + 1];
          if (placed.some((b) => box[0] < b[2] && b[0] < box[2] && box[1] < b[3] && b[1] < box[3])) return hide(l);
          placed.push(box);
        }
        if (l.el.style.display !== '') l.el.style.display = '';
        const at = `translate(${x.toFixed(0)}px, ${y.toFixed(0)}px)`;
        if (at !== l.at) l.el.style.transform = l.at = at;
      };
      for (const l of labels) if (l.first) place(l);
      for (const l of labels) if (!l.first) place(l);
    },
  };
}
