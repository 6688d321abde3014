// Everything the 3D view draws for one capture or measurement: the floor and axes sized to the
// data, and each file's bodies, markers, skeleton segments and force plates (whose legend goes in
// `overlay`); what moves, for the camera to frame (motionBox, extent). Built once when a capture
// opens; update(i) only writes into its buffers; detach() takes it out of the scene, dispose()
// releases it all (geometries, materials, labels).
import * as THREE from 'three';
import { ownMarkers } from './body-markers.js';
import { createBodies } from './bodies.js';
import { boneSizes, createBones } from './bones.js';
import { createForcePlates, forceScale, plateExtent } from './forceplates.js';
import { buildAxes, buildGrid } from './grid.js';
import { createMarkers } from './markers.js';
import { createSkeleton } from './skeleton.js';

const TRAIL_MAX_SECONDS = 10;
const TRAIL_MAX_SEGMENTS = 3000; // per body; longer windows are sampled with a stride
const SAMPLES_FOR_BOUNDS = 4000; // per item
const SAMPLES_FOR_MOTION = 100000; // of every item together, for the percentiles
const MOTION_QUANTILES = [0.01, 0.99]; // what moves, robust to a stray sample: 1st to 99th percentile
const MOVING = { body: 'bodies', marker: 'markers', segment: 'segments' }; // item type -> capture arrays
const BODY_SPAN = 2; // a glyph's size in its own markers' largest distance from the body's origin
const MIN_BODY_SIZE = 20; // mm
export const DEFAULT_BOUNDS = new THREE.Box3(new THREE.Vector3(-1000, -1000, 0), new THREE.Vector3(1000, 1000, 1000));

// The box of what `items` ({ x, y, z, tracked }) were at over the capture, each axis from its
// MOTION_QUANTILES of the tracked samples (about `samples` of them in all); empty when none.
export function motionBox(items, samples = SAMPLES_FOR_MOTION) {
  const total = items.reduce((n, it) => n + it.x.length, 0);
  const stride = Math.max(1, Math.ceil(total / samples));
  const axes = [[], [], []];
  for (const it of items) {
    for (let i = 0; i < it.x.length; i += stride) {
      const [x, y, z] = [it.x[i], it.y[i], it.z[i]];
      if (it.tracked[i] && Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)) axes[0].push(x), axes[1].push(y), axes[2].push(z);
    }
  }
  const box = new THREE.Box3();
  if (!axes[0].length) return box;
  const [lo, hi] = axes.map((a) => Float64Array.from(a).sort()).reduce(
    ([l, h], a) => [[...l, a[Math.floor(MOTION_QUANTILES[0] * (a.length - 1))]], [...h, a[Math.ceil(MOTION_QUANTILES[1] * (a.length - 1))]]],
    [[], []],
  );
  return box.set(new THREE.Vector3(...lo), new THREE.Vector3(...hi));
}

// `box` grown about its centre to at least `size` (mm) along each axis, in place.
function atLeast(box, size) {
  for (const a of ['x', 'y', 'z']) {
    const grow = Math.max(0, size - (box.max[a] - box.min[a])) / 2;
    box.min[a] -= grow;
    box.max[a] += grow;
  }
  return box;
}

// Each body's own glyph size (mm) where it has markers of its own in any file of the model
// (scene/body-markers.js): item id -> size. reach: how far from a body its markers may be.
function ownSizes(model, reach) {
  const markers = model.items.filter((it) => it.type === 'marker').map((it) => ({ it, data: model.files[it.file].capture.markers[it.index] }));
  const sizes = new Map();
  if (!markers.length) return sizes;
  for (const body of model.items.filter((it) => it.type === 'body')) {
    const file = model.files[body.file];
    const data = file.capture.bodies[body.index];
    const candidates = markers.map(({ it, data: m }) => ({
      ...m,
      name: it.name,
      at: it.file === body.file ? (j) => j : (j) => model.sampleAt(it.file, file.time[j]),
    }));
    const own = ownMarkers({ name: body.name, ...data }, candidates, reach);
    if (own.markers.length) sizes.set(body.id, Math.max(MIN_BODY_SIZE, BODY_SPAN * own.radius));
  }
  return sizes;
}

