// The Channels tab: every body, marker and channel with its tracked share, a box per item and a
// chip per plot group to show or hide its plots, a Mesh… button on a body's row (a file chooser:
// a phone cannot drop one on the row), a name filter, All and None, Segments from markers
// (ui/segments-form.js) and the Add form for derived series (ui/derive-form.js).
import { el } from '../dom.js';
import { fixed } from '../format.js';
import { MESH_EXTENSIONS } from '../scene/mesh.js';
import { createDeriveForm } from './derive-form.js';
import { createSegmentsForm } from './segments-form.js';
import { createPlotBuilder } from './plot-builder.js';

const QUANTITY_LABELS = { position: 'Position', angles: 'Angles', residual: 'Residual', values: 'Values' };
const TYPE_TITLES = { body: 'Rigid bodies', segment: 'Skeleton segments', plate: 'Force plates', marker: 'Markers', channel: 'Channels' };

// A body's Mesh… button and its file chooser; attachMesh(itemId, file) resolves once drawn.
function meshButton(item, attachMesh) {
  const button = el('button', 'btn small mesh-btn', 'Mesh…');
  button.type = 'button';
  button.title = `Draw a mesh (glTF/GLB, OBJ or STL) at ${item.label}'s pose; or drop the file on this row`;
  const input = el('input');
  Object.assign(input, { type: 'file', accept: MESH_EXTENSIONS.map((x) => `.${x}`).join(','), hidden: true });
  button.addEventListener('click', () => input.click());
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    button.disabled = true;
    attachMesh(item.id, file)
      .then(() => (button.textContent = 'Change mesh…'), () => null) // a failure is said by attachMesh
      .finally(() => (button.disabled = false));
  });
  return [button, input];
}

// One item's row: a box for all its plot groups, swatch, name, tracked share, a Mesh… button for a
// body (with attachMesh), and a chip per group where it has several. Returns { item, row, box,
// chips: [{ group, input }] }.
function itemRow(item, frames, store, attachMesh) {
  const row = el('li', 'channel-item');
  row.dataset.itemId = item.id; // a mesh dropped on a body's row is attached to it (ui/view-tools.js)
  const label = el('label', 'channel-name');
  const box = el('input');
  box.type = 'checkbox';
  box.addEventListener('change', () => store.setVisible(item.groups.map((g) => g.id), box.checked));
  const swatch = el('span', 'swatch');
  swatch.style.setProperty('--c', item.color);
  const name = el('span', 'name', item.label);
  name.title = item.label;
  const pct = el('span', `pct${item.trackedPct < 99.95 ? ' partial' : ''}`, `${fixed(item.trackedPct, 1)}%`);
  pct.title = `Tracked in ${item.tracked} of ${frames} frames`;
  label.append(box, swatch, name, pct);
  if (item.never) label.append(el('span', 'never', 'never tracked'));
  row.append(label);
  if (attachMesh && item.type === 'body') row.append(...meshButton(item, attachMesh));
  const chips = [];
  if (item.groups.length > 1) {
    const chipBox = el('span', 'chips');
    for (const g of item.groups) {
      const chip = el('label', 'chip');
      const input = el('input');
      input.type = 'checkbox';
      input.addEventListener('change', () => store.setVisible(g.id, input.checked));
      chip.append(input, el('span', null, QUANTITY_LABELS[g.quantity] ?? g.title));
      chipBox.append(chip);
      chips.push({ group: g, input });
    }
    row.append(chipBox);
  }
  return { item, row, box, chips };
}

// attachMesh(itemId, file): draws a mesh at a body (the scene's, saying what failed), or null
// without a 3D view. segments: state/segments.js (its form before the Add form), or null.
export function createChannelList(container, { store, deriver, custom = null, segments = null, attachMesh = null }) {
  const tools = el('div', 'channel-tools');
  const filter = el('input', 'channel-filter');
  filter.type = 'search';
  filter.placeholder = 'Filter by name';
  filter.setAttribute('aria-label', 'Filter channels by name');
  const all = el('button', 'btn small', 'All');
  const none = el('button', 'btn small', 'None');
  all.type = none.type = 'button';
  tools.append(filter, all, none);
  const body = el('div', 'channel-groups');
  const segmentsForm = segments ? [createSegmentsForm({ store, segments }).el] : [];
  container.append(tools, ...segmentsForm, createDeriveForm({ store, deriver, segments }).el, ...(custom ? [createPlotBuilder({ store, custom }).el] : []), body);

  let model = null;
  let rows = []; // { item, row, box, chips: [{group, input}] }

  const shownItems = () => rows.filter((r) => !r.row.hidden);
  all.addEventListener('click', () => store.setVisible(shownItems().flatMap((r) => r.item.groups.map((g) => g.id)), true));
  none.addEventListener('click', () => store.setVisible(shownItems().flatMap((r) => r.item.groups.map((g) => g.id)), false));
  filter.addEventListener('input', () => {
    const q = filter.value.trim().toLowerCase();
    for (const r of rows) r.row.hidden = q !== '' && !r.item.label.toLowerCase().includes(q);
  });

  function render(m) {
    model = m;
    rows = [];
    body.replaceChildren();
    filter.value = '';
    tools.hidden = m.items.length < 2;
    for (const type of ['body', 'segment', 'plate', 'marker', 'channel']) {
      const items = m.items.filter((it) => it.type === type);
      if (!items.length) continue;
      const section = el('section', 'channel-section');
      section.append(el('h3', null, `${TYPE_TITLES[type]} (${items.length})`));
      const ul = el('ul', 'channel-items');
      for (const item of items) {
        const r = itemRow(item, m.frames, store, attachMesh);
        ul.append(r.row);
        rows.push(r);
      }
      section.append(ul);
      body.append(section);
    }
  }

  function refresh() {
    for (const r of rows) {
      const on = r.item.groups.map((g) => store.isVisible(g.id));
      const n = on.filter(Boolean).length;
      r.box.checked = n > 0;
      r.box.indeterminate = n > 0 && n < on.length;
      r.chips.forEach((c, k) => (c.input.checked = on[k]));
      r.row.classList.toggle('on', n > 0);
    }
  }

  store.on('capture', render);
  store.on('visible', refresh);
  return {
    get model() {
      return model;
    },
  };
}
