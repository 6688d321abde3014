// The 3D view seen from a body's or a skeleton segment's frame (store.settings.referenceFrame: its
// item id, '' for the lab): the content's root takes the inverse of that pose at the current frame,
// so the reference stays fixed and everything else (the floor too) moves relative to it. Where the
// reference is not tracked, its last tracked pose is kept and a notice says so; before its first
// tracked frame nothing is drawn. Trails are drawn as paths in the reference's frame (trailFrame).
import * as THREE from 'three';
import '../styles/reference.css';
import { plateCopPath } from './forceplates.js';
import { trailPath } from './trails.js';
import { isFrameItem } from '../state/model.js';

// A body's pose at its sample j into e (12 numbers: column-major R, then the origin, mm): Rot[] as
// read; false where untracked or a value is not finite.
export function bodyPoseInto(b, j, e) {
  if (!b.tracked[j]) return false;
  const r = b.rotation;
  const o = 9 * j;
  for (let k = 0; k < 9; k++) {
    const v = r[o + k];
    if (!Number.isFinite(v)) return false;
    e[k] = v;
  }
  return originInto(b, j, e);
}

// A segment's pose at its sample j into e (as bodyPoseInto): the rotation of its quaternion QX QY
// QZ QW (scalar last), normalised; false where untracked or the quaternion is not finite or zero.
export function segmentPoseInto(s, j, e) {
  if (!s.tracked[j]) return false;
  const q = s.quaternion;
  const x = q[4 * j];
  const y = q[4 * j + 1];
  const z = q[4 * j + 2];
  const w = q[4 * j + 3];
  const n = x * x + y * y + z * z + w * w;
  if (!(n > 0) || !Number.isFinite(n)) return false;
  const f = 2 / n;
  e[0] = 1 - f * (y * y + z * z);
  e[1] = f * (x * y + z * w);
  e[2] = f * (x * z - y * w);
  e[3] = f * (x * y - z * w);
  e[4] = 1 - f * (x * x + z * z);
  e[5] = f * (y * z + x * w);
  e[6] = f * (x * z + y * w);
  e[7] = f * (y * z - x * w);
  e[8] = 1 - f * (x * x + y * y);
  return originInto(s, j, e);
}

function originInto(d, j, e) {
  e[9] = d.x[j];
  e[10] = d.y[j];
  e[11] = d.z[j];
  return Number.isFinite(e[9]) && Number.isFinite(e[10]) && Number.isFinite(e[11]);
}

// For each sample, the last one at or before it where poseInto holds (-1: none yet).
function lastPosed(data, poseInto) {
  const e = new Float64Array(12);
  const out = new Int32Array(data.tracked.length);
  let last = -1;
  for (let i = 0; i < out.length; i++) {
    if (poseInto(data, i, e)) last = i;
    out[i] = last;
  }
  return out;
}

const setMatrix = (m, e) => m.set(e[0], e[3], e[6], e[9], e[1], e[4], e[7], e[10], e[2], e[5], e[8], e[11], 0, 0, 0, 1);

// Where a point [x, y, z] (mm, the view's frame) is drawn by `view` (scene/view.js), in client
// pixels, or null behind the camera.
function projectPoint(view, p) {
  const v = new THREE.Vector3(p[0], p[1], p[2]).project(view.camera);
  if (!(v.z >= -1 && v.z <= 1)) return null;
  const r = view.canvas.getBoundingClientRect();
  return { x: r.left + ((v.x + 1) / 2) * view.width(), y: r.top + ((1 - v.y) / 2) * view.height() };
}

// A stand-in for `camera` in Vector3.project(): the camera's view of the frame `matrix` maps
// into (the root's), so lab points land where the root draws them.
function projectingCamera(camera, matrix) {
  const m = new THREE.Matrix4();
  return {
    get matrixWorldInverse() {
      return m.multiplyMatrices(camera.matrixWorldInverse, matrix);
    },
    get projectionMatrix() {
      return camera.projectionMatrix;
    },
  };
}

// The label and obstacle lists (scene/labels.js entries(), obstacles()) with each position moved
// by `matrix`, hidden when !drawn(); the same object per label from call to call (the video
// export keys its looks on it).
function labelsInView(labels, matrix, drawn) {
  const views = new WeakMap();
  return {
    entries() {
      const out = [];
      for (const l of labels.entries()) {
        let w = views.get(l);
        if (!w) views.set(l, (w = { position: new THREE.Vector3() }));
        Object.assign(w, { el: l.el, visible: l.visible && drawn(), dx: l.dx, dy: l.dy, declutter: l.declutter, background: l.background, stack: l.stack });
        w.position.copy(l.position).applyMatrix4(matrix);
        out.push(w);
      }
      return out;
    },
    obstacles() {
      const out = [];
      for (const o of labels.obstacles()) {
        let w = views.get(o);
        if (!w) views.set(o, (w = { position: new THREE.Vector3(), radius: 0, visible: false }));
        w.position.copy(o.position).applyMatrix4(matrix);
        w.radius = o.radius;
        w.visible = o.visible && drawn();
        out.push(w);
      }
      return out;
    },
  };
}

// The reference item's pose source: the capture arrays behind a body or segment item.
function source(model, item) {
  const capture = model.files[item.file].capture;
  const body = item.type === 'body';
  const data = body ? capture.bodies[item.index] : capture.segments[item.index];
  const poseInto = body ? bodyPoseInto : segmentPoseInto;
  return { item, data, poseInto, time: capture.time, last: lastPosed(data, poseInto) };
}

