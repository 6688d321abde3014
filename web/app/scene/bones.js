// Segments from markers (state/segments.js) drawn as bones: for each body that has one, a thick line
// between the two ends the C++ gives in the segment's frame (its first axis' FROM and TO: a thigh
// from the knee's centre to the hip joint centre, a foot from the heel to the toe), carried by the
// body's pose each frame, so that a walking subject reads as a stick figure (a cluster's bone
// through frames where one of its markers is missing too); the body's own triad (scene/bodies.js,
// drawn as axes alone) shows its frame at its origin. A frame without a pose draws no bone.
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { SCENE_LINES, inked } from '../theme.js';

const BONE_WIDTH_MM = 22; // as thick as a limb drawn at a lab's scale, not a hairline
const TRIAD_IN_BONE = 0.5; // a segment's glyph size (its triad half of it) in its bone's length

// Point l (in body b's frame) at frame i into out[at..at+2]: R l + t (rotation column-major).
function place(b, l, i, out, at) {
  const r = b.rotation;
  const k = 9 * i;
  out[at] = b.x[i] + r[k] * l[0] + r[k + 3] * l[1] + r[k + 6] * l[2];
  out[at + 1] = b.y[i] + r[k + 1] * l[0] + r[k + 4] * l[1] + r[k + 7] * l[2];
  out[at + 2] = b.z[i] + r[k + 2] * l[0] + r[k + 5] * l[1] + r[k + 8] * l[2];
}

// The glyph size of each boned body of `model` (item id -> mm): its triad then half its bone long.
export function boneSizes(model) {
  const out = new Map();
  for (const it of model.items) {
    if (it.type !== 'body') continue;
    const { bone } = model.files[it.file].capture.bodies[it.index];
    const length = bone ? Math.hypot(bone.to[0] - bone.from[0], bone.to[1] - bone.from[1], bone.to[2] - bone.from[2]) : NaN;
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
      const b = capture.bodies[it.index];
      if (!b.tracked[i]) continue;
      place(b, b.bone.from, i, ends, 0);
      place(b, b.bone.to, i, ends, 3);
      if (!ends.every(Number.isFinite)) continue;
      out.set(ends, 6 * n++);
    }
    geom.instanceCount = n;
    buf.needsUpdate = true;
    drawn = n;
  }

  return { update, boned: boned.map((it) => it.id), describe: () => ({ bones: drawn }) };
}
