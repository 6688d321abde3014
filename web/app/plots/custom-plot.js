// One custom plot (plots/custom.js makes its group): a card like the others (its name, title and
// unit, a legend button per series with its value, a remove button) and a uPlot of series that may
// come from several files, each drawn on its own file's time. The same interface as plots/plot.js,
// plus showAt(t, hovered): every series' value at time t, each from its own file's sample.
import uPlot from 'uplot';
import { createUPlot } from './uplot.js';
import { createCard } from './card.js';
import { indexAtTime } from '../state/playhead.js';
import { buildPlotData } from './decimate.js';
import { PLOT_AREA_INSET_PX, plotOptions } from './options.js';
import { eventsPlugin, hoverPlugin, playheadPlugin, rangeSelectPlugin } from './plugins.js';
import { attachPointer } from './pointer.js';
import { attachWheel } from './wheel.js';

const NULL_EXPAND = 2; // uPlot.join: a gap stays a gap between another file's samples

// Consecutive equal times (a decimation bucket of one sample) as one, keeping a number over a gap:
// uPlot.join keys the rows by time.
function uniqueTimes(table) {
  const [x, ...ys] = table;
  const keep = [];
  for (let i = 0; i < x.length; i++) {
    if (i > 0 && x[i] === x[i - 1]) {
      const j = keep[keep.length - 1];
      for (const y of ys) if (y[j] == null) y[j] = y[i];
      continue;
    }
    keep.push(i);
  }
  if (keep.length === x.length) return table;
  return table.map((col) => keep.map((i) => col[i]));
}

// uPlot's data over [a, b] at `pixels` buckets: each file's series decimated on that file's time,
// the files' rows joined on time, the columns in the group's series order.
function plotData(group, model, [a, b], pixels) {
  const files = [...new Set(group.series.map((s) => s.file))];
  const tables = files.map((f) => {
    const mine = group.series.map((s, k) => [s, k]).filter(([s]) => s.file === f);
    const t = buildPlotData(model.files[f].time, mine.map(([s]) => s.values), a, b, pixels);
    return { table: files.length > 1 ? uniqueTimes(t) : t, order: mine.map(([, k]) => k) };
  });
  const joined = tables.length === 1 ? tables[0].table : uPlot.join(tables.map((t) => t.table), tables.map((t) => t.table.map(() => NULL_EXPAND)));
  const out = [joined[0], ...group.series.map(() => null)];
  let col = 1;
  for (const t of tables) for (const k of t.order) out[k + 1] = joined[col++];
  return out;
}

// group: plots/custom.js's (series: [{ label, color, values, file }], item.file: the file whose
// samples the pointer reads); model: the open model; the rest as plots/plot.js.
export function createCustomPlot(group, { model, playhead, range, hover, onRemove }) {
  let u = null;
  let width = 0;
  const gesture = { scrubbing: false };
  const line = playheadPlugin(() => playhead.time, range);
  const own = model.files[group.item.file].time;
  const card = createCard(
    group,
    (k) => {
      if (!u) return null;
      const show = !u.series[k + 1].show;
      u.setSeries(k + 1, { show });
      return show;
    },
    onRemove,
    { className: 'custom-plot', title: [group.title, group.unit && `(${group.unit})`].filter(Boolean).join(' ') },
  );
  const data = (w) => plotData(group, model, range(), w - PLOT_AREA_INSET_PX);
  const baseTime = model.files[model.base].time;

  const plot = {
    group,
    card,
    get u() {
      return u;
    },
    // Every series' value at time t (s): each file's sample at t.
    showAt(t, hovered) {
      const indices = group.series.map((s) => model.sampleAt(s.file, t));
      card.showEach((k) => indices[k], hovered);
    },
    mount(w) {
      if (u) return;
      width = w;
      const plugins = [
        eventsPlugin(() => model.capture.events ?? []),
        line,
        rangeSelectPlugin((r) => playhead.setRange(r), () => gesture.scrubbing),
        hoverPlugin((t) => hover.show(indexAtTime(own, t), true), () => hover.plot === plot),
      ];
      u = createUPlot(plotOptions({ group, width, range, plugins }), data(width), card.body);
      attachPointer(u, gesture, {
        playhead: Object.create(playhead, { times: { value: own } }), // the hovered time: of the samples read
        onEnter: () => (hover.plot = plot),
        onLeave: () => {
          if (hover.plot === plot) hover.plot = null;
          hover.show(playhead.index, false);
        },
      });
      attachWheel(u, playhead); // Ctrl+wheel zooms, a horizontal wheel pans
      plot.showAt(baseTime[playhead.index], false);
    },
    resize(w) {
      if (!u || Math.abs(w - width) < 2) return;
      width = w;
      u.setSize({ width, height: u.height });
      u.setData(data(width));
    },
    refresh() {
      if (u) u.setData(data(width));
    },
    placePlayhead() {
      if (u) line.place(u);
    },
    destroy() {
      u?.destroy();
      card.el.remove();
    },
  };
  return plot;
}
