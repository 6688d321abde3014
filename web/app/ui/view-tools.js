// The 3D view's toolbar: camera views, Follow (a list of the capture's bodies and markers), Shape
// (the glyph of the followed body, or of every body when none is followed), Trail length, Names;
// the grid scale badge; and a mesh file dropped onto a body's row in the Channels panel, which is
// attached to that body. They set store settings or ask the scene. Shape, Trail and Names sit in
// #tool-more-menu: in the row on a wide screen, behind the ⋯ button on a narrow one (CSS decides).
import { $, el, field } from '../dom.js';
import { length } from '../format.js';
import { MESH_EXTENSIONS } from '../scene/mesh.js';
import { GLYPH_LABELS } from '../scene/shapes.js';
import { createReferenceFrameSelect } from './reference-frame.js';

// The Shape select, first of the less used settings (#tool-more-menu).
function shapeSelect(scene) {
  const select = el('select');
  select.id = 'glyph';
  for (const kind of scene.glyphs ?? []) {
    const o = el('option', null, GLYPH_LABELS[kind] ?? kind);
    o.value = kind;
    select.append(o);
  }
  const shape = field('Shape', select, 'tool-field');
  shape.title = 'How bodies are drawn: the followed body, or every body when none is followed';
  $('#tool-more-menu').prepend(shape);
  return { field: shape, select };
}

// Drops of a mesh file (glTF/GLB, OBJ, STL) on a body's row ([data-item-id] in #panel-channels).
// A body of any file of a measurement ('b0', 'f1.b0').
function installMeshDrop(panel, { store, scene, notice }) {
  if (!panel) return;
  const bodyRow = (e) => {
    const row = e.target.closest?.('[data-item-id]');
    return row && store.model?.items.some((it) => it.id === row.dataset.itemId && it.type === 'body') ? row : null;
  };
  panel.addEventListener('dragover', (e) => {
    const row = bodyRow(e);
    if (row) row.classList.add('mesh-drop');
  });
  panel.addEventListener('dragleave', (e) => bodyRow(e)?.classList.remove('mesh-drop'));
  panel.addEventListener('drop', (e) => {
    const row = bodyRow(e);
    const file = e.dataTransfer?.files?.[0];
    row?.classList.remove('mesh-drop');
    if (!row || !file || !MESH_EXTENSIONS.includes(file.name.split('.').pop().toLowerCase())) return;
    e.preventDefault(); // taken: not opened as a capture (ui/drop.js)
    scene.attachMesh(row.dataset.itemId, file).catch((err) => notice?.show?.('No mesh attached', err.message, 'error'));
  });
}

// The ⋯ button opens and closes #tool-more-menu (only shown on a narrow screen or in
// presentation); a click elsewhere or Esc closes it. Returns close(): whether it was open.
function installMoreMenu(button, menu) {
  const set = (open) => {
    menu.classList.toggle('open', open);
    button.setAttribute('aria-expanded', String(open));
  };
  button.addEventListener('click', () => set(!menu.classList.contains('open')));
  document.addEventListener('pointerdown', (e) => {
    if (!menu.contains(e.target) && !button.contains(e.target)) set(false);
  });
  document.addEventListener('keydown', (e) => e.key === 'Escape' && set(false));
  return () => {
    const open = menu.classList.contains('open');
    set(false);
    return open;
  };
}

// Side and Front as they look at a subject walking along `p` (a progression, or null: the lab's
// +X forward): their titles name it.
function viewTitles(p) {
  const side = document.querySelector('[data-view="side"]');
  const front = document.querySelector('[data-view="front"]');
  if (!side || !front) return;
  if (!p) {
    side.title = 'Side view (from −Y)';
    front.title = 'Front view (from +X)';
    return;
  }
  const walk = p.treadmill ? `running or walking ${p.name} on a treadmill` : `walking ${p.name}`;
  side.title = `Side view: the sagittal plane, from the subject's right (${walk}, found from the markers)`;
  front.title = `Front view: the frontal plane, facing the subject (${walk})`;
}

// Returns { closeMenu(): whether the ⋯ menu was open (Esc closes it first: main.js),
// setProgression(p): Side and Front look at a subject walking along p (state/events.js) }.
export function createViewTools({ store, scene, notice }) {
  const closeMenu = installMoreMenu($('#tool-more'), $('#tool-more-menu'));
  document.querySelectorAll('[data-view]').forEach((b) => b.addEventListener('click', () => scene.setView(b.dataset.view)));

  const follow = $('#follow');
  follow.addEventListener('change', () => store.set('follow', follow.value));
  const badge = $('#scale-badge');
  const shape = scene.available ? shapeSelect(scene) : null;
  const bodies = () => store.model?.items.filter((i) => i.type === 'body') ?? [];
  shape?.select.addEventListener('change', () => {
    const followed = bodies().find((b) => b.id === store.settings.follow);
    for (const b of followed ? [followed] : bodies()) scene.setGlyph(b.id, shape.select.value);
  });
  installMeshDrop($('#panel-channels'), { store, scene, notice });
  createReferenceFrameSelect({ store, scene }); // Frame: lab or a body (ui/reference-frame.js)
  store.on('capture', (model) => {
    follow.replaceChildren();
    const none = document.createElement('option');
    none.value = '';
    none.textContent = '—';
    follow.append(none);
    for (const it of model.items.filter((i) => ['body', 'segment', 'marker'].includes(i.type))) {
      const o = document.createElement('option');
      o.value = it.id;
      o.textContent = it.label;
      follow.append(o);
    }
    follow.value = '';
    follow.disabled = follow.options.length < 2;
    if (shape) {
      shape.select.value = 'glyph';
      shape.field.hidden = !bodies().length;
    }
    const s = scene.scale;
    badge.textContent = s ? `Grid ${length(s.step)} · bold every ${length(s.major)}` : '';
  });

  const trail = $('#trail');
  const trailOut = $('#trail-value');
  const showTrail = (v) => (trailOut.textContent = v ? `${v} s` : 'off');
  trail.addEventListener('input', () => {
    showTrail(Number(trail.value));
    store.set('trailSeconds', Number(trail.value));
  });
  // Set elsewhere too (a link's trail=): the slider and its text follow.
  store.on('settings', (s, key) => {
    if (key !== 'trailSeconds') return;
    trail.value = String(s.trailSeconds);
    showTrail(s.trailSeconds);
  });
  store.on('capture', () => {
    trail.value = String(store.settings.trailSeconds); // short for a capture of many markers (state/store.js)
    showTrail(store.settings.trailSeconds);
  });

  const labels = $('#labels');
  const field = labels.closest('label');
  const title = field?.title ?? '';
  labels.addEventListener('change', () => {
    store.setLabels(labels.checked);
    if (field) field.title = title;
  });
  store.on('capture', (m) => {
    labels.checked = store.settings.labels;
    // Off for a capture of many markers (state/store.js): the box says why, where one looks.
    const markers = m.items.filter((it) => it.type === 'marker').length;
    if (field) field.title = !labels.checked && store.namesWanted ? `Off: ${markers} markers. Tick to show as many names as fit.` : title;
  });
  return {
    closeMenu,
    setProgression(p) {
      scene.setProgression(p);
      viewTitles(p);
    },
  };
}
