// One plot: its card, and the uPlot in it once there is room (a hidden tab has none). mount(),
// resize(width) and refresh() (new range) build and update it; destroy() removes it.
import { createUPlot } from './uplot.js';
import { indexAtTime } from '../state/playhead.js';
import { createCard } from './card.js';
import { buildPlotData } from './decimate.js';
import { PLOT_AREA_INSET_PX, plotOptions } from './options.js';
import { eventsPlugin, hoverPlugin, playheadPlugin, rangeSelectPlugin } from './plugins.js';
import { attachPointer } from './pointer.js';
import { attachWheel } from './wheel.js';

// capture: the open capture; range(): the shown time range; hover: { plot, show(index, hover) },
// shared by the plots (which one is under the pointer, and how to show values on all of them);
// onRemove: a remove button on the card calls it (derived series), or null; sampleOf(index): the
// sample of the plot's own file at the playhead's frame `index` (another rate in a measurement).
// events(): the events to draw ([{ name, time }]; default the capture's own).
export function createPlot(group, { capture, playhead, range, hover, onRemove = null, sampleOf = (index) => index, events = () => capture.events ?? [] }) {
  let u = null;
  let width = 0;
  const gesture = { scrubbing: false };
  const line = playheadPlugin(() => playhead.time, range);
  const card = createCard(group, (k) => {
    if (!u) return null;
    const show = !u.series[k + 1].show;
    u.setSeries(k + 1, { show });
    return show;
  }, onRemove);
  const data = (w) => {
    const [a, b] = range();
    return buildPlotData(capture.time, group.series.map((s) => s.values), a, b, w - PLOT_AREA_INSET_PX);
  };

  const plot = {
    group,
    card,
    get u() {
      return u;
    },
    mount(w) {
      if (u) return;
      width = w;
      const plugins = [
        eventsPlugin(events),
        line,
        rangeSelectPlugin((r) => playhead.setRange(r), () => gesture.scrubbing),
        hoverPlugin((t) => hover.show(indexAtTime(capture.time, t), true), () => hover.plot === plot),
      ];
      u = createUPlot(plotOptions({ group, width, range, plugins }), data(width), card.body);
      attachPointer(u, gesture, {
        playhead,
        onEnter: () => (hover.plot = plot),
        onLeave: () => {
          if (hover.plot === plot) hover.plot = null;
          hover.show(playhead.index, false);
        },
      });
      attachWheel(u, playhead); // Ctrl+wheel zooms, a horizontal wheel pans
      card.showValues(sampleOf(playhead.index), false); // a 500 Hz file's plot shown at frame 21 of 50 Hz: its sample at that time, not its 21st
    },
    // A new width (the panel was resized); nothing for a change under 2 px.
    resize(w) {
      if (!u || Math.abs(w - width) < 2) return;
      width = w;
      u.setSize({ width, height: u.height }); // the height is options.js's (setPlotStyle)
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
