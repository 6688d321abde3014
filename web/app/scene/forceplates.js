// Force plates in 3D: each plate's outline from its corners, and the ground reaction force as an
// arrow from the centre of pressure, in the lab's frame, scaled by one N-per-mm for the capture
// (a legend in the view says which), with the centre of pressure's path over the trail's seconds.
// No arrow and no path where the plate is not loaded (state/plate-load.js: the vertical force
// LOAD_THRESHOLD_N beyond its unloaded level) or a value is missing: flight draws no arrow and no
// wild centre of pressure, an empty plate's noise no small cone.
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { plateLoad } from '../state/plate-load.js';
import { SCENE_LINES, inked } from '../theme.js';
import { createTrails, trailColour } from './trails.js';

const ARROW_TARGET_MM = 1000; // the largest force of the capture is drawn about this long
const SAMPLES_FOR_SCALE = 4000;

const vec = (a) => new THREE.Vector3(a[0], a[1], a[2]);

// The plate's frame from its corners (+x+y, -x+y, -x-y, +x-y in plate axes): { centre, x, y, z }
// unit axes in the lab; null where a corner is missing or the corners are degenerate.
export function plateFrame(plate) {
  const c = (plate.corners ?? []).map(vec);
  if (c.length !== 4 || c.some((p) => !Number.isFinite(p.x + p.y + p.z))) return null;
  const centre = c[0].clone().add(c[1]).add(c[2]).add(c[3]).multiplyScalar(0.25);
  const x = c[0].clone().add(c[3]).sub(c[1]).sub(c[2]);
  const y = c[0].clone().add(c[1]).sub(c[2]).sub(c[3]);
  if (x.length() < 1e-6 || y.length() < 1e-6) return null;
  x.normalize();
  y.normalize();
  const z = new THREE.Vector3().crossVectors(x, y).normalize();
  return { centre, x, y, z, corners: c };
}

// At sample i: the centre of pressure `cop` and the ground reaction on the body `force` (N) in
// lab axes. Local (and unknown) data is in plate axes, COP from the plate's centre; lab data is in
// lab axes, COP in lab mm; either the force on the plate or the reaction, as its load's sign says
// (plateLoad onPlate). The vertical force counts from the plate's unloaded level: an unzeroed
// plate's -56 N would turn the first 56 N of a load into an arrow pointing down. false where a
// value is undefined or the plate is not loaded.
export function plateVectors(capture, plate, frame, i, cop, force) {
  const load = plateLoad(capture, plate);
  if (!load.loaded(i)) return false;
  const v = (idx) => (idx >= 0 && capture.channels[idx] ? capture.channels[idx].values[i] : NaN);
  const [fx, fy] = plate.force.map(v);
  const fz = v(plate.force[2]) - load.unloaded;
  const [cx, cy, cz] = plate.cop.map(v);
  if (!Number.isFinite(fx + fy + fz + cx + cy + cz)) return false;
  const k = -load.onPlate; // the reaction on the body is minus the force on the plate
  if (plate.coordinates === 'lab') {
    cop.set(cx, cy, cz);
    force.set(k * fx, k * fy, k * fz);
    return true;
  }
  if (!frame) return false;
  const { centre, x, y, z } = frame;
  cop.copy(centre).addScaledVector(x, cx).addScaledVector(y, cy).addScaledVector(z, cz);
  force.set(0, 0, 0).addScaledVector(x, k * fx).addScaledVector(y, k * fy).addScaledVector(z, k * fz);
  return true;
}

// N per mm for the arrows: a 1-2-5 step that draws the capture's largest force about 1 m long.
export function forceScale(capture) {
  let max = 0;
  for (const p of capture.forcePlates ?? []) {
    const [a, b, c] = p.force.map((k) => capture.channels[k]?.values);
    if (!a || !b || !c) continue;
    const stride = Math.max(1, Math.floor(a.length / SAMPLES_FOR_SCALE));
    for (let i = 0; i < a.length; i += stride) {
      const f = Math.hypot(a[i], b[i], c[i]);
      if (f > max) max = f;
    }
  }
  const raw = max / ARROW_TARGET_MM;
  if (!(raw > 0)) return 1;
  const decade = 10 ** Math.floor(Math.log10(raw));
  return Number([1, 2, 5, 10].map((m) => m * decade).find((s) => s >= raw * 0.999).toPrecision(3));
}

