// Everything the 3D view draws for one capture or measurement: the floor and axes sized to the
// data, and each file's bodies, markers, skeleton segments and force plates (whose legend goes in
// `overlay`). Built once when a capture opens; update(i) only writes into its buffers;
// detach() takes it out of the scene, dispose() releases it all (geometries, materials, labels).
import * as THREE from 'three';
import { createBodies } from './bodies.js';
import { createForcePlates, forceScale, plateBounds } from './forceplates.js';
import { buildAxes, buildGrid } from './grid.js';
import { createMarkers } from './markers.js';
import { createSkeleton } from './skeleton.js';

const TRAIL_MAX_SECONDS = 10;
const TRAIL_MAX_SEGMENTS = 3000; // per body; longer windows are sampled with a stride
const SAMPLES_FOR_BOUNDS = 4000; // per item
export const DEFAULT_BOUNDS = new THREE.Box3(new THREE.Vector3(-1000, -1000, 0), new THREE.Vector3(1000, 1000, 1000));

// Bounds of every tracked position (bodies, markers, segments) and of the force plates, sampled.
function dataBounds(capture, nPerMm) {
  const box = new THREE.Box3();
  const point = new THREE.Vector3();
  const items = [...(capture.bodies ?? []), ...(capture.markers ?? []), ...(capture.segments ?? [])];
  for (const it of items) {
    const n = it.x.length;
    const stride = Math.max(1, Math.floor(n / SAMPLES_FOR_BOUNDS));
    for (let i = 0; i < n; i += stride) {
      if (!it.tracked[i]) continue;
      const x = it.x[i];
      const y = it.y[i];
      const z = it.z[i];
      if (Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)) box.expandByPoint(point.set(x, y, z));
    }
  }
  return plateBounds(capture, box, nPerMm);
}

// The parts one file draws (its bodies and markers), each with update(i, settings),
// pickables(i, out) and position(id, i, out) at that file's own sample i; `ctx` holds what every
// file shares (root, labels, disposables, sizes).
function fileParts(model, file, ctx) {
  const { capture } = file;
  const frames = capture.time.length;
  const span = frames > 1 ? capture.time[frames - 1] - capture.time[0] : 0;
  const freq = file.frequency > 0 ? file.frequency : frames > 1 ? (frames - 1) / Math.max(1e-9, span) : 100;
  const trailCapacity = Math.min(TRAIL_MAX_SEGMENTS, Math.ceil(TRAIL_MAX_SECONDS * freq) + 1);
  const own = (type) => model.items.filter((it) => it.type === type && it.file === file.index);
  const common = { capture, root: ctx.root, labels: ctx.labels, disposables: ctx.disposables };
  const parts = [];
  const bodies = createBodies({ ...common, items: own('body'), size: ctx.bodySize, trailCapacity });
  parts.push({
    update: (i, settings) => bodies.update(i, settings, capture.time),
    pickables: bodies.pickables,
    position: (id, i, out) => bodies.position(id, out),
    bodies,
  });
  const markerItems = own('marker');
  if (markerItems.length) {
    const markers = createMarkers({ ...common, items: markerItems, pointSize: ctx.viewWidth < 600 ? 8 : 11, dotTexture: ctx.dotTexture, trailCapacity });
    parts.push({
      update: (i, settings) => markers.update(i, settings, capture.time),
      pickables: markers.pickables,
      position: markers.position,
      markers,
    });
  }
  // Skeleton segments and force plates: their position(id, out) is at the last update's sample.
  const kinds = [
    createSkeleton({ ...common, items: own('segment'), size: Math.max(40, ctx.bodySize * 0.12), trailCapacity }),
    createForcePlates({ ...common, items: own('plate'), overlay: file.index === ctx.legendFile ? ctx.overlay : null, nPerMm: ctx.nPerMm }),
  ];
  for (const k of kinds) {
    parts.push({
      update: (i, settings) => k.update(i, settings, capture.time),
      pickables: k.pickables,
      position: (id, i, out) => k.position(id, out),
    });
  }
  return parts;
}

