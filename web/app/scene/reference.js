// The 3D view seen from a body's frame (store.settings.referenceFrame: a body's id, '' for the
// lab): the content's root takes the inverse of that body's pose at the current frame, so the
// body stays fixed and everything else (the floor too) moves relative to it. Where the body is not
// tracked, its last tracked pose is kept and a notice says so; before its first tracked frame
// nothing is drawn. Trails are lab paths and are not drawn in a body's frame.
import * as THREE from 'three';
import { lastTrackedIndex } from './bodies.js';
import '../styles/reference.css';

// The pose (column-major Rot[] and origin, mm) of body `b` at frame j, into m; false where a value
// is not finite.
function poseAt(b, j, m) {
  const r = b.rotation;
  const o = 9 * j;
  const p = [b.x[j], b.y[j], b.z[j]];
  for (let k = 0; k < 9; k++) if (!Number.isFinite(r[o + k])) return false;
  if (!p.every(Number.isFinite)) return false;
  m.set(r[o], r[o + 3], r[o + 6], p[0], r[o + 1], r[o + 4], r[o + 7], p[1], r[o + 2], r[o + 5], r[o + 8], p[2], 0, 0, 0, 1);
  return true;
}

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

// The label list (scene/labels.js entries()) with each position moved by `matrix`, hidden when
// !drawn(); the same object per label from call to call (the video export keys its looks on it).
function labelsInView(labels, matrix, drawn) {
  const views = new WeakMap();
  return {
    entries() {
      const out = [];
      for (const l of labels.entries()) {
        let w = views.get(l);
        if (!w) views.set(l, (w = { position: new THREE.Vector3() }));
        Object.assign(w, { el: l.el, visible: l.visible && drawn(), dx: l.dx, dy: l.dy, declutter: l.declutter });
        w.position.copy(l.position).applyMatrix4(matrix);
        out.push(w);
      }
      return out;
    },
  };
}

// container: the view's element, where the notice goes. About 100 lines: the reference body, the
// matrix and whether anything is drawn are shared by every method; the pure parts are above.
export function createReference({ store, container }) {
  const note = document.createElement('div');
  note.className = 'reference-note';
  note.setAttribute('role', 'status');
  note.hidden = true;
  container.appendChild(note);

  const matrix = new THREE.Matrix4(); // the root's: the inverse of the reference pose; identity in the lab
  const pose = new THREE.Matrix4();
  const v = new THREE.Vector3();
  let body = null; // { item, data, last } of the reference body, or null
  let drawn = true; // false before the reference's first tracked frame

  // The model's body by id, name or label; null when there is none.
  const find = (key) => store.model?.items.find((it) => it.type === 'body' && (it.id === key || it.name === key || it.label === key)) ?? null;

  function select(id) {
    const item = id ? find(id) : null;
    if (!item) {
      body = null;
      return;
    }
    const data = store.model.files[item.file].capture.bodies[item.index];
    body = { item, data, last: lastTrackedIndex(data.tracked) };
  }

  function say(text) {
    note.textContent = text;
    note.hidden = !text;
  }

  // A new capture: back to the lab, before the views build (this listener is registered first).
  store.on('capture', () => {
    body = null;
    store.set('referenceFrame', '');
  });
  store.on('settings', (s, key) => {
    if (key === 'referenceFrame') select(s.referenceFrame);
  });

  return {
    get active() {
      return body !== null;
    },
    // The reference body's model item, or null (the lab).
    get item() {
      return body?.item ?? null;
    },
    // Sets the reference body (name or id; null or '' for the lab); false when there is no such body.
    choose(key) {
      const item = key == null || key === '' ? null : find(key);
      if (key != null && key !== '' && !item) return false;
      store.set('referenceFrame', item?.id ?? '');
      return true;
    },
    // Lab boxes (THREE.Box3) as the view holds them now, to frame the camera on.
    boxes: (...boxes) => (body ? boxes.map((b) => b.clone().applyMatrix4(matrix)) : boxes),
    // The view settings the content draws with: no trails in a body's frame.
    settings: (s) => (body ? { ...s, trailSeconds: 0 } : s),
    // Sets root's matrix for the time base's frame i (model.indexIn gives the body's own sample).
    update(root, i) {
      matrix.identity();
      drawn = true;
      let text = '';
      if (body) {
        const k = store.model.indexIn(body.item.file, i);
        const j = body.last[k] ?? -1;
        const time = store.model.files[body.item.file].capture.time;
        if (j < 0 || !poseAt(body.data, j, pose)) {
          drawn = false;
          text = `Seen from ${body.item.label}, which is not tracked yet at this time: nothing is drawn.`;
        } else {
          matrix.copy(pose).invert();
          if (j !== k) text = `Seen from ${body.item.label}, not tracked now: its last pose (at ${time[j].toFixed(3)} s) is kept.`;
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
      if (!body) return list;
      if (!drawn) return [];
      return list.map((q) => {
        v.set(q.x, q.y, q.z).applyMatrix4(matrix);
        return { ...q, x: v.x, y: v.y, z: v.z };
      });
    },
    // Where a point [x, y, z] in the view's frame (mm) is drawn by `view`, or null.
    project: (view, p) => projectPoint(view, p),
    // A stand-in for `camera` in Vector3.project() that takes lab points (the names' positions).
    projecting: (camera) => projectingCamera(camera, matrix),
    // The names (scene/labels.js) as the video export reads them: positions in the view's frame.
    labelsInView: (labels) => labelsInView(labels, matrix, () => drawn),
  };
}
