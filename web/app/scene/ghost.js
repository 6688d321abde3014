// The compared capture's ghosts in the 3D view: its bodies, markers, skeleton segments and force
// plates drawn by the same parts as the open capture's (bodies.js, markers.js, skeleton.js,
// forceplates.js: the arrows at the open capture's scale), semi-transparent, without trails, at
// the compared time (main time - offset, state/compare.js). A body's glyph is a faint fill inside
// a dashed outline, as the compared series are dashed in the plots, so it is told from the open
// trial's solid one in either theme. Every compared item is drawn, matched or not; a matched one
// takes its match's colour, and its label (the pointer's tip) names the compared trial. With
// Names on, a body is named in the view as "Wand · reach_02" in a dashed outline (the open
// trial's names are solid); markers, segments and plates are not named. Ids are 'cmp:<id>'.
import * as THREE from 'three';
import { createBodies } from './bodies.js';
import { createMarkers } from './markers.js';
import { createSkeleton } from './skeleton.js';
import { pickGroup } from './picking.js';
import { createForcePlates, forceScale } from './forceplates.js';
import { sampleWithin } from '../../lib/nearest.js';
import { ink, onThemeChange } from '../theme.js';

export const GHOST_OPACITY = 0.5;
const GHOST_FILL_OPACITY = 0.15; // a body glyph's faces, inside its dashed outline
const OUTLINE_ANGLE_DEG = 20; // faces meeting at more than this get an outline edge
const DASH = 0.05; // the outline's dash and gap, in glyph sizes
const GHOST_SETTINGS = { labels: false, trailSeconds: 0, selected: '', follow: '' };

// The ghost items of one compared file: ids 'cmp:<id>', labels marked, the match's colour, and
// a click on one reveals its match's plot (picking.js pickGroup); an unmatched one has none.
function ghostItems(cmp, file) {
  const matchOf = new Map(cmp.matches.map((m) => [m.cmp, m.main]));
  return cmp.model.items
    .filter((it) => it.file === file && ['body', 'marker', 'segment', 'plate'].includes(it.type))
    .map((it) => {
      const main = matchOf.get(it);
      return { ...it, id: `cmp:${it.id}`, label: `${it.label} · ${cmp.name} (compared)`, viewLabel: `${it.label} · ${cmp.name}`, color: main?.color ?? it.color, pickGroup: main ? pickGroup(main) : null };
    });
}

// The materials under `root`, each made see-through and kept at its opacity by hold() (a body
// drawn tracked is made solid and unblended by bodies.js: blending is set back too).
function ghostMaterials(root, opacityOf = () => GHOST_OPACITY) {
  const mats = new Map();
  root.traverse((o) => [].concat(o.material ?? []).forEach((m) => mats.set(m, opacityOf(m))));
  const hold = () => {
    for (const [m, opacity] of mats) {
      if (m.opacity !== opacity || m.depthWrite || m.blending !== THREE.NormalBlending) {
        m.transparent = true;
        m.opacity = opacity;
        m.depthWrite = false;
        m.blending = THREE.NormalBlending;
      }
    }
  };
  hold();
  return hold;
}

// A dashed outline on each body glyph (a lit mesh) under `root`, drawn with it (a child: its pose
// and visibility), in the glyph's colour as the theme inks it (theme.js ink: dark enough on the
// light background); returns the glyphs' materials, to be drawn faint.
function outlineGlyphs(root, size, disposables) {
  const fills = new Set();
  const glyphs = [];
  root.traverse((o) => o.isMesh && o.material?.isMeshLambertMaterial && glyphs.push(o));
  const inked = [];
  for (const mesh of glyphs) {
    const edges = new THREE.EdgesGeometry(mesh.geometry, OUTLINE_ANGLE_DEG);
    const color = `#${mesh.material.color.getHexString()}`;
    const mat = new THREE.LineDashedMaterial({ color: ink(color), dashSize: DASH * size, gapSize: DASH * size, transparent: true });
    const outline = new THREE.LineSegments(edges, mat);
    outline.computeLineDistances();
    mesh.add(outline);
    inked.push({ mat, color, edges });
    fills.add(mesh.material);
  }
  const offTheme = onThemeChange(() => inked.forEach(({ mat, color }) => mat.color.set(ink(color))));
  disposables.push(...inked.flatMap((o) => [o.mat, o.edges]), { dispose: offTheme });
  return fills;
}

