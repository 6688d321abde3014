// Segments from markers (state/segments.js) drawn as bones: for each body that has one, a thick line
// from its first axis' FROM point to its TO point (the midpoints of the markers it names: a thigh
// from the knee's centre to the hip joint centre, a foot from the heel to the toe), so that a
// walking subject reads as a stick figure; the body's own triad (scene/bodies.js, drawn as axes
// alone) shows its frame at its origin. A bone with a marker untracked at a frame is not drawn.
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { SCENE_LINES, inked } from '../theme.js';

const BONE_WIDTH_MM = 22; // as thick as a limb drawn at a lab's scale, not a hairline
const TRIAD_IN_BONE = 0.5; // a segment's glyph size (its triad half of it) in its bone's mean length

// The mean of markers `idx` at frame i into out[at..at+2]; false where one is untracked.
function midpoint(markers, idx, i, out, at) {
  let x = 0;
  let y = 0;
  let z = 0;
  for (const k of idx) {
    const m = markers[k];
    if (!m.tracked[i]) return false;
    x += m.x[i];
    y += m.y[i];
    z += m.z[i];
  }
  out[at] = x / idx.length;
  out[at + 1] = y / idx.length;
  out[at + 2] = z / idx.length;
  return Number.isFinite(out[at] + out[at + 1] + out[at + 2]);
}

// The mean length (mm) of a body's bone over its frames with both ends (sampled), or NaN.
function meanLength(capture, bone) {
  const n = capture.time.length;
  const stride = Math.max(1, Math.floor(n / 500));
  const p = new Float64Array(6);
  let sum = 0;
  let count = 0;
  for (let i = 0; i < n; i += stride) {
    if (!midpoint(capture.markers, bone.from, i, p, 0) || !midpoint(capture.markers, bone.to, i, p, 3)) continue;
    sum += Math.hypot(p[3] - p[0], p[4] - p[1], p[5] - p[2]);
    count++;
  }
  return count ? sum / count : NaN;
}

// The glyph size of each boned body of `model` (item id -> mm): its triad then half its bone long.
export function boneSizes(model) {
  const out = new Map();
  for (const it of model.items) {
    if (it.type !== 'body') continue;
    const capture = model.files[it.file].capture;
    const bone = capture.bodies[it.index].bone;
    const length = bone ? meanLength(capture, bone) : NaN;
    if (length > 0) out.set(it.id, TRIAD_IN_BONE * length);
  }
  return out;
}

// items: the model's body items of this capture. Returns null when none has a bone; else
// { update(i), boned (the ids drawn as bones), describe() -> { bones: drawn now } }.
export function createBones({ items, capture, root, disposables }) {
  const boned = items.filter((it) => capture.bodies[it.index].bone);
  if (!boned.length) return null;
  const geom = new LineSegmentsGeometry();
  geom.setPositions(new Float32Array(boned.length * 6));
  geom.instanceCount = 0;
  const buf = geom.attributes.instanceStart.data;
  buf.setUsage(THREE.DynamicDrawUsage);
  const mat = inked(new LineMaterial({ linewidth: BONE_WIDTH_MM, worldUnits: true }), SCENE_LINES.bone);
  disposables.push(geom, mat);
  const line = new LineSegments2(geom, mat);
  line.frustumCulled = false;
  root.add(line);
  const ends = new Float64Array(6);
  let drawn = 0;

  function update(i) {
    const out = buf.array;
    let n = 0;
    for (const it of boned) {
      const { bone } = capture.bodies[it.index];
      if (!midpoint(capture.markers, bone.from, i, ends, 0) || !midpoint(capture.markers, bone.to, i, ends, 3)) continue;
      out.set(ends, 6 * n++);
    }
    geom.instanceCount = n;
    buf.needsUpdate = true;
    drawn = n;
  }

  return { update, boned: boned.map((it) => it.id), describe: () => ({ bones: drawn }) };
}
