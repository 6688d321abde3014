// The plots: the custom plots first (plots/custom.js), then one uPlot per visible plot group, stacked
// in file order, then one per derived series (state/derived.js, removable from its card), each on
// its own file's time (a measurement's files have their own rates) and all on one time axis,
// showing the playhead's range and time. Click seeks, drag zooms (every plot and the loop follow),
// double-click resets, Shift-drag or a touch drag scrubs; the legends show the values at the
// playhead or the pointer.
import 'uplot/dist/uPlot.min.css';
import { el } from '../dom.js';
import { timeSpan } from '../format.js';
import { derivedGroups } from '../state/derived.js';
import { plotsImage } from './image.js';
import { createPlot } from './plot.js';
import { createCustomPlot } from './custom-plot.js';
import { onReadout } from '../state/readout.js';
import { ink } from '../theme.js';

const RESIZE_SETTLE_MS = 60;
const MIN_LIST_PX = 50; // narrower: the tab is hidden, plots mount when it shows

// Brings a card into sight and restarts its highlight.
function highlight(card) {
  card.scrollIntoView({ block: 'nearest' });
  card.classList.remove('revealed');
  void card.offsetWidth; // restart the animation
  card.classList.add('revealed');
}

// fn() once an element's size has stopped changing for RESIZE_SETTLE_MS.
function onSettledResize(element, fn) {
  let timer = 0;
  new ResizeObserver(() => {
    clearTimeout(timer);
    timer = setTimeout(fn, RESIZE_SETTLE_MS);
  }).observe(element);
}

// The events of every file of `model` ([{ name, time }]), each name and time once: QTM writes a
// measurement's events into its 3D file, and plots of its 6D, skeleton, analog and force files
// showed none.
function measurementEvents(model) {
  const seen = new Set();
  return (model?.files ?? [{ capture: model?.capture }]).flatMap((f) => f.capture?.events ?? []).filter((e) => {
    const key = `${e.name}\t${e.time}`;
    return !seen.has(key) && seen.add(key);
  });
}