// container: the view's element, where the notice goes. One closure: the reference, the
// matrix and whether anything is drawn are shared by every method; the pure parts are above.
export function createReference({ store, container }) {
  const note = document.createElement('div');
  note.className = 'reference-note';
  note.setAttribute('role', 'status');
  note.hidden = true;
  container.appendChild(note);

  const matrix = new THREE.Matrix4(); // the root's: the inverse of the reference pose; identity in the lab
  const pose = new THREE.Matrix4(); // the reference pose drawn now
  const e = new Float64Array(12);
  const v = new THREE.Vector3();
  let ref = null; // source() of the reference, or null
  let drawn = true; // false before the reference's first tracked frame
  // What the trails (scene/trails.js) take in a reference frame: the reference's pose at a trail
  // sample (the sample of `times` j: the reference's own sample at that time), into e12.
  let trailFrame = null;

  // The model's body or segment by id, name or label; null when there is none.
  const find = (key) => store.model?.items.find((it) => isFrameItem(it) && (it.id === key || it.name === key || it.label === key)) ?? null;

  function select(id) {
    const item = id ? find(id) : null;
    ref = item ? source(store.model, item) : null;
    trailFrame = ref && {
      data: ref.data,
      matrix: pose,
      at(times, j, e12) {
        const k = times === ref.time ? j : store.model.sampleAt(ref.item.file, times[j]);
        return k >= 0 && ref.poseInto(ref.data, k, e12);
      },
    };
  }

  function say(text) {
    if (note.textContent === text && note.hidden === !text) return; // called every frame
    note.textContent = text;
    note.hidden = !text;
  }

  // A new capture: back to the lab, before the views build (this listener is registered first).
  store.on('capture', () => {
    ref = trailFrame = null;
    store.set('referenceFrame', '');
  });
  store.on('settings', (s, key) => {
    if (key === 'referenceFrame') select(s.referenceFrame);
  });

  return {
    get active() {
      return ref !== null;
    },
    // The reference's model item (a body or a segment), or null (the lab).
    get item() {
      return ref?.item ?? null;
    },
    // Sets the reference (a body's or segment's name or id; null or '' for the lab); false when
    // there is no such item.
    choose(key) {
      const item = key == null || key === '' ? null : find(key);
      if (key != null && key !== '' && !item) return false;
      store.set('referenceFrame', item?.id ?? '');
      return true;
    },
    // Lab boxes (THREE.Box3) as the view holds them now, to frame the camera on.
    boxes: (...boxes) => (ref ? boxes.map((b) => b.clone().applyMatrix4(matrix)) : boxes),
    // The view settings the content draws with: in a reference frame, trailFrame for the trails.
    settings: (s) => (ref ? { ...s, trailFrame } : s),
    // Sets root's matrix for the time base's frame i (model.indexIn gives the reference's own sample).
    update(root, i) {
      matrix.identity();
      drawn = true;
      let text = '';
      if (ref) {
        const k = store.model.indexIn(ref.item.file, i);
        const j = ref.last[k] ?? -1;
        if (j < 0 || !ref.poseInto(ref.data, j, e)) {
          drawn = false;
          text = `Seen from ${ref.item.label}, which is not tracked yet at this time: nothing is drawn.`;
        } else {
          setMatrix(pose, e);
          matrix.copy(pose).invert();
          if (j !== k) text = `Seen from ${ref.item.label}, not tracked now: its last pose (at ${ref.time[j].toFixed(3)} s) is kept.`;
        }
      }
      root.matrixAutoUpdate = false;
      root.matrix.copy(matrix);
      root.matrixWorldNeedsUpdate = true;
      root.visible = drawn;
      say(text);
    },
    // A lab point (THREE.Vector3) in the view's frame, in place; false when nothing is drawn.
    toView(p) {
      p.applyMatrix4(matrix);
      return drawn;
    },
    // Pickables ({ x, y, z, ... }, lab mm) as drawn now: in the view's frame; none when nothing is drawn.
    pickables(list) {
      if (!ref) return list;
      if (!drawn) return [];
      return list.map((q) => {
        v.set(q.x, q.y, q.z).applyMatrix4(matrix);
        return { ...q, x: v.x, y: v.y, z: v.z };
      });
    },
    // The trail drawn now of the item with id or name `key` (scene/trails.js trailPath; a plate's:
    // its centre of pressure's path), or null.
    trailPath(key) {
      const it = store.model?.items.find((x) => x.id === key || x.name === key);
      const c = it && store.model.files[it.file].capture;
      const data = c && (it.type === 'plate' ? plateCopPath(c.forcePlates[it.index]) : { body: c.bodies, marker: c.markers, segment: c.segments }[it.type]?.[it.index]);
      return data ? trailPath(data) : null;
    },
    // Where a point [x, y, z] in the view's frame (mm) is drawn by `view`, or null.
    project: (view, p) => projectPoint(view, p),
    // A stand-in for `camera` in Vector3.project() that takes lab points (the names' positions).
    projecting: (camera) => projectingCamera(camera, matrix),
    // The names (scene/labels.js) as the video export reads them: positions in the view's frame.
    labelsInView: (labels) => labelsInView(labels, matrix, () => drawn),
  };
}
