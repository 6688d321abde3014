// The Channels tab's "New plot…" form: choose items (bodies, markers, channels, ...; the derived
// series shown) and a component (X, Roll, Residual, a derived column), add them to the list of
// series, and make one plot of them all (plots/custom.js), as window.viewer.addPlot does.
// Names are file text: options and chips get them as textContent.
import { el, field } from '../dom.js';
import { columnLabel } from '../state/derived.js';
import { componentsOf, findComponent } from '../plots/custom-series.js';

const TYPES = [['body', 'Rigid bodies'], ['segment', 'Skeleton segments'], ['plate', 'Force plates'], ['marker', 'Markers'], ['channel', 'Channels']];
const DERIVED_PREFIX = 'derived:';
const LIST_ROWS = 7;

// A row of the form (dom.js field), cls: a class more.
const row = (text, control, cls = '') => field(text, control, `plot-builder-row ${cls}`.trim(), 'plot-builder-label');

// The items <select>: per type (and file, in a measurement) an optgroup, then the derived series.
function fillItems(select, model, derived) {
  const keep = new Set([...select.selectedOptions].map((o) => o.value));
  select.replaceChildren();
  const several = model.files.length > 1;
  const add = (label, entries) => {
    if (!entries.length) return;
    const group = el('optgroup');
    group.label = label;
    for (const [value, text] of entries) {
      const o = el('option', null, text);
      o.value = value;
      o.selected = keep.has(value);
      group.append(o);
    }
    select.append(group);
  };
  for (const f of model.files) {
    for (const [type, title] of TYPES) {
      const items = model.items.filter((it) => it.type === type && it.file === f.index);
      add(several ? `${title} · ${f.name}` : title, items.map((it) => [it.id, it.label]));
    }
  }
  add('Derived series', derived.map((d) => [`${DERIVED_PREFIX}${d.spec}`, d.name]));
}

export function createPlotBuilder({ store, custom }) {
  const root = el('details', 'plot-builder');
  const summary = el('summary', 'btn small plot-builder-summary', 'New plot…');
  const form = el('form', 'plot-builder-form');
  const items = el('select', 'plot-builder-items');
  items.multiple = true;
  items.size = LIST_ROWS;
  items.setAttribute('aria-label', 'Items to plot');
  const component = el('select', 'plot-builder-component');
  component.setAttribute('aria-label', 'Series of the items');
  const addButton = el('button', 'btn small plot-builder-add', 'Add to plot');
  addButton.type = 'button';
  const chosen = el('ul', 'plot-builder-chosen');
  const status = el('output', 'plot-builder-status');
  const make = el('button', 'btn small primary plot-builder-make', 'Make plot');
  make.type = 'submit';
  const clear = el('button', 'btn small plot-builder-clear', 'Clear');
  clear.type = 'button';
  const actions = el('div', 'plot-builder-actions');
  actions.append(status, clear, make);
  const hint = el('p', 'plot-builder-hint', 'Choose one or more items (Ctrl or Shift to pick several), a series, then Add; a plot may mix items, series and files.');
  form.append(hint, row('Items', items, 'plot-builder-field'), row('Series', component), addButton, chosen, actions);
  root.append(summary, form);

  let model = null;
  let pending = []; // { ref, text } in the order added

  const derivedOf = (value) => store.derived.find((d) => `${DERIVED_PREFIX}${d.spec}` === value);
  // The component labels the chosen entries have, in first-seen order.
  function componentLabels() {
    const out = [];
    for (const o of items.selectedOptions) {
      const d = derivedOf(o.value);
      const labels = d ? d.columns.map((_, k) => columnLabel(d, k)) : componentsOf(model.items.find((it) => it.id === o.value)).map((c) => c.label);
      for (const l of labels) if (!out.includes(l)) out.push(l);
    }
    return out;
  }

  function update() {
    const keep = component.value;
    const labels = model ? componentLabels() : [];
    component.replaceChildren(...labels.map((l) => Object.assign(el('option', null, l), { value: l })));
    if (labels.includes(keep)) component.value = keep;
    addButton.disabled = !labels.length;
    make.disabled = clear.disabled = !pending.length;
    status.textContent = pending.length ? `${pending.length} series` : 'No series yet';
    chosen.replaceChildren(
      ...pending.map((p, k) => {
        const li = el('li', 'plot-builder-chip');
        const x = el('button', 'plot-builder-remove', '×');
        x.type = 'button';
        x.title = `Remove ${p.text}`;
        x.setAttribute('aria-label', x.title);
        x.addEventListener('click', () => {
          pending.splice(k, 1);
          update();
        });
        li.append(el('span', null, p.text), x);
        return li;
      }),
    );
  }

  // Each chosen entry's series of the chosen component (entries without it are skipped).
  addButton.addEventListener('click', () => {
    const label = component.value;
    for (const o of items.selectedOptions) {
      const d = derivedOf(o.value);
      let entry = null;
      if (d) {
        const col = d.columns.findIndex((_, k) => columnLabel(d, k) === label);
        if (col >= 0) entry = { ref: { derived: d.spec, component: col }, text: `${o.textContent} ${label}` };
      } else {
        const item = model.items.find((it) => it.id === o.value);
        const c = item && findComponent(item, label);
        if (c) entry = { ref: { item: item.id, component: c.code }, text: `${item.label} ${c.label}` };
      }
      const same = (p) => JSON.stringify(p.ref) === JSON.stringify(entry.ref);
      if (entry && !pending.some(same)) pending.push(entry);
    }
    update();
  });
  clear.addEventListener('click', () => {
    pending = [];
    update();
  });
  items.addEventListener('change', update);
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    if (!pending.length) return;
    const refs = pending.map((p) => p.ref);
    make.disabled = true;
    custom.add(refs).then(
      () => {
        pending = [];
        update();
      },
      () => update(), // the notice says why
    );
  });

  store.on('capture', (m) => {
    model = m;
    pending = [];
    items.replaceChildren();
    fillItems(items, m, store.derived);
    update();
  });
  store.on('derived', (list) => {
    if (!model) return;
    fillItems(items, model, list);
    update();
  });
  return { el: root };
}