// What the capture's plates draw, sampled (lab mm): `corners`, every plate's outline corner
// (THREE.Vector3s), and `drawn`, the centres of pressure and arrow tips of loaded samples as an
// item of { x, y, z, tracked } for scene/content.js motionBox's robust bounds: near foot-on and
// foot-off a small load may put a centre of pressure metres away, and framing must not go there.
export function plateExtent(capture, nPerMm = forceScale(capture)) {
  const cop = new THREE.Vector3();
  const force = new THREE.Vector3();
  const corners = [];
  const points = [];
  for (const plate of capture.forcePlates ?? []) {
    const frame = plateFrame(plate);
    if (frame) corners.push(...frame.corners);
    const n = capture.time.length;
    const stride = Math.max(1, Math.floor(n / SAMPLES_FOR_SCALE));
    for (let i = 0; i < n; i += stride) {
      if (!plateVectors(capture, plate, frame, i, cop, force)) continue;
      points.push(cop.x, cop.y, cop.z);
      cop.addScaledVector(force, 1 / nPerMm);
      points.push(cop.x, cop.y, cop.z);
    }
  }
  const axis = (k) => Float64Array.from({ length: points.length / 3 }, (_, j) => points[3 * j + k]);
  return { corners, drawn: { x: axis(0), y: axis(1), z: axis(2), tracked: new Uint8Array(points.length / 3).fill(1) } };
}

function outline(frame, disposables) {
  const c = frame.corners;
  const geom = new LineSegmentsGeometry();
  geom.setPositions([0, 1, 1, 2, 2, 3, 3, 0].flatMap((k) => [c[k].x, c[k].y, c[k].z]));
  const mat = inked(new LineMaterial({ linewidth: 2, worldUnits: false }), SCENE_LINES.plateOutline);
  const fillGeom = new THREE.BufferGeometry().setFromPoints([c[0], c[1], c[2], c[0], c[2], c[3]]);
  const fillMat = new THREE.MeshBasicMaterial({
    color: SCENE_LINES.plateOutline, transparent: true, opacity: 0.14, side: THREE.DoubleSide, depthWrite: false,
    polygonOffset: true, polygonOffsetFactor: -1, polygonOffsetUnits: -1,
  });
  disposables.push(geom, mat, fillGeom, fillMat);
  const group = new THREE.Group();
  group.add(new LineSegments2(geom, mat), new THREE.Mesh(fillGeom, fillMat));
  return group;
}

// An arrow along +Y from the origin: the shaft scales to the length, the head keeps its size.
function arrow(disposables) {
  const mat = inked(new THREE.MeshLambertMaterial({ emissiveIntensity: 0.35 }), SCENE_LINES.force);
  const shaftGeom = new THREE.CylinderGeometry(7, 7, 1, 12).translate(0, 0.5, 0);
  const headGeom = new THREE.ConeGeometry(22, 60, 16).translate(0, 30, 0);
  disposables.push(mat, shaftGeom, headGeom);
  const shaft = new THREE.Mesh(shaftGeom, mat);
  const head = new THREE.Mesh(headGeom, mat);
  const group = new THREE.Group();
  group.add(shaft, head);
  group.visible = false;
  return {
    group,
    // From `from` along `vector` (already in mm), at least the head long.
    set(from, vector) {
      const len = Math.max(60, vector.length());
      group.position.copy(from);
      group.quaternion.setFromUnitVectors(UP, vector.clone().normalize());
      shaft.scale.y = len - 60;
      head.position.y = len - 60;
    },
  };
}
const UP = new THREE.Vector3(0, 1, 0);

// The legend in the view's corner; removed with the content.
function legend(overlay, nPerMm, disposables) {
  if (!overlay) return;
  const el = document.createElement('div');
  el.className = 'force-legend';
  el.textContent = `Force arrows: ${nPerMm} N per mm`;
  overlay.appendChild(el);
  disposables.push({ dispose: () => el.remove() });
}