// One compared file's parts in their own group (hidden when the compared time is outside it).
function fileGhost(cmp, file, ctx) {
  const { capture } = file;
  const group = new THREE.Group();
  ctx.root.add(group);
  const items = ghostItems(cmp, file.index);
  const common = { capture, root: group, labels: ctx.labels, disposables: ctx.disposables, trailCapacity: 2 };
  const of = (type) => items.filter((it) => it.type === type);
  const parts = [];
  let fills = new Set();
  let bodies = null; // named when Names is on
  if (of('body').length) {
    bodies = createBodies({ ...common, items: of('body'), size: ctx.bodySize, labelClass: 'body ghost' });
    parts.push(bodies);
    fills = outlineGlyphs(group, ctx.bodySize, ctx.disposables);
  }
  if (of('marker').length) parts.push(createMarkers({ ...common, items: of('marker'), pointSize: ctx.pointSize, dotTexture: ctx.dotTexture }));
  if (of('segment').length) parts.push(createSkeleton({ ...common, items: of('segment'), size: Math.max(40, ctx.bodySize * 0.12) }));
  if (of('plate').length) parts.push(createForcePlates({ ...common, items: of('plate'), overlay: null, nPerMm: ctx.nPerMm ?? forceScale(capture) }));
  const hold = ghostMaterials(group, (m) => (fills.has(m) ? GHOST_FILL_OPACITY : m.isLineDashedMaterial ? 1 : GHOST_OPACITY));
  let k = -1;
  return {
    // Poses at compared time t (s); the bodies named where `names` (the Names setting).
    update(t, names) {
      k = sampleWithin(capture.time, t);
      group.visible = k >= 0;
      if (k < 0) {
        bodies?.update(-1, GHOST_SETTINGS, capture.time); // no names left behind
        return;
      }
      const named = names ? { ...GHOST_SETTINGS, labels: true } : GHOST_SETTINGS;
      for (const p of parts) p.update(k, p === bodies ? named : GHOST_SETTINGS, capture.time);
      hold();
    },
    pickables(out) {
      if (k >= 0) for (const p of parts) p.pickables(k, out);
    },
  };
}

// comparison: state/compare.js; bounds(): the open content's bounds (glyph sizes as its own);
// nPerMm(): its force arrows' scale (undefined without plates); index(): the playhead's frame;
// onChange(): redraw. update(i) poses the ghosts at frame i.
export function createGhost({ scene, labels, dotTexture, comparison, store, bounds, nPerMm = () => undefined, index, viewWidth, onChange }) {
  let built = null; // { root, files, disposables, labels }

  function clear() {
    if (!built) return;
    scene.remove(built.root);
    for (const d of built.disposables) d.dispose();
    built.labels.clear();
    built = null;
  }

  function build(cmp) {
    clear();
    if (!cmp) return;
    const root = new THREE.Group();
    scene.add(root);
    const size = new THREE.Vector3();
    (bounds() ?? new THREE.Box3(new THREE.Vector3(), new THREE.Vector3(1000, 1000, 1000))).getSize(size);
    const scope = labels.scope();
    const ctx = {
      root,
      labels: scope,
      disposables: [],
      dotTexture,
      bodySize: Math.min(1500, Math.max(120, size.length() * 0.36)), // as scene/content.js sizes glyphs
      pointSize: viewWidth() < 600 ? 8 : 11,
      nPerMm: nPerMm(),
    };
    const files = cmp.model.files.map((f) => fileGhost(cmp, f, ctx));
    built = { root, files, disposables: ctx.disposables, labels: scope };
    update(index());
  }

  function update(i) {
    if (!built || !store.model) return;
    const t = comparison.timeAt(i);
    for (const f of built.files) f.update(t, !!store.settings.labels);
  }

  comparison.on('change', (cmp) => {
    build(cmp);
    onChange();
  });
  comparison.on('offset', () => {
    update(index());
    onChange();
  });

  return {
    update,
    // The group every ghost is drawn under (null before a comparison): the reference frame's.
    get root() {
      return built?.root ?? null;
    },
    // What can be pointed at: { item, x, y, z } of every ghost drawn (item ids 'cmp:<id>').
    pickables(out = []) {
      if (built) for (const f of built.files) f.pickables(out);
      return out;
    },
    dispose: clear,
  };
}
