// One plot of any group (a file's, a derived series', a custom plot's of several files): its card
// and the uPlot in it once there is room (a hidden tab has none). mount(), resize(width) and
// refresh() (new range) build and update it; show(at, hovered) puts the values in its legend;
// restyle() takes the style now; destroy() removes it.
import uPlot from 'uplot';
import { createUPlot } from './uplot.js';
import { indexAtTime } from '../state/playhead.js';
import { createCard } from './card.js';
import { buildPlotData } from './decimate.js';
import { PLOT_AREA_INSET_PX, axisLabel, plotOptions, restyle } from './options.js';
import { eventsPlugin, hoverPlugin, playheadPlugin, rangeSelectPlugin } from './plugins.js';
import { attachPointer } from './pointer.js';
import { attachWheel } from './wheel.js';

// A view attached to a plot (plots/cycle-plot.js, plots/spectrum-plot.js) follows its plot:
// plot[name] calls `after` with the same arguments once the plot's own method has run.
export function runAfter(plot, name, after) {
  const own = plot[name];
  plot[name] = (...args) => {
    const r = own.apply(plot, args);
    after(...args);
    return r;
  };
}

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

// uPlot's data over [a, b] at `pixels` buckets: each file's series decimated on that file's time
// (files[k]: series k's file), the files' rows joined on time, the columns in the series' order.
function plotData(series, files, model, [a, b], pixels) {
  const distinct = [...new Set(files)];
  const tables = distinct.map((f) => {
    const mine = series.map((s, k) => k).filter((k) => files[k] === f);
    const t = buildPlotData(model.files[f].time, mine.map((k) => series[k].values), a, b, pixels);
    return { table: distinct.length > 1 ? uniqueTimes(t) : t, order: mine };
  });
  if (tables.length === 1) return tables[0].table;
  const joined = uPlot.join(tables.map((t) => t.table), tables.map((t) => t.table.map(() => NULL_EXPAND)));
  const out = [joined[0], ...series.map(() => null)];
  let col = 1;
  for (const t of tables) for (const k of t.order) out[k + 1] = joined[col++];
  return out;
}

// The file a group's samples are of: its item's, else (a derived series) the time base's.
export const fileOf = (model, group) => group.item?.file ?? model.base;

// group: { id, item: { label, color, file, never }, title, unit, series: [{ label, color, values,
// file, dash }] }: a series without a file is of the group's (fileOf), and the pointer reads the
// group's file's samples. model: the open model; playhead; range(): the shown time range; hover:
// { plot, show(index, hovered) } shared by the plots (the one under the pointer, and how to show
// values on all of them); events(): the events to draw ([{ name, time }]); style(): { scale,
// height } of this plot now (plots/index.js); onRemove: the card's remove button, or null; card:
// the card's className and title (createCard).
export function createPlot(group, { model, playhead, range, hover, events, style, onRemove = null, card: look = {} }) {
  let u = null;
  let width = 0;
  const gesture = { scrubbing: false };
  const line = playheadPlugin(() => playhead.time, range);
  const own = fileOf(model, group);
  const files = group.series.map((s) => s.file ?? own);
  const ownTime = model.files[own].time;
  const card = createCard(
    group,
    (k) => {
      if (!u) return null;
      const show = !u.series[k + 1].show;
      u.setSeries(k + 1, { show });
      return show;
    },
    onRemove,
    look,
  );
  const data = (w) => plotData(group.series, files, model, range(), w - PLOT_AREA_INSET_PX);

  const plot = {
    group,
    card,
    file: own,
    get u() {
      return u;
    },
    // at: { frame } (the playhead's frame of the time base) or { file, index } (a sample of file
    // `file` under the pointer); each series shows its own file's sample at that time.
    show(at, hovered) {
      const t = at.file == null ? null : model.files[at.file].time[at.index];
      const sample = (f) => (at.file == null ? model.indexIn(f, at.frame) : f === at.file ? at.index : model.sampleAt(f, t));
      const indices = files.map(sample);
      card.showEach((k) => indices[k], hovered);
    },
    mount(w) {
      if (u) return;
      width = w;
      const plugins = [
        eventsPlugin(events, () => style().scale),
        line,
        rangeSelectPlugin((r) => playhead.setRange(r), () => gesture.scrubbing),
        hoverPlugin((t) => hover.show(indexAtTime(ownTime, t), true), () => hover.plot === plot),
      ];
      const onAxisLabel = (shown) => card.axisNote(shown ? '' : axisLabel(group));
      u = createUPlot(plotOptions({ group, width, range, plugins, textScale: () => style().scale, height: style().height, onAxisLabel }), data(width), card.body);
      attachPointer(u, gesture, {
        playhead: Object.create(playhead, { times: { value: ownTime } }), // the hovered time: of the samples read
        onEnter: () => (hover.plot = plot),
        onLeave: () => {
          if (hover.plot === plot) hover.plot = null;
          hover.show(playhead.index, false);
        },
      });
      attachWheel(u, playhead); // Ctrl+wheel zooms, a horizontal wheel pans
      plot.show({ frame: playhead.index }, false); // a 500 Hz file's plot at frame 21 of 50 Hz: its sample at that time, not its 21st
    },
    // A new width (the panel was resized); nothing for a change under 2 px.
    resize(w) {
      if (!u || Math.abs(w - width) < 2) return;
      width = w;
      u.setSize({ width, height: u.height }); // the height is the style's (restyle)
      u.setData(data(width));
    },
    refresh() {
      if (u) u.setData(data(width));
    },
    // The type size and height of style() now.
    restyle() {
      if (u) restyle(u, style());
    },
    // Draws it again, laid out again (the events' band above the data: plots/plugins.js).
    redraw() {
      u?.redraw(false, true);
    },
    placePlayhead() {
      if (u) line.place(u);
    },
    // The card's height less its plot's: header, padding, border (px; the whole card before the
    // plot is drawn).
    chrome() {
      return card.el.getBoundingClientRect().height - (u ? u.root.getBoundingClientRect().height : 0);
    },
    destroy() {
      u?.destroy();
      card.el.remove();
    },
  };
  return plot;
}