// The centre of pressure of every sample as an item's { x, y, z, tracked } (lab mm), tracked
// where the plate is loaded (plateLoad mask): what the path's trail joins, gaps where it is not.
// Lab data is the file's own COP columns (no copy: an hour at 2 kHz is 58 MB a column); local
// data is placed in the lab once, in single precision (a micrometre at 10 m). null without COP.
const paths = new WeakMap(); // plate -> its path, as drawn last (plateCopPath)
function copPath(capture, plate, frame) {
  const [cx, cy, cz] = plate.cop.map((k) => (k >= 0 ? capture.channels[k]?.values : null));
  if (!cx || !cy || !cz) return null;
  const tracked = plateLoad(capture, plate).mask;
  let path = { x: cx, y: cy, z: cz, tracked };
  if (plate.coordinates !== 'lab') {
    if (!frame) return null;
    const n = capture.time.length;
    path = { x: new Float32Array(n), y: new Float32Array(n), z: new Float32Array(n), tracked };
    const { centre, x, y, z } = frame;
    const p = new THREE.Vector3();
    for (let i = 0; i < n; i++) {
      if (!tracked[i]) continue;
      p.copy(centre).addScaledVector(x, cx[i]).addScaledVector(y, cy[i]).addScaledVector(z, cz[i]);
      path.x[i] = p.x;
      path.y[i] = p.y;
      path.z[i] = p.z;
    }
  }
  paths.set(plate, path);
  return path;
}

// The path data of plate `plate` (a capture's forcePlates entry) drawn in a view, or null: for
// scene/trails.js trailPath (the API's viewer.trailPath of a plate).
export const plateCopPath = (plate) => paths.get(plate) ?? null;

// items: the model's plate items of this capture; overlay: the element the legend goes in;
// nPerMm: the arrows' scale (forceScale of the capture unless given, so files can share one);
// trailCapacity: segments a path may keep (content.js's for the file; 0: no paths, a ghost's).
export function createForcePlates({ items, capture, root, labels, disposables, overlay, nPerMm = forceScale(capture), trailCapacity = 0 }) {
  const plates = items.map((item) => {
    const plate = capture.forcePlates[item.index];
    const frame = plateFrame(plate);
    if (frame) root.add(outline(frame, disposables));
    const a = arrow(disposables);
    root.add(a.group);
    const label = labels.add(item.label, 'plate', { declutter: true });
    if (frame) label.position.copy(frame.corners[0]);
    return { item, plate, frame, arrow: a, label, cop: new THREE.Vector3(), force: new THREE.Vector3(), path: trailCapacity > 0 ? copPath(capture, plate, frame) : null };
  });
  if (plates.length) legend(overlay, nPerMm, disposables);
  const trails = trailCapacity > 0 && plates.length ? createTrails({ capacity: trailCapacity * plates.length, perItem: trailCapacity, linewidth: 2.5, disposables }) : null;
  if (trails) root.add(trails.line);

  function update(i, settings, times) {
    if (trails) {
      trails.begin();
      for (const p of plates) trails.add(p.path, times, i, settings.trailSeconds, trailColour(SCENE_LINES.force), settings.trailFrame);
      trails.end();
    }
    for (const p of plates) {
      const on = plateVectors(capture, p.plate, p.frame, i, p.cop, p.force);
      p.arrow.group.visible = on;
      if (on) p.arrow.set(p.cop, p.force.clone().multiplyScalar(1 / nPerMm));
      p.label.visible = !!p.frame && settings.labels;
    }
  }

  // The centre of pressure of every plate with an arrow now (mm).
  function pickables(i, out) {
    for (const p of plates) if (p.arrow.group.visible) out.push({ item: p.item, x: p.cop.x, y: p.cop.y, z: p.cop.z });
  }

  // Writes plate `id`'s centre of pressure into `out`; false with no arrow now, null when no such plate.
  function position(id, out) {
    const p = plates.find((x) => x.item.id === id);
    if (!p) return null;
    if (!p.arrow.group.visible) return false;
    out.copy(p.cop);
    return true;
  }

  return { update, pickables, position, nPerMm };
}
