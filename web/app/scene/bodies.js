// Rigid bodies in 3D: each a glyph (a small cube and axis triad by default; axes alone, aircraft,
// quadcopter, box or none per body) or an attached mesh at its pose, its name, and its trail
// (all bodies' trails in one draw call). A glyph is drawn at its body's own size (the span of its
// markers, scene/body-markers.js) where it has one, times the view's glyph scale (larger when
// presenting). Between tracked frames a body stays where it was last seen, drawn stale
// (see-through, its name dashed: 'not tracked').
import * as THREE from 'three';
import { glyphGeometry, paintTriad, triadGeometry } from './shapes.js';
import { onThemeChange } from '../theme.js';
import { createAxisLines } from './axis-lines.js';
import { createTrails, trailColour } from './trails.js';

const STALE_OPACITY = 0.22;
// Trail segments of all bodies together (scene/trail-lines.js, four vertices a segment), shared
// out between the bodies: up to 20 bodies keep trails.js's 240 each, 50 bodies 96 each (a 10 s
// trail then has a segment every 104 ms). What a frame costs on a software rasteriser goes with
// the segments: 50 bodies with 10 s trails, GPU-process CPU a frame, medians of 5 interleaved
// runs, 187 ms at 240 each, 152 at 96, 125 without trails.
const TRAIL_SEGMENTS_ALL_BODIES = 4800;
// Under this many bodies every name shows and every triad is 3D arrows. From it (a swarm of 50
// drones), as many names as fit without overlapping show, in file order, as markers' names do
// (scene/labels.js declutter), and the triads are lines, all in one draw call
// (scene/axis-lines.js), but for the selected and the followed body's.
export const SWARM_FROM = 9;
const SWARM_TRIAD_PX = 2;
// A glyph's half-size in glyph sizes (shapes.js: the default cube is 0.2 across with its triad,
// a box 0.5 long, the aircraft and the quadcopter 1.0 across): where grid ticks keep off.
const CLEARANCE = { glyph: 0.2, axes: 0.1, box: 0.3, aircraft: 0.5, quadcopter: 0.5, none: 0.05 };

// For each frame, the last frame at or before it that was tracked (-1: none yet).
export function lastTrackedIndex(tracked) {
  const out = new Int32Array(tracked.length);
  let last = -1;
  for (let i = 0; i < tracked.length; i++) {
    if (tracked[i]) last = i;
    out[i] = last;
  }
  return out;
}

// stale: the body is drawn at its last tracked pose, not at this frame's.
function setStale(body, stale) {
  if (body.stale === stale) return;
  body.stale = stale;
  for (const mat of body.materials) {
    mat.opacity = stale ? STALE_OPACITY : 1;
    mat.depthWrite = !stale;
    // Solid, no blending: a software rasteriser then skips reading the colour buffer (the same
    // program: opacity is 1); 50 bodies, about 3 ms a frame.
    mat.blending = stale ? THREE.NormalBlending : THREE.NoBlending;
  }
  body.label.el.classList.toggle('stale', stale);
}

