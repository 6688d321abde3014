// The plots: the custom plots first (plots/custom.js), then one uPlot per visible plot group, stacked
// in file order, then one per derived series (state/derived.js, removable from its card), each on
// its own file's time (a measurement's files have their own rates) and all on one time axis,
// showing the playhead's range and time. Click seeks, drag zooms (every plot and the loop follow),
// double-click resets, Shift-drag or a touch drag scrubs; the legends show the values at the
// playhead or the pointer. Every plot is a plots/plot.js; this module holds them, and their style
// (type scale, heights) is set here for all at once: presentation asks through the returned API.
import 'uplot/dist/uPlot.min.css';
import { el } from '../dom.js';
import { timeSpan } from '../format.js';
import { derivedGroups } from '../state/derived.js';
import { createHub } from '../state/hub.js';
import { cardHeading } from './card.js';
import { plotsImage } from './image.js';
import { fitHeight, usualPlotHeight } from './options.js';
import { createPlot, fileOf } from './plot.js';
import { attachCycles } from './cycle-plot.js';
import { attachEventDrag } from './event-drag.js';
import { partnerOf } from '../state/cycles.js';
import { attachSpectrum, hasSpectrum } from './spectrum-plot.js';
import { onReadout } from '../state/readout.js';
import { ink } from '../theme.js';

const RESIZE_SETTLE_MS = 60;
const MIN_LIST_PX = 50; // narrower: the tab is hidden, plots mount when it shows
const FOCUS_MIN_PX = 150; // the plot shown large: at least this high
const FOCUS_MARGIN_PX = 24; // the panel's room it leaves below the large plot's header

// A custom plot's title: its series' part and unit, the unit alone where the parts differ.
const customTitle = (g) => [g.title, g.unit && `(${g.unit})`].filter(Boolean).join(' ');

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

// What the plots draw of the events (state/events.js): the accepted ones, then the pending group
// marked pending, the selected one marked selected. One timeline: every plot, of any file of a
// measurement or of several, draws them all.
function drawnEvents(events) {
  const sel = events.selected;
  const mark = (pending) => (e) => ({ ...e, pending, selected: e.id === sel });
  return [...events.events.map(mark(false)), ...events.pending.map(mark(true))];
}

