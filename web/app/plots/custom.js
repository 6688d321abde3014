// Custom plots: plots the user builds from any series of the open capture or measurement (an
// item's component, a derived series' column), each series its own colour. add(refs) is the one
// path for the plot builder (ui/plot-builder.js), window.viewer.addPlot and a link's plot=.
// A new capture clears them. Refs as plots/custom-series.js; groups() as plots/index.js draws.
import { createHub } from '../state/hub.js';
import { columnLabel, derivedGroup } from '../state/derived.js';
import { PALETTE } from '../theme.js';
import { findColumn, findComponent, findItem, parseToken, plotParam } from './custom-series.js';

export const CUSTOM_PREFIX = 'custom:';
const MAX_NAMED = 3; // a plot of more items is named by its count

// Series colour k: the palette, then hues a golden angle apart.
const seriesColor = (k) => (k < PALETTE.length ? PALETTE[k] : `hsl(${Math.round((k * 137.508) % 360)} 70% 62%)`);

const uniq = (list) => [...new Set(list)];

// The group plots/index.js draws for plot `id` of resolved series [{ ref, item, part, unit, file,
// values }].
function customGroup(id, series) {
  const parts = uniq(series.map((s) => s.part));
  const names = uniq(series.map((s) => s.item));
  const oneKind = parts.length === 1 && parts[0] !== '';
  return {
    id,
    custom: true,
    quantity: 'custom',
    title: oneKind ? parts[0] : '',
    // One unit, or each where every series has one (a channel's is unknown: then none is said).
    unit: series.every((s) => s.unit) ? uniq(series.map((s) => s.unit)).join(', ') : '',
    item: {
      id,
      label: names.length <= MAX_NAMED ? names.join(', ') : `${series.length} series`,
      color: seriesColor(0),
      file: series[0].file,
    },
    series: series.map((s, k) => ({
      label: oneKind ? s.item : [s.item, s.part].filter(Boolean).join(' '),
      color: seriesColor(k),
      values: s.values,
      file: s.file,
    })),
  };
}

// deriver: state/derived.js's, whose result(spec) gives a derived series shown or not.
export function createCustomPlots({ store, notice, deriver }) {
  const hub = createHub();
  let plots = []; // { id, series } in the order made
  let made = 0;

  store.on('capture', () => {
    plots = [];
    made = 0;
    hub.emit('change', plots);
  });

  // One reference resolved on `model`, or null when it names nothing there.
  async function resolve(model, ref) {
    if (ref?.derived != null) {
      const spec = String(ref.derived);
      const r = await deriver.result(spec, model).catch(() => null);
      if (!r) return null;
      const g = derivedGroup(r, 0);
      const col = findColumn(r, ref.component, (c) => columnLabel(r, r.columns.indexOf(c)));
      if (col < 0) return null;
      const part = g.series[col].label;
      const item = r.of; // "aircraft" for speed:aircraft, whose one column says "speed"
      return { ref: { derived: spec, component: col }, item, part, unit: g.unit, file: r.file ?? model.base, values: r.values[col] };
    }
    const item = ref && findItem(model, ref.item);
    const c = item && findComponent(item, ref.component);
    if (!c) return null;
    const values = c.group.series[c.k].values;
    const part = c.label === item.label ? '' : c.label; // a channel's one series is named as the channel
    return { ref: { item: item.id, component: c.code }, item: item.label, part, unit: c.group.unit, file: item.file, values };
  }

  const describe = (ref) => (ref && typeof ref === 'object' ? (ref.derived != null ? `${ref.derived} ${ref.component ?? ''}` : `${ref.item} ${ref.component ?? ''}`).trim() : String(ref));

  // Resolves refs and adds their plot: { id, dropped: [text of the refs not found] }; rejects when
  // none resolves, or the capture changed meanwhile.
  async function make(refs) {
    const model = store.model;
    if (!model) throw new Error('Open a capture before adding a plot.');
    const list = [].concat(refs ?? []);
    const found = await Promise.all(list.map((r) => resolve(model, r)));
    if (store.model !== model) throw new Error('Another capture was opened meanwhile.');
    const dropped = list.filter((_, k) => !found[k]).map(describe);
    const series = found.filter(Boolean);
    if (!series.length) throw new Error(list.length ? `No such series in this capture: ${dropped.join('; ')}.` : 'Choose at least one series.');
    const id = `${CUSTOM_PREFIX}${++made}`;
    plots = [...plots, { id, series, group: customGroup(id, series) }];
    hub.emit('change', plots);
    return { id, dropped };
  }

  return {
    on: (fn) => hub.on('change', fn),
    // refs: [{ item, component } | { derived, component }]; resolves to the new card's id (and
    // shows it unless reveal is false), rejects with an Error naming unknown series.
    async add(refs, { reveal = true } = {}) {
      const { id, dropped } = await make(refs);
      if (dropped.length) notice.show('Some series were left out', `Not in this capture: ${dropped.join('; ')}.`, 'info');
      if (reveal) store.reveal(id);
      return id;
    },
    remove(id) {
      const next = plots.filter((p) => p.id !== id);
      if (next.length === plots.length) return false;
      plots = next;
      hub.emit('change', plots);
      return true;
    },
    groups: () => plots.map((p) => p.group),
    // The custom plots as state() lists them: [{ id, title, series: [{ item | derived, component, label }] }].
    get list() {
      return plots.map((p) => ({
        id: p.id,
        title: [p.group.item.label, p.group.title].filter(Boolean).join(' · '),
        series: p.series.map((s, k) => ({ ...s.ref, label: p.group.series[k].label })),
      }));
    },
    // The plot= values of the share link, one per plot.
    get params() {
      return plots.map((p) => plotParam(p.series.map((s) => s.ref)));
    },
    // A link's plot= values (lists of tokens, plots/custom-series.js plotParams): each plot made
    // from the series found; the others are dropped with one notice.
    async restore(params) {
      const dropped = [];
      for (const tokens of params) {
        const refs = tokens.map(parseToken);
        tokens.forEach((t, k) => !refs[k] && dropped.push(t));
        const good = refs.filter(Boolean);
        if (!good.length) continue;
        const model = store.model;
        try {
          dropped.push(...(await make(good)).dropped);
        } catch {
          if (store.model !== model) return; // another capture: the link is not for it
          dropped.push(...good.map(describe)); // none of this plot's series is here
        }
      }
      if (dropped.length) notice.show('Some plotted series of the link are not in this capture', `Left out: ${dropped.join('; ')}.`, 'info');
    },
  };
}
