// Trails: line segments over the last few seconds, for many items in one geometry and one draw
// call. Allocated once at `capacity` segments in all; each item's trail is sampled with a stride
// to at most `perItem` segments. The older end fades into the background colour, and a gap in
// tracking stays a gap. linewidth > 1 draws wide screen-space segments (scene/wide-lines.js),
// linewidth 1 plain GL lines (two vertices a segment).
import * as THREE from 'three';
import { indexAtTime } from '../state/playhead.js';
import { SCENE } from '../theme.js';
import { createWideSegments } from './wide-lines.js';

const background = new THREE.Color();

// A wide trail keeps at most this many segments an item, sampled with a stride (a 10 s trail: one
// every 42 ms, still a smooth curve): what is uploaded each frame stays small with many items.
export const WIDE_SEGMENTS_PER_ITEM = 240;

// Plain GL lines with the wide segments' interface (set, colour, commit).
function plainLines(capacity) {
  const geometry = new THREE.BufferGeometry();
  const pos = new THREE.BufferAttribute(new Float32Array(capacity * 6), 3).setUsage(THREE.DynamicDrawUsage);
  const col = new THREE.BufferAttribute(new Float32Array(capacity * 6), 3).setUsage(THREE.DynamicDrawUsage);
  geometry.setAttribute('position', pos);
  geometry.setAttribute('color', col);
  geometry.setDrawRange(0, 0);
  const material = new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, depthWrite: false });
  const object = new THREE.LineSegments(geometry, material);
  object.frustumCulled = false;
  const p = pos.array;
  const c = col.array;
  return {
    object,
    geometry,
    material,
    set(i, ax, ay, az, bx, by, bz) {
      const o = 6 * i;
      p[o] = ax;
      p[o + 1] = ay;
      p[o + 2] = az;
      p[o + 3] = bx;
      p[o + 4] = by;
      p[o + 5] = bz;
    },
    colour(i, r0, g0, b0, r1, g1, b1) {
      const o = 6 * i;
      c[o] = r0;
      c[o + 1] = g0;
      c[o + 2] = b0;
      c[o + 3] = r1;
      c[o + 4] = g1;
      c[o + 5] = b1;
    },
    commit(count) {
      geometry.setDrawRange(0, 2 * count);
      if (!count) return;
      for (const a of [pos, col]) {
        a.clearUpdateRanges();
        a.addUpdateRange(0, count * 6);
        a.needsUpdate = true;
      }
    },
  };
}

// linewidth: pixels. Use: begin(); add(...) per item; end().
export function createTrails({ capacity, perItem, linewidth, disposables }) {
  if (linewidth > 1) perItem = Math.min(perItem, WIDE_SEGMENTS_PER_ITEM);
  const cap = Math.max(1, capacity);
  const lines = linewidth > 1 ? createWideSegments(cap, linewidth) : plainLines(cap);
  disposables.push(lines.geometry, lines.material);
  let n = 0;

  // The trail of `data` ({ x, y, z, tracked }) ending at frame i over `seconds` of `times`, in
  // colour `rgb` (a THREE.Color).
  function add(data, times, i, seconds, rgb) {
    if (!(seconds > 0) || !data.tracked.length) return;
    const start = indexAtTime(times, times[i] - seconds);
    const span = i - start;
    const stride = Math.max(1, Math.ceil(span / perItem));
    const { x, y, z, tracked } = data;
    const bg = background.set(SCENE.background); // the theme's, now
    for (let j = start; j + stride <= i && n < cap; j += stride) {
      const k = j + stride;
      if (!tracked[j] || !tracked[k] || !Number.isFinite(x[j]) || !Number.isFinite(x[k])) continue;
      lines.set(n, x[j], y[j], z[j], x[k], y[k], z[k]);
      const a0 = 0.05 + 0.95 * ((j - start) / Math.max(1, span)) ** 1.5;
      const a1 = 0.05 + 0.95 * ((k - start) / Math.max(1, span)) ** 1.5;
      lines.colour(
        n,
        bg.r + (rgb.r - bg.r) * a0,
        bg.g + (rgb.g - bg.g) * a0,
        bg.b + (rgb.b - bg.b) * a0,
        bg.r + (rgb.r - bg.r) * a1,
        bg.g + (rgb.g - bg.g) * a1,
        bg.b + (rgb.b - bg.b) * a1,
      );
      n++;
    }
  }

  return {
    line: lines.object,
    begin: () => (n = 0),
    add,
    end: () => lines.commit(n),
    // Segments drawn now (for tests and the benchmark).
    get count() {
      return n;
    },
  };
}