// items: the model's body items (named in the view by viewLabel, else label); size: a glyph's
// size in mm; sizes: item id -> that body's own glyph size (mm), for those that have one;
// trailCapacity: segments per body; labelClass: the names' classes. One closure: the
// bodies, their shared glyph geometries (drawn scaled per body) and trails are used by every method.
export function createBodies({ items, capture, root, labels, disposables, size, sizes = new Map(), trailCapacity, labelClass = 'body' }) {
  const triadLength = size * 0.5;
  const triadGeom = triadGeometry(triadLength, size * 0.01);
  const shapes = new Map(); // glyph kind -> geometry, shared by the bodies
  let glyphScale = 1; // the view's (setGlyphScale)
  // How far from a body's origin grid ticks keep, in mm, for its glyph kind or attached mesh.
  const clearance = (body) => size * body.scale * glyphScale * (body.mesh ? 0.5 : CLEARANCE[body.kind] ?? CLEARANCE.glyph);
  const offTheme = onThemeChange(() => paintTriad(triadGeom));
  disposables.push(triadGeom, { dispose: () => shapes.forEach((g) => g?.dispose()) }, { dispose: offTheme });
  const shape = (kind) => {
    if (!shapes.has(kind)) shapes.set(kind, glyphGeometry(kind, size));
    return shapes.get(kind);
  };
  const perItem = Math.max(2, Math.min(trailCapacity, Math.floor(TRAIL_SEGMENTS_ALL_BODIES / Math.max(1, items.length))));
  const trails = createTrails({ capacity: perItem * items.length, perItem, linewidth: 2.5, disposables });
  root.add(trails.line);
  const swarm = items.length >= SWARM_FROM;
  const axisLines = swarm ? createAxisLines(items.length, SWARM_TRIAD_PX) : null;
  if (axisLines) {
    root.add(axisLines.object);
    disposables.push(axisLines);
  }

  const bodies = items.map((item) => {
    const data = capture.bodies[item.index];
    const group = new THREE.Group();
    group.matrixAutoUpdate = false;
    const bodyMat = new THREE.MeshLambertMaterial({ color: item.color, transparent: true });
    const triadMat = new THREE.MeshBasicMaterial({ vertexColors: true, transparent: true });
    disposables.push(bodyMat, triadMat);
    const glyph = new THREE.Mesh(shape('glyph'), bodyMat);
    const axes = new THREE.Mesh(triadGeom, triadMat);
    axes.visible = !swarm;
    group.add(glyph, axes);
    group.visible = false;
    root.add(group);

    const label = labels.add(item.viewLabel ?? item.label, labelClass, { declutter: swarm, stack: !swarm }); // two bodies side by side: both named
    const obstacle = labels.addObstacle(); // no grid tick over the glyph
    label.el.style.setProperty('--c', item.color);
    label.dy = -28;
    const body = {
      item, data, group, glyph, axes, kind: 'glyph', mesh: null, scale: (sizes.get(item.id) ?? size) / size,
      materials: [bodyMat, triadMat], stale: null, lastTracked: lastTrackedIndex(data.tracked), label, obstacle,
    };
    resize(body);
    return body;
  });

  // The glyph and triad at the body's own size times the view's glyph scale (a mesh is drawn as
  // it is, in mm, with the triad at that size too).
  function resize(body) {
    const k = body.scale * glyphScale;
    body.glyph.scale.setScalar(k);
    body.axes.scale.setScalar(k);
    body.obstacle.radius = clearance(body);
  }

  // Whether body draws its triad: with any glyph but 'none', and with an attached mesh.
  const hasTriad = (body) => body.kind !== 'none' || !!body.mesh;

  // The glyph shown: a mesh when one is attached (with the triad), else the chosen kind; and how
  // far from the body's origin grid ticks keep (about the glyph's half-size; the triad's arrows
  // may pass over a tick).
  function show(body) {
    const g = body.mesh ? null : shape(body.kind);
    body.obstacle.radius = clearance(body);
    body.glyph.visible = !!g;
    if (g) body.glyph.geometry = g;
    body.axes.visible = hasTriad(body) && !swarm;
  }

  // Poses at frame i; names shown when settings.labels; trails over settings.trailSeconds.
  function update(i, settings, times) {
    trails.begin();
    bodies.forEach((body, n) => {
      const { data, group, lastTracked } = body;
      const k = data.tracked[i] ? i : lastTracked[i] ?? -1;
      const r = data.rotation;
      const o = 9 * k;
      if (k < 0 || !Number.isFinite(r[o]) || !Number.isFinite(data.x[k])) {
        // Never tracked yet: nothing to show (and never at the origin).
        group.visible = false;
        body.label.visible = false;
        body.obstacle.visible = false;
        axisLines?.set(n, group.matrix, 0, 0);
        return;
      }
      // Rot[] is column-major: R = [[r0 r3 r6],[r1 r4 r7],[r2 r5 r8]]; Matrix4.set is row-major.
      group.matrix.set(
        r[o], r[o + 3], r[o + 6], data.x[k],
        r[o + 1], r[o + 4], r[o + 7], data.y[k],
        r[o + 2], r[o + 5], r[o + 8], data.z[k],
        0, 0, 0, 1,
      );
      group.matrixWorldNeedsUpdate = true;
      group.visible = true;
      setStale(body, k !== i);
      body.label.visible = settings.labels;
      body.label.first = body.item.id === settings.selected || body.item.id === settings.follow;
      body.label.position.set(data.x[k], data.y[k], data.z[k]);
      body.obstacle.position.copy(body.label.position);
      body.obstacle.visible = !swarm;
      if (swarm) {
        // The selected or followed body keeps its 3D arrows; the others' triads are lines.
        const triad = hasTriad(body);
        body.axes.visible = triad && body.label.first;
        axisLines.set(n, group.matrix, triadLength * body.scale * glyphScale, !triad || body.label.first ? 0 : body.stale ? STALE_OPACITY : 1);
      }
      trails.add(data, times, i, settings.trailSeconds, trailColour(body.item.color), settings.trailFrame);
    });
    trails.end();
    axisLines?.done();
  }

  // What can be pointed at now: { item, x, y, z, stale } of every drawn body (mm).
  function pickables(i, out) {
    for (const b of bodies) {
      if (!b.group.visible) continue;
      const e = b.group.matrix.elements;
      out.push({ item: b.item, x: e[12], y: e[13], z: e[14], stale: !b.data.tracked[i] });
    }
  }

  const byId = (id) => bodies.find((b) => b.item.id === id);

  // Writes where body `id` is drawn into `out`; false when it is not drawn, null: not a body.
  function position(id, out) {
    const body = byId(id);
    if (!body) return null;
    if (!body.group.visible) return false;
    out.setFromMatrixPosition(body.group.matrix);
    return true;
  }

  return {
    update,
    pickables,
    position,
    // Every glyph drawn k times its size (the next update draws it).
    setGlyphScale(k) {
      glyphScale = k;
      bodies.forEach(resize);
    },
    // A body's glyph size as drawn (mm, before the view's glyph scale), or null: not a body here.
    sizeOf: (id) => (byId(id) ? byId(id).scale * size : null),
    // Body `id` drawn as `kind` (shapes.js GLYPHS); false when there is no such body.
    setGlyph(id, kind) {
      const b = byId(id);
      if (!b) return false;
      b.kind = kind;
      show(b);
      return true;
    },
    // Attaches `object` (a THREE.Object3D in the body's frame, mm) to body `id`, replacing any
    // mesh before; null detaches. The caller owns the object's geometries and materials.
    setMesh(id, object) {
      const b = byId(id);
      if (!b) return false;
      if (b.mesh) b.group.remove(b.mesh);
      b.mesh = object;
      if (object) b.group.add(object);
      show(b);
      return true;
    },
    // For tests and the benchmark: { id: { kind, mesh } } and the trail segments drawn.
    describe: () => ({
      glyphs: Object.fromEntries(bodies.map((b) => [b.item.id, { kind: b.kind, mesh: !!b.mesh, size: b.scale * size * glyphScale }])),
      trailSegments: trails.count,
      trail: { drawn: trails.drawnCount(), uploaded: trails.uploaded, slots: trails.slots },
      // Triads drawn now: as 3D arrows, and as lines (a swarm's).
      triads: {
        arrows: bodies.filter((b) => b.group.visible && b.axes.visible).length,
        lines: axisLines?.drawn() ?? 0,
      },
    }),
  };
}