// Bounds of every tracked position (bodies, markers, segments) and of the force plates, sampled:
// the plates' corners and their arrows' MOTION_QUANTILES (a stray centre of pressure left out).
// What the floor is sized to, and what Fit frames where nothing moves (a force file alone).
export function dataBounds(capture, nPerMm) {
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
  const plates = plateExtent(capture, nPerMm);
  for (const c of plates.corners) box.expandByPoint(c);
  return box.union(motionBox([plates.drawn]));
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
  const bodies = createBodies({ ...common, items: own('body'), size: ctx.bodySize, sizes: ctx.bodySizes, trailCapacity });
  parts.push({
    update: (i, settings) => bodies.update(i, settings, capture.time),
    pickables: bodies.pickables,
    position: (id, i, out) => bodies.position(id, out),
    bodies,
  });
  // Segments from markers: bones, and their bodies' triads alone (no cube over the joint).
  const bones = createBones({ ...common, items: own('body') });
  if (bones) {
    for (const id of bones.boned) bodies.setGlyph(id, 'axes');
    parts.push({ update: (i) => bones.update(i), pickables: () => {}, position: () => null, bones });
  }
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
    createForcePlates({ ...common, items: own('plate'), overlay: file.index === ctx.legendFile ? ctx.overlay : null, nPerMm: ctx.nPerMm, trailCapacity }),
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
  const moving = (f) => Object.values(MOVING).flatMap((k) => f.capture[k] ?? []);
  const motion = motionBox(files.flatMap(moving));
  root.add(buildAxes(bounds, grid, labels, disposables, motion));

  // Body models: sized from the data, not from the file (it says nothing about the object).
  const size = new THREE.Vector3();
  bounds.getSize(size);
  const bodySize = Math.min(1500, Math.max(120, size.length() * 0.36)); // a glyph's size (scene/shapes.js)
  const bodySizes = new Map([...ownSizes(model, bodySize * 0.5), ...boneSizes(model)]);
  const ctx = { root, labels, disposables, bodySize, bodySizes, viewWidth, dotTexture, nPerMm, overlay, legendFile: plateFiles[0]?.index };
  const parts = files.flatMap((f) => fileParts(model, f, ctx).map((part) => ({ part, file: f.index })));
  const at = (file, i) => model.indexIn(file, i);
  const ordered = [...parts].sort((a, b) => (b.file === model.base) - (a.file === model.base)); // the time base's first
  const allBodies = ordered.filter((p) => p.part.bodies).map((p) => p.part.bodies);
  const allMarkers = ordered.filter((p) => p.part.markers).map((p) => p.part.markers);
  const allBones = ordered.filter((p) => p.part.bones).map((p) => p.part.bones);

  // What moves (bodies, markers, segments: not the floor, the plates or the origin), with room
  // for the largest glyph: what Fit frames. The data's bounds (plates) where nothing is tracked.
  const glyphReach = 0.5 * Math.max(0, ...model.items.filter((it) => it.type === 'body').map((it) => bodySizes.get(it.id) ?? bodySize));
  const framed = motion.isEmpty() ? bounds.clone() : atLeast(motion.clone().expandByScalar(glyphReach / 2), 2 * glyphReach);
  const dataOf = (it) => (MOVING[it.type] ? files[it.file].capture[MOVING[it.type]]?.[it.index] : null);
  let glyphScale = 1;

  return {
    root, // the group of everything drawn (scene/reference.js sets its matrix)
    bounds,
    frameBox: framed,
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
    // What Follow frames of item `id`: { size: its glyph's size as drawn (mm; 0 for a marker or
    // segment), radius: half the diagonal of what it moves through (motionBox, mm) }; null: no such item.
    extent(id) {
      const it = model.items.find((x) => x.id === id);
      const data = it && dataOf(it);
      if (!data) return null;
      const box = motionBox([data], 20000);
      const size = allBodies.map((b) => b.sizeOf(id)).find((s) => s != null) ?? 0;
      return { size: size * glyphScale, radius: box.isEmpty() ? 0 : box.getSize(new THREE.Vector3()).length() / 2 };
    },
    // Glyphs (and marker dots) drawn k times their size: larger when presenting.
    setGlyphScale(k) {
      glyphScale = k;
      for (const { part } of parts) {
        part.bodies?.setGlyphScale(k);
        part.markers?.setPointScale(k);
      }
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
      bones: allBones.reduce((n, b) => n + b.describe().bones, 0), // segments from markers drawn as bones now
    }),
    detach: () => scene.remove(root),
    dispose() {
      scene.remove(root);
      for (const d of disposables) d.dispose();
      labels.clear();
    },
  };
}
