// Trails: line segments over the last few seconds, for many items in one geometry and one draw
// call. Allocated once at `capacity` segments in all; each item's trail is sampled with a stride
// to at most `perItem` segments. The older end fades into the background colour, and a gap in
// tracking stays a gap. linewidth > 1 draws wide screen-space segments (scene/wide-lines.js),
// linewidth 1 plain GL lines (two vertices a segment). In a reference frame (scene/reference.js
// trailFrame) each sample is placed in the reference's pose at that sample's time: the path
// relative to the reference, with gaps where it is untracked.
import * as THREE from 'three';
import { indexAtTime } from '../state/playhead.js';
import { SCENE } from '../theme.js';
import { createWideSegments } from './wide-lines.js';

const background = new THREE.Color();
const IDENTITY = new THREE.Matrix4();
// The trails that last drew each item's data (for trailPath).
const owners = new WeakMap();

// The segments drawn now for an item's data ({ x, y, z, tracked } of a capture), or null:
// { relative, ms, segments: [{ j0, j1, t0, t1, from, to, drawnFrom, drawnTo }] }: the ends' samples
// of the capture and times, the ends as computed (doubles, mm, in the reference's frame when
// relative) and as the GPU buffer holds them; ms: what the item's add() took.
export function trailPath(data) {
  return owners.get(data)?.path(data) ?? null;
}

// p (mm) in the frame of pose e (12 numbers: column-major R, origin): R^T (p - o), into out at o3.
function toFrame(e, px, py, pz, out, o3) {
  const dx = px - e[9];
  const dy = py - e[10];
  const dz = pz - e[11];
  out[o3] = e[0] * dx + e[1] * dy + e[2] * dz;
  out[o3 + 1] = e[3] * dx + e[4] * dy + e[5] * dz;
  out[o3 + 2] = e[6] * dx + e[7] * dy + e[8] * dz;
}

// A wide trail keeps at most this many segments an item, sampled with a stride (a 10 s trail: one
// every 42 ms, still a smooth curve): what is uploaded each frame stays small with many items.
export const WIDE_SEGMENTS_PER_ITEM = 240;

// Plain GL lines with the wide segments' interface (set, colour, drawn, commit).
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
    // Segment i's start (which 0) or end (which 1) as the buffer holds it.
    drawn: (i, which) => Array.from(p.subarray(6 * i + 3 * which, 6 * i + 3 * which + 3)),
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

// About 110 lines: the buffers, the per-item records and the round's reference frame are shared by
// add, path and end.
export function createTrails({ capacity, perItem, linewidth, disposables }) {
  if (linewidth > 1) perItem = Math.min(perItem, WIDE_SEGMENTS_PER_ITEM);
  const cap = Math.max(1, capacity);
  const lines = linewidth > 1 ? createWideSegments(cap, linewidth) : plainLines(cap);
  disposables.push(lines.geometry, lines.material);
  const line = lines.object;
  const exact = new Float64Array(cap * 6); // the ends before Float32
  const samples = new Int32Array(cap * 2);
  const records = new Map(); // data -> { gen, first, count, times, ms, relative }
  const e = new Float64Array(12);
  let n = 0;
  let gen = 0;
  let frame = null; // the reference frame of this round's trails, or null (the lab)

  // Sample j of (x, y, z) into exact at o3: as is, or in the reference's frame (false: a gap).
  function point(data, times, j, o3) {
    if (!frame) {
      exact[o3] = data.x[j];
      exact[o3 + 1] = data.y[j];
      exact[o3 + 2] = data.z[j];
      return true;
    }
    if (!frame.at(times, j, e)) return false;
    toFrame(e, data.x[j], data.y[j], data.z[j], exact, o3);
    return true;
  }

  // The trail of `data` ({ x, y, z, tracked }) ending at frame i over `seconds` of `times`, in
  // colour `rgb` (a THREE.Color); `ref`: the reference frame (scene/reference.js) or none. The
  // reference's own trail is not drawn in its frame (it would be a point).
  function add(data, times, i, seconds, rgb, ref = null) {
    if (!(seconds > 0) || !data.tracked.length || (ref && ref.data === data)) return;
    const t0 = performance.now();
    frame = ref;
    const first = n;
    const start = indexAtTime(times, times[i] - seconds);
    const span = i - start;
    const stride = Math.max(1, Math.ceil(span / perItem));
    const { x, tracked } = data;
    const bg = background.set(SCENE.background); // the theme's, now
    for (let j = start; j + stride <= i && n < capacity; j += stride) {
      const k = j + stride;
      if (!tracked[j] || !tracked[k] || !Number.isFinite(x[j]) || !Number.isFinite(x[k])) continue;
      const p = n * 6;
      if (!point(data, times, j, p) || !point(data, times, k, p + 3)) continue;
      lines.set(n, exact[p], exact[p + 1], exact[p + 2], exact[p + 3], exact[p + 4], exact[p + 5]);
      samples[2 * n] = j;
      samples[2 * n + 1] = k;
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
    let rec = records.get(data);
    if (!rec) records.set(data, (rec = { gen: 0, first: 0, count: 0, times: null, relative: false, ms: 0 }));
    rec.gen = gen;
    rec.first = first;
    rec.count = n - first;
    rec.times = times;
    rec.relative = !!ref;
    rec.ms = performance.now() - t0;
    owners.set(data, api);
  }

  function path(data) {
    const rec = records.get(data);
    if (!rec || rec.gen !== gen) return null;
    const segments = [];
    for (let s = rec.first; s < rec.first + rec.count; s++) {
      const p = 6 * s;
      segments.push({
        j0: samples[2 * s], j1: samples[2 * s + 1], t0: rec.times[samples[2 * s]], t1: rec.times[samples[2 * s + 1]],
        from: Array.from(exact.subarray(p, p + 3)), to: Array.from(exact.subarray(p + 3, p + 6)),
        drawnFrom: lines.drawn(s, 0), drawnTo: lines.drawn(s, 1),
      });
    }
    return { relative: rec.relative, ms: rec.ms, segments };
  }

  // The line is under the content's root, which holds the inverse of the reference pose now: the
  // line takes that pose, so relative paths are drawn in the reference's frame as it is drawn.
  line.matrixAutoUpdate = false;
  const api = {
    line,
    begin() {
      n = 0;
      gen++;
      frame = null;
    },
    add,
    end() {
      lines.commit(n);
      line.matrix.copy(frame ? frame.matrix : IDENTITY);
      line.matrixWorldNeedsUpdate = true;
    },
    path,
    // Segments drawn now (for tests and the benchmark).
    get count() {
      return n;
    },
  };
  return api;
}
