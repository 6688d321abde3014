// Trails: line segments over the last few seconds, for many items in one geometry and one draw
// call. An item's trail joins samples a fixed stride apart counted from sample 0 (j = m * stride),
// so a segment, once written, stays as it is while the playhead moves: a frame writes and uploads
// only the segments that came into the window and each item's two partial ends (the window's
// first sample to the first stride sample, the last stride sample to the playhead). The GPU fades
// each segment by its age and drops those outside the window (scene/trail-lines.js). Uploading
// every segment every frame cost a software rasteriser a third of the frame with 200 markers.
// A gap in tracking stays a gap. linewidth > 1 draws wide screen-space segments, linewidth 1
// plain GL lines. In a reference frame (scene/reference.js trailFrame) each sample is placed in
// the reference's pose at that sample's time: the path relative to the reference, with gaps where
// it is untracked.
import * as THREE from 'three';
import { indexAtTime } from '../state/playhead.js';
import { SCENE, ink, themeName } from '../theme.js';
import { createTrailLines } from './trail-lines.js';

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

// The colour a trail of an item of colour `hex` is drawn in now: its ink() in this theme (a
// THREE.Color, the same object for the same colour and theme).
const inks = new Map();
export function trailColour(hex) {
  const key = `${themeName()}${hex}`;
  if (!inks.has(key)) inks.set(key, new THREE.Color(ink(hex)));
  return inks.get(key);
}

// A wide trail keeps at most this many segments an item, sampled with a stride (a 10 s trail: one
// every 42 ms, still a smooth curve): what is drawn each frame stays small with many items.
export const WIDE_SEGMENTS_PER_ITEM = 240;

// Samples a second over `times` (its mean rate), cached: the same at every frame of a capture, so
// that the segments written stay valid.
const rates = new WeakMap();
function rateOf(times) {
  let rate = rates.get(times);
  if (rate === undefined) {
    const n = times.length;
    rate = n > 1 ? (n - 1) / (times[n - 1] - times[0]) : 1;
    if (!(rate > 0 && Number.isFinite(rate))) rate = 1;
    rates.set(times, rate);
  }
  return rate;
}