// One closure: the plot list, page order and hover state are shared by sync() and the store
// and playhead listeners below; each plot's own work is in plots/plot.js.
export function createPlots(container, { store, playhead, angleConvention = null, custom = null, comparison = null }) {
  const list = el('div', 'plot-list');
  const empty = el('p', 'plot-empty', 'No channels selected. Pick bodies, markers or channels in the Channels tab.');
  container.append(empty, list);

  const plots = new Map(); // group id -> plot (plots/plot.js)
  let order = []; // the plots in page order
  let model = null;
  // The file a plot's values are samples of (a derived series: the time base's).
  const fileOf = (group) => group.item?.file ?? model.base;
  const hover = {
    plot: null, // the plot under the pointer, or null
    // index: a sample of the hovered plot's file when hovered, else the playhead's frame; every
    // plot shows its own file's sample at that time.
    show(index, hovered) {
      const from = hovered && hover.plot ? fileOf(hover.plot.group) : null;
      const t = from === null ? null : model.files[from].time[index];
      for (const p of plots.values()) {
        if (p.showAt) { p.showAt(from === null ? model.capture.time[index] : t, hovered); continue; } // custom: per series' file
        const file = fileOf(p.group);
        const k = from === null ? model.indexIn(file, index) : file === from ? index : model.sampleAt(file, t);
        p.card.showValues(k, hovered);
      }
    },
  };

  const range = () => playhead.range ?? timeSpan(model?.capture.time);
  const plotWidth = () => Math.max(120, list.clientWidth - 2);
  const mount = (plot) => {
    if (!plot.u && list.clientWidth >= MIN_LIST_PX) plot.mount(plotWidth());
  };

  function sync() {
    if (!model) return;
    const wanted = [...(custom?.groups() ?? []), ...model.groups.filter((g) => store.isVisible(g.id)), ...store.derived.flatMap(derivedGroups)];
    const ids = new Set(wanted.map((g) => g.id));
    for (const [id, plot] of plots) {
      if (!ids.has(id)) {
        plot.destroy();
        plots.delete(id);
      }
    }
    // Keep file order: re-append cards in the model's order (moves, not re-creates).
    order = wanted.map((g) => {
      let plot = plots.get(g.id);
      if (!plot) {
        const onRemove = g.spec ? () => store.removeDerived(g.spec) : null;
        const capture = model.files[fileOf(g)]?.capture ?? model.capture; // x: its own file's time
        plot = g.custom
          ? createCustomPlot(g, { model, playhead, range, hover, onRemove: () => custom.remove(g.id) }) // plots/custom.js
          : createPlot(comparison ? comparison.withCompared(g, capture.time) : g, { capture, playhead, range, hover, onRemove, sampleOf: (i) => model.indexIn(fileOf(g), i), events: () => events }); // + dashed compared series (state/compare.js)
        angleConvention?.attach(g, plot.card.el); // a body's angles: the convention select (ui/angle-convention.js)
        plots.set(g.id, plot);
      }
      list.appendChild(plot.card.el);
      mount(plot);
      return plot;
    });
    empty.hidden = wanted.length > 0;
  }

  let lastRange = null;
  let events = []; // every file's events: one timeline, so each plot of a measurement draws them all
  store.on('capture', (m) => {
    for (const plot of plots.values()) plot.destroy();
    plots.clear();
    order = [];
    model = m;
    events = measurementEvents(m);
    lastRange = null;
  });
  store.on('visible', sync);
  // A comparison opened or closed: every plot again (their series change); a new offset: new data.
  comparison?.on('change', () => {
    if (model !== store.model) return; // a new capture: its own listener rebuilds
    for (const plot of plots.values()) plot.destroy();
    plots.clear();
    sync();
  });
  comparison?.on('offset', () => plots.forEach((plot) => plot.refresh()));
  store.on('derived', sync);
  custom?.on(sync);
  // After the Plots tab is shown (ui/tabs.js switches to it on the same event), the card mounted
  // and uPlot has sized it (one frame more), bring it into sight and highlight it.
  store.on('reveal', (id) => {
    requestAnimationFrame(() => {
      const plot = plots.get(id);
      if (!plot) return;
      mount(plot); // the tab was hidden when the card was made
      requestAnimationFrame(() => highlight(plot.card.el));
    });
  });
  playhead.on('time', () => {
    for (const plot of plots.values()) plot.placePlayhead();
  });
  onReadout(playhead, (index) => {
    if (!model || hover.plot !== null) return;
    for (const plot of plots.values()) {
      if (plot.showAt) plot.showAt(model.capture.time[index], false);
      else plot.card.showValues(model.indexIn(fileOf(plot.group), index), false);
    }
  });
  playhead.on('state', (s) => {
    const key = s.range ? s.range.join(',') : '';
    if (key !== lastRange) {
      lastRange = key;
      for (const plot of plots.values()) plot.refresh();
    }
  });

  onSettledResize(list, () => {
    if (list.clientWidth < MIN_LIST_PX) return;
    const width = plotWidth();
    for (const plot of plots.values()) {
      if (!plot.u) mount(plot);
      else plot.resize(width);
    }
  });

  return {
    get count() {
      return plots.size;
    },
    // For tests: each drawn plot's series ({ label, dash }: dash set on a compared series), by group id.
    series: () => Object.fromEntries(order.filter((p) => p.u).map((p) => [p.group.id, p.u.series.slice(1).map((s) => ({ label: s.label, dash: s.dash ?? null }))])),
    // The drawn plots as one PNG (plots/image.js), at `scale` times the screen's pixels.
    image(scale) {
      const drawn = order.filter((p) => p.u);
      const series = (p) => p.group.series.map((s, k) => ({ label: s.label, color: ink(s.color), shown: p.u.series[k + 1].show }));
      return plotsImage(drawn.map((p) => ({ card: p.card.el, canvas: p.u.ctx.canvas, heading: p.card.heading, series: series(p) })), scale);
    },
  };
}
