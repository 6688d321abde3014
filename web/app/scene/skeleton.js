// Skeleton segments in 3D: each a small triad at its pose (position + quaternion), a bone from
// its parent's origin to its own where QTM's segment names give the hierarchy (skeletonParents),
// and its name; roots and end segments (head, hands, toes) leave trails, so that the few that say
// where the person went are not lost among twenty. An untracked segment and its bones are not drawn.
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { AXIS, SCENE_LINES, inked } from '../theme.js';
import { triad } from './shapes.js';
import { createTrails, trailColour } from './trails.js';

// QTM's skeleton (and its Motionbuilder-style names): each segment's parent, the first of the
// candidates present (Spine2 and Spine1 are optional in some templates).
const CHAINS = {
  spine: ['hips'],
  spine1: ['spine'],
  spine2: ['spine1'],
  neck: ['spine2', 'spine1', 'spine'],
  head: ['neck', 'spine2', 'spine1'],
};
for (const side of ['left', 'right']) {
  Object.assign(CHAINS, {
    [`${side}shoulder`]: ['spine2', 'spine1', 'spine'],
    [`${side}arm`]: [`${side}shoulder`, 'spine2', 'spine1'],
    [`${side}forearm`]: [`${side}arm`],
    [`${side}hand`]: [`${side}forearm`],
    [`${side}upleg`]: ['hips'],
    [`${side}leg`]: [`${side}upleg`],
    [`${side}foot`]: [`${side}leg`],
    [`${side}toebase`]: [`${side}foot`],
  });
}

// A segment name without the skeleton's prefix ('Walker_Hips', 'Q_Hips'), lower case.
function bareName(name, skeletonName) {
  let n = String(name ?? '').trim();
  for (const prefix of [skeletonName, 'Q'].filter(Boolean)) {
    if (n.toLowerCase().startsWith(`${prefix.toLowerCase()}_`)) {
      n = n.slice(prefix.length + 1);
      break;
    }
  }
  return n.toLowerCase();
}

// The candidates for a finger segment's parent: LeftHandIndex2 <- LeftHandIndex1 <- LeftHand.
function fingerParents(bare) {
  const m = /^(left|right)hand([a-z]+?)(\d+)$/.exec(bare);
  if (!m) return null;
  const n = Number(m[3]);
  return n > 1 ? [`${m[1]}hand${m[2]}${n - 1}`] : [`${m[1]}hand`];
}

// names: the segments' names in file order; skeletonName: capture.skeletonName. Returns one
// parent index per segment, -1 for a root or a segment the naming does not place. Names match
// ignoring case and the prefix; the first of duplicate names is the one found as a parent.
export function skeletonParents(names, skeletonName = '') {
  const bare = names.map((n) => bareName(n, skeletonName));
  const index = new Map();
  bare.forEach((b, k) => {
    if (!index.has(b)) index.set(b, k);
  });
  return bare.map((b, k) => {
    for (const candidate of CHAINS[b] ?? fingerParents(b) ?? []) {
      const p = index.get(candidate);
      if (p !== undefined && p !== k) return p;
    }
    return -1;
  });
}

function boneLines(count, disposables) {
  const geom = new LineSegmentsGeometry();
  geom.setPositions(new Float32Array(Math.max(1, count) * 6));
  geom.instanceCount = 0;
  const buf = geom.attributes.instanceStart.data;
  buf.setUsage(THREE.DynamicDrawUsage);
  const mat = inked(new LineMaterial({ linewidth: 26, worldUnits: true }), SCENE_LINES.bone);
  disposables.push(geom, mat);
  const line = new LineSegments2(geom, mat);
  line.frustumCulled = false;
  return { line, geom, buf };
}

// items: the model's segment items of this capture; size: a triad's length in mm.
export function createSkeleton({ items, capture, root, labels, disposables, size, trailCapacity }) {
  const parents = skeletonParents(capture.segments.map((s) => s.name), capture.skeletonName);
  const triadMats = [AXIS.x, AXIS.y, AXIS.z].map((c) => inked(new THREE.MeshBasicMaterial(), c));
  disposables.push(...triadMats);
  const hasChild = new Set(parents.filter((p) => p >= 0));
  const segs = items.map((item) => {
    const data = capture.segments[item.index];
    const group = new THREE.Group();
    group.matrixAutoUpdate = false;
    group.add(triad(size, size * 0.04, triadMats, disposables));
    group.visible = false;
    root.add(group);
    const label = labels.add(item.label, 'segment', { declutter: true });
    label.dx = 8;
    label.dy = -8;
    const trailed = parents[item.index] < 0 || !hasChild.has(item.index);
    return { item, data, group, label, trailed, parent: parents[item.index] };
  });
  // The trailed segments' trails in one draw call (scene/trails.js).
  const trailedCount = segs.filter((s) => s.trailed).length;
  const trails = createTrails({ capacity: Math.max(1, trailCapacity * trailedCount), perItem: Math.max(2, trailCapacity), linewidth: 2.5, disposables });
  root.add(trails.line);
  const byIndex = new Map(segs.map((s) => [s.item.index, s]));
  const bones = boneLines(segs.length, disposables);
  root.add(bones.line);
  const q = new THREE.Quaternion();
  const p = new THREE.Vector3();
  const one = new THREE.Vector3(1, 1, 1);

  // Poses at frame i, then the bones between drawn segments; names when settings.labels.
  function update(i, settings, times) {
    trails.begin();
    for (const s of segs) {
      const { data, group } = s;
      const ok = !!data.tracked[i] && Number.isFinite(data.x[i]) && Number.isFinite(data.quaternion[4 * i]);
      group.visible = ok;
      s.label.visible = ok && settings.labels;
      if (!ok) continue;
      p.set(data.x[i], data.y[i], data.z[i]);
      q.fromArray(data.quaternion, 4 * i).normalize();
      group.matrix.compose(p, q, one);
      group.matrixWorldNeedsUpdate = true;
      s.label.position.copy(p);
      if (s.trailed) trails.add(data, times, i, settings.trailSeconds, trailColour(s.item.color), settings.trailFrame);
    }
    trails.end();
    const out = bones.buf.array;
    let n = 0;
    for (const s of segs) {
      const parent = byIndex.get(s.parent);
      if (!parent || !s.group.visible || !parent.group.visible) continue;
      const a = parent.group.matrix.elements;
      const b = s.group.matrix.elements;
      out.set([a[12], a[13], a[14], b[12], b[13], b[14]], 6 * n++);
    }
    bones.geom.instanceCount = n;
    bones.buf.needsUpdate = true;
  }

  // What can be pointed at now: { item, x, y, z } of every drawn segment's origin (mm).
  function pickables(i, out) {
    for (const s of segs) {
      if (!s.group.visible) continue;
      const e = s.group.matrix.elements;
      out.push({ item: s.item, x: e[12], y: e[13], z: e[14] });
    }
  }

  // Writes where segment `id` is drawn into `out`; false when not drawn, null when no such segment.
  function position(id, out) {
    const s = segs.find((x) => x.item.id === id);
    if (!s) return null;
    if (!s.group.visible) return false;
    out.setFromMatrixPosition(s.group.matrix);
    return true;
  }

  return { update, pickables, position };
}