// One closure: the buffers, the slots' contents, the per-item records and the round's window
// and reference frame are shared by add, path and end. Slots are laid out in rows of one slot an
// item: segment m of an item is in ring row m % rows, so the segments a frame adds for all items
// are one contiguous range. Each item's two partial ends change every frame and are a small
// buffer of their own (rows HEAD and TAIL), so that the ring's buffer is touched only when a row
// comes into the window.
export function createTrails({ capacity, perItem, linewidth, disposables }) {
  const cols = Math.max(1, Math.floor(Math.max(1, capacity) / Math.max(1, perItem))); // items with a trail
  if (linewidth > 1) perItem = Math.min(perItem, WIDE_SEGMENTS_PER_ITEM);
  const rows = Math.max(2, perItem);
  const HEAD = rows; // the last stride sample to the playhead
  const TAIL = rows + 1; // the window's first sample to the first stride sample
  const slots = cols * (rows + 2);
  const ring = createTrailLines(cols * rows, linewidth);
  const ends = createTrailLines(cols * 2, linewidth);
  disposables.push(ring.geometry, ring.material, ends.geometry, ends.material);
  // Slot s (row * cols + col) is slot s of the ring or slot s - R of the ends.
  const R = cols * rows;
  const lines = {
    set(s, ax, ay, az, bx, by, bz, j0, j1) {
      if (s < R) ring.set(s, ax, ay, az, bx, by, bz, j0, j1);
      else ends.set(s - R, ax, ay, az, bx, by, bz, j0, j1);
    },
    colour: (s, r, g, b) => (s < R ? ring.colour(s, r, g, b) : ends.colour(s - R, r, g, b)),
    clear: (s) => (s < R ? ring.clear(s) : ends.clear(s - R)),
    drawn: (s, which) => (s < R ? ring.drawn(s, which) : ends.drawn(s - R, which)),
  };
  const line = new THREE.Group();
  line.add(ring.object, ends.object);
  const exact = new Float64Array(slots * 6); // the ends before Float32
  const samples = new Int32Array(slots * 2).fill(-1); // the ends' samples; -1: nothing drawn
  const held = new Int32Array(cols * rows).fill(-1); // the m a ring slot holds
  const dirty = new Uint8Array(rows + 2);
  const records = new Map(); // data -> { col, gen, key..., mFirst, mLast, count, ms, relative }
  const e = new Float64Array(12);
  let n = 0;
  let uploaded = 0; // segments uploaded by the last end()
  let gen = 0;
  let lo = 0; // the window: samples lo .. hi
  let hi = -1;
  let usedRows = 0; // ring rows this round's trails take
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

  function clear(slot) {
    samples[2 * slot] = samples[2 * slot + 1] = -1;
    lines.clear(slot);
  }

  // Slot `slot` joins samples j < k of data, or is cleared where either is a gap or j >= k (no
  // segment); 1 if drawn.
  function write(slot, data, times, j, k) {
    const p = 6 * slot;
    const { x, tracked } = data;
    if (!(j < k) || !tracked[j] || !tracked[k] || !Number.isFinite(x[j]) || !Number.isFinite(x[k]) || !point(data, times, j, p) || !point(data, times, k, p + 3)) {
      clear(slot);
      return 0;
    }
    lines.set(slot, exact[p], exact[p + 1], exact[p + 2], exact[p + 3], exact[p + 4], exact[p + 5], j, k);
    samples[2 * slot] = j;
    samples[2 * slot + 1] = k;
    return 1;
  }

  // Empties an item's column: nothing of it is drawn until it is written again.
  function empty(col) {
    for (let r = 0; r < rows + 2; r++) {
      clear(r * cols + col);
      if (r < rows) held[r * cols + col] = -1;
      dirty[r] = 1;
    }
  }

  // The record of `data` (a column of its own), or null when every column is taken this round.
  function record(data) {
    let rec = records.get(data);
    if (rec) return rec;
    let col = records.size;
    if (col >= cols) {
      const [old, free] = [...records].find(([, r]) => r.gen !== gen) ?? [];
      if (!free) return null;
      records.delete(old);
      col = free.col;
    }
    records.set(data, (rec = { col, gen: -1, times: null, stride: 0, used: 0, ref: null, rgb: new THREE.Color(-1, -1, -1), mFirst: 0, mLast: 0, count: 0, ms: 0, relative: false, cleared: true }));
    return rec;
  }

  // The trail of `data` ({ x, y, z, tracked }) ending at frame i over `seconds` of `times`, in
  // colour `rgb` (a THREE.Color); `ref`: the reference frame (scene/reference.js) or none. The
  // reference's own trail is not drawn in its frame (it would be a point).
  function add(data, times, i, seconds, rgb, ref = null) {
    if (!(seconds > 0) || !data.tracked.length || (ref && ref.data === data)) return;
    const t0 = performance.now();
    const rec = record(data);
    if (!rec) return;
    frame = ref;
    // The stride that fits `seconds` in the rows, and the rows that many strides take: a short
    // trail draws only those (a slot outside the window costs a software rasteriser too).
    const span = seconds * rateOf(times);
    const stride = Math.max(1, Math.ceil(span / rows));
    const used = Math.min(rows, Math.ceil(span / stride) + 2);
    usedRows = Math.max(usedRows, used);
    const c = rec.col;
    if (rec.times !== times || rec.stride !== stride || rec.used !== used || rec.ref !== ref || !rec.rgb.equals(rgb)) {
      empty(c);
      for (let r = 0; r < rows + 2; r++) lines.colour(r * cols + c, rgb.r, rgb.g, rgb.b);
      Object.assign(rec, { times, stride, used, ref });
      rec.rgb.copy(rgb);
    }
    rec.gen = gen;
    rec.cleared = false;
    const start = indexAtTime(times, times[i] - seconds);
    lo = start;
    hi = i;
    const mLast = Math.floor(i / stride);
    let mFirst = Math.ceil(start / stride);
    const clipped = mLast - mFirst > used; // more samples than the mean rate gives: the newest
    if (clipped) mFirst = mLast - used;
    let count = 0;
    for (let m = mFirst; m < mLast; m++) {
      const r = m % used;
      const slot = r * cols + c;
      if (held[slot] !== m) {
        held[slot] = m;
        write(slot, data, times, m * stride, (m + 1) * stride);
        dirty[r] = 1;
      }
      if (samples[2 * slot] >= 0) count++;
    }
    // The tail ends at the first stride sample (at the playhead when none is in the window, and
    // at once when clipped); the head runs from the last one, or from the tail's end.
    const tailEnd = clipped ? start : Math.min(mFirst * stride, i);
    count += write(TAIL * cols + c, data, times, start, tailEnd);
    count += write(HEAD * cols + c, data, times, Math.max(mLast * stride, tailEnd), i);
    dirty[HEAD] = dirty[TAIL] = 1;
    Object.assign(rec, { mFirst, mLast, count, relative: !!ref, ms: performance.now() - t0 });
    n += count;
    owners.set(data, api);
  }

  // The segments drawn now for data, oldest first.
  function path(data) {
    const rec = records.get(data);
    if (!rec || rec.gen !== gen) return null;
    const c = rec.col;
    const order = [TAIL * cols + c];
    for (let m = rec.mFirst; m < rec.mLast; m++) order.push((m % rec.used) * cols + c);
    order.push(HEAD * cols + c);
    const segments = [];
    for (const s of order) {
      if (samples[2 * s] < 0) continue;
      const p = 6 * s;
      const [j0, j1] = [samples[2 * s], samples[2 * s + 1]];
      segments.push({
        j0, j1, t0: rec.times[j0], t1: rec.times[j1],
        from: Array.from(exact.subarray(p, p + 3)), to: Array.from(exact.subarray(p + 3, p + 6)),
        drawnFrom: lines.drawn(s, 0), drawnTo: lines.drawn(s, 1),
      });
    }
    return { relative: rec.relative, ms: rec.ms, segments };
  }

  // Items not drawn this round are emptied once; what changed goes to the GPU in runs of rows.
  function end() {
    uploaded = 0;
    for (const rec of records.values()) {
      if (rec.gen === gen || rec.cleared) continue;
      empty(rec.col);
      rec.cleared = true;
    }
    for (let r = 0; r < rows; r++) {
      if (!dirty[r]) continue;
      let r1 = r;
      while (r1 < rows && dirty[r1]) dirty[r1++] = 0;
      ring.upload(r * cols, (r1 - r) * cols);
      uploaded += (r1 - r) * cols;
      r = r1;
    }
    if (dirty[HEAD] || dirty[TAIL]) {
      ends.upload(0, 2 * cols);
      uploaded += 2 * cols;
      dirty[HEAD] = dirty[TAIL] = 0;
    }
    background.set(SCENE.background); // the theme's, now
    ring.draw(n ? usedRows * cols : 0, lo, hi, background);
    ends.draw(n ? 2 * cols : 0, lo, hi, background);
    line.matrix.copy(frame ? frame.matrix : IDENTITY);
    line.matrixWorldNeedsUpdate = true;
  }

  // The line is under the content's root, which holds the inverse of the reference pose now: the
  // line takes that pose, so relative paths are drawn in the reference's frame as it is drawn.
  line.matrixAutoUpdate = false;
  const api = {
    line,
    begin() {
      n = 0;
      usedRows = 0;
      gen++;
      frame = null;
    },
    add,
    end,
    path,
    // For tests and the benchmark: segments drawn now, as the shader's window test counts them
    // in the buffers, and uploaded by the last frame, of `slots`.
    get count() {
      return n;
    },
    drawnCount: () => ring.drawnCount() + ends.drawnCount(),
    get uploaded() {
      return uploaded;
    },
    slots,
  };
  return api;
}