// model: the store's model (one or several files); scene: the THREE.Scene to add to; viewWidth:
// the view's CSS width. update(i)/pickables(i)/position(id, i) take the time base's frame i and
// give each file its own nearest sample (model.indexIn).
export function buildContent(model, { scene, labels, dotTexture, viewWidth, overlay }) {
  const files = model.files;
  const disposables = [];
  const root = new THREE.Group();
  scene.add(root);

  const box = new THREE.Box3();
  // One force scale for every plate of the set (the largest file's), and one legend (the first
  // force file's): the bounds hold the arrows as drawn.
  const plateFiles = files.filter((f) => f.capture.forcePlates?.length);
  const nPerMm = plateFiles.length ? Math.max(...plateFiles.map((f) => forceScale(f.capture))) : undefined;
  for (const f of files) box.union(dataBounds(f.capture, nPerMm));
  const bounds = box.isEmpty() ? DEFAULT_BOUNDS.clone() : box.clone();
  const grid = buildGrid(bounds, labels, disposables);
  root.add(grid.grid);
  // Frame the data together with the floor right under it, so the view shows where things
  // are, not only how they move.
  const frameBox = bounds.clone();
  const c = new THREE.Vector3();
  bounds.getCenter(c);
  frameBox.expandByPoint(new THREE.Vector3(c.x, c.y, grid.zFloor));
  root.add(buildAxes(bounds, grid, labels, disposables));

  // Body models: sized from the data, not from the file (it says nothing about the object).
  const size = new THREE.Vector3();
  bounds.getSize(size);
  const bodySize = Math.min(1500, Math.max(120, size.length() * 0.36)); // a glyph's size (scene/shapes.js)
  const ctx = { root, labels, disposables, bodySize, viewWidth, dotTexture, nPerMm, overlay, legendFile: plateFiles[0]?.index };
  const parts = files.flatMap((f) => fileParts(model, f, ctx).map((part) => ({ part, file: f.index })));
  const at = (file, i) => model.indexIn(file, i);
  const ordered = [...parts].sort((a, b) => (b.file === model.base) - (a.file === model.base)); // the time base's first
  const allBodies = ordered.filter((p) => p.part.bodies).map((p) => p.part.bodies);
  const allMarkers = ordered.filter((p) => p.part.markers).map((p) => p.part.markers);

  return {
    root, // the group of everything drawn (scene/reference.js sets its matrix)
    bounds,
    frameBox,
    scale: { step: grid.step, major: grid.major },
    nPerMm, // the force arrows' scale, undefined without plates (scene/ghost.js draws at it)
    update(i, settings) {
      for (const { part, file } of parts) part.update(at(file, i), settings);
    },
    // Everything that can be pointed at at frame i: { item, x, y, z[, stale] } (mm).
    pickables(i) {
      const out = [];
      for (const { part, file } of parts) part.pickables(at(file, i), out);
      return out;
    },
    // Writes where item `id` is at frame i into `out`; false when it is not drawn now.
    position(id, i, out) {
      for (const { part, file } of parts) {
        const found = part.position(id, at(file, i), out);
        if (found !== null) return found;
      }
      return false;
    },
    // Glyphs and meshes of the bodies of every file (scene/bodies.js); false when no file has `id`.
    bodies: {
      setGlyph: (id, kind) => allBodies.some((b) => b.setGlyph(id, kind)),
      setMesh: (id, object) => allBodies.some((b) => b.setMesh(id, object)),
    },
    // For tests and the benchmark: the time base file's bodies and markers (bodies.js, markers.js),
    // with the glyphs of every file's bodies.
    describe: () => ({
      ...allBodies[0].describe(),
      glyphs: Object.assign({}, ...allBodies.map((b) => b.describe().glyphs)),
      markers: allMarkers[0]?.describe() ?? null,
    }),
    detach: () => scene.remove(root),
    dispose() {
      scene.remove(root);
      for (const d of disposables) d.dispose();
      labels.clear();
    },
  };
}