// events: state/events.js, whose list every plot draws (redrawn when it changes, never per frame).
export function createPlots(container, { store, playhead, events: eventState, angleConvention = null, custom = null, comparison = null, cycles = null }) {
  const list = el('div', 'plot-list');
  const empty = el('p', 'plot-empty', 'No channels selected. Pick bodies, markers or channels in the Channels tab.');
  // Under the plots when some items have none: how many do (a capture opens with the first few
  // plotted, state/store.js), so a long list is not taken for the whole file.
  const more = el('p', 'plot-more');
  more.hidden = true;
  container.append(empty, list, more);

  const plots = new Map(); // group id -> plot (plots/plot.js)
  let order = []; // the plots in page order
  let model = null;
  // The type's scale (1: the page's own size), the one plot shown large ({ id, height }) or null,
  // and the height of every other plot (null: the usual one for the scale).
  const style = { scale: 1, focus: null, height: null };
  const styleOf = (id) => ({ scale: style.scale, height: style.focus?.id === id ? style.focus.height : (style.height ?? usualPlotHeight(style.scale)) });
  // 'change' once after the cards came or went (a microtask later: one for a whole rebuild).
  const hub = createHub();
  let notifying = false;
  const changed = () => {
    if (notifying) return;
    notifying = true;
    queueMicrotask(() => {
      notifying = false;
      hub.emit('change');
    });
  };
  hub.on('change', () => {
    for (const p of plots.values()) p.cycles?.partnerChanged(); // Left vs Right needs both sides plotted
  });
  const hover = {
    plot: null, // the plot under the pointer, or null
    // index: a sample of the hovered plot's file when hovered, else the playhead's frame; every
    // plot shows its own files' samples at that time.
    show(index, hovered) {
      const at = hovered && hover.plot ? { file: hover.plot.file, index } : { frame: index };
      for (const p of plots.values()) p.show(at, hovered);
    },
  };

  const range = () => playhead.range ?? timeSpan(model?.capture.time);
  const plotWidth = () => Math.max(120, list.clientWidth - 2);
  const mount = (plot) => {
    if (!plot.u && list.clientWidth >= MIN_LIST_PX) plot.mount(plotWidth());
  };

  // A plot with its time / % of cycle toggle (plots/cycle-plot.js), where the cycles are known, and
  // an analog channel's with its Spectrum toggle (plots/spectrum-plot.js).
  function make(g) {
    const plot = makePlot(g);
    attachEventDrag(plot, { events: eventState, playhead, times: () => model.capture.time }); // an event's line dragged (plots/event-drag.js)
    if (cycles) plot.cycles = attachCycles(plot, { cycles, playhead, style: () => styleOf(g.id), partner: () => partnerOf(g, order.map((p) => p.group)) });
    if (hasSpectrum(g)) plot.spectrum = attachSpectrum(plot, { model, playhead, range, style: () => styleOf(g.id) }); // an analog channel's Welch PSD
    return plot;
  }

  function makePlot(g) {
    if (g.custom) {
      const card = { className: 'custom-plot', title: customTitle(g) };
      return createPlot(g, { model, playhead, range, hover, events: () => events, style: () => styleOf(g.id), onRemove: () => custom.remove(g.id), card }); // plots/custom.js
    }
    const onRemove = g.spec ? () => store.removeDerived(g.spec) : null;
    const group = comparison ? comparison.withCompared(g, model.files[fileOf(model, g)].time) : g; // + dashed compared series (state/compare.js)
    return createPlot(group, { model, playhead, range, hover, events: () => events, style: () => styleOf(g.id), onRemove });
  }

  function sync() {
    if (!model) return;
    const wanted = [...(custom?.groups() ?? []), ...model.groups.filter((g) => store.isVisible(g.id)), ...store.derived.flatMap(derivedGroups)];
    const ids = new Set(wanted.map((g) => g.id));
    let removed = false;
    for (const [id, plot] of plots) {
      if (!ids.has(id)) {
        plot.destroy();
        plots.delete(id);
        removed = true;
      }
    }
    // Keep file order: re-append cards in the model's order (moves, not re-creates).
    order = wanted.map((g) => {
      let plot = plots.get(g.id);
      if (!plot) {
        plot = make(g);
        angleConvention?.attach(g, plot.card.el); // a body's angles: the convention select (ui/angle-convention.js)
        plots.set(g.id, plot);
        plot.show({ frame: playhead.index }, false); // its header's values now, mounted or not (a hidden tab)
      }
      list.appendChild(plot.card.el);
      mount(plot);
      return plot;
    });
    empty.hidden = wanted.length > 0;
    const plotted = model.items.filter((it) => it.groups.some((g) => store.isVisible(g.id))).length;
    more.hidden = plotted === 0 || plotted === model.items.length;
    more.textContent = `${plotted} of ${model.items.length} items plotted: tick the others in the Channels tab.`;
    if (removed || order.length) changed();
  }

  function clear() {
    if (plots.size) changed();
    for (const plot of plots.values()) plot.destroy();
    plots.clear();
    order = [];
  }

  let lastRange = null;
  let events = []; // drawnEvents: what every plot draws
  store.on('capture', (m) => {
    clear();
    model = m;
    events = drawnEvents(eventState);
    lastRange = null;
  });
  const eventsChanged = () => {
    events = drawnEvents(eventState);
    for (const plot of plots.values()) plot.redraw();
  };
  eventState.on('change', eventsChanged);
  eventState.on('select', eventsChanged);
  store.on('visible', sync);
  // A comparison opened or closed: every plot again (their series change); a new offset: new data.
  comparison?.on('change', () => {
    if (model !== store.model) return; // a new capture: its own listener rebuilds
    clear();
    sync();
  });
  // A new offset: the dashed series and the header values at the playhead, refilled (the
  // playhead has not moved, so no readout would show them).
  comparison?.on('offset', () => {
    for (const plot of plots.values()) {
      plot.refresh();
      if (hover.plot === null) plot.show({ frame: playhead.index }, false);
    }
  });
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
    for (const plot of plots.values()) plot.show({ frame: index }, false);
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
    // The plots in page order: [{ id, title (beside the item's name), heading (item · title) }].
    list: () => order.map((p) => ({ id: p.group.id, title: p.card.title, heading: cardHeading(p.group, p.card.title) })),
    // The open capture's plot groups without a plot now, in file order: [{ id, heading }].
    unshown() {
      const ids = new Set(order.map((p) => p.group.id));
      return (store.model?.groups ?? []).filter((g) => !ids.has(g.id)).map((g) => ({ id: g.id, heading: cardHeading(g) }));
    },
    // fn() after plots came or went.
    on: (fn) => hub.on('change', fn),
    // scale: the type's size against the page's usual (1). focus: the id of a plot to show large
    // (it fills the panel below its header; its card gets the class present-chosen), or null.
    // fit: null, or a share of the usual height: every other plot sized so that the cards fit the
    // panel whole, or else the first ones fill it, none below that share nor below the height at
    // scale 1 (the rest scroll in). Every plot takes it at once, new plots when they are made.
    setStyle({ scale = 1, focus = null, fit = null } = {}) {
      style.scale = scale;
      let target = null;
      for (const p of order) {
        const mine = focus !== null && p.group.id === focus;
        p.card.el.classList.toggle('present-chosen', mine);
        if (mine) target = p;
      }
      style.focus = target ? { id: focus, height: Math.max(FOCUS_MIN_PX, container.clientHeight - target.card.head.offsetHeight - FOCUS_MARGIN_PX) } : null;
      const usual = usualPlotHeight(scale);
      const least = Math.max(usual * (fit ?? 0), usualPlotHeight(1));
      style.height = fit === null ? null : fitHeight(container.getBoundingClientRect().height, order.map((p) => p.chrome()), usual, least);
      for (const p of plots.values()) p.restyle();
    },
    // Every plot drawn again (a theme change: their colours are read when drawn).
    redraw() {
      for (const p of plots.values()) p.redraw();
    },
    get count() {
      return plots.size;
    },
    // For tests: each drawn plot's series ({ label, dash }: dash set on a compared series), by group id.
    series: () => Object.fromEntries(order.filter((p) => p.u).map((p) => [p.group.id, p.u.series.slice(1).map((s) => ({ label: s.label, dash: s.dash ?? null }))])),
    // The plot groups shown now, in page order (the cycle table's series).
    groups: () => order.map((p) => p.group),
    // What each plot over % of cycle draws ({ group, series, sides }: plots/cycle-plot.js drawn()).
    cycleDrawn: () => order.map((p) => p.cycles?.drawn()).filter(Boolean),
    // The drawn plots as one PNG (plots/image.js), at `scale` times the screen's pixels.
    image(scale) {
      const drawn = order.filter((p) => p.u);
      const series = (p) => p.group.series.map((s, k) => ({ label: s.label, color: ink(s.color), shown: p.u.series[k + 1].show }));
      const cycle = (p) => p.cycles?.exportView() ?? null; // a plot over % of cycle: its own canvas and legend
      return plotsImage(drawn.map((p) => ({ card: p.card.el, canvas: p.u.ctx.canvas, heading: p.card.heading, series: series(p), ...cycle(p) })), scale);
    },
  };
}
