// uPlot options for one plot group: the time axis, a y axis in the group's unit, a series per
// quantity, the shared cursor, and drag-to-select; behaviour comes in as plugins. Colours are read
// from the live theme when drawn; restyle() sets a live plot's type scale and height. The sizes of
// plots in a panel: usualPlotHeight, fitHeight.
import { round } from '../format.js';
import { PLOT, ink, plotFont } from '../theme.js';

export const PLOT_HEIGHT = 150;
export const Y_AXIS_PX = 58;
// The plot's width less the plotting area's (the y axis and a margin): the decimation's buckets.
export const PLOT_AREA_INSET_PX = Y_AXIS_PX + 4;
const TICK_PX = 13;

const tick = (v) => String(round(v, 3));
const gridLines = { stroke: () => PLOT.grid, width: 1 };
const ticks = { stroke: () => PLOT.grid, width: 1, size: 4 };

// A series' line width (px) at text scale `scale`: thicker as the type grows past 4/3 (in
// presentation: 2.9 px at 1920x1080); a dashed one (filled samples, a compared trial) thinner.
const lineWidth = (dashed, scale) => (dashed ? 1.3 : 1.6) * Math.max(1, scale * 0.75);

// The usual height of a plot at text scale `scale`: it grows with the type, up to 1.8 times.
export const usualPlotHeight = (scale) => Math.round(PLOT_HEIGHT * Math.min(scale, 1.8));

// With the cards' chrome (each card's height less its plot's, px) in a panel `room` px high: a
// height for every plot at which all the cards fit whole, or else one at which the first cards fill
// it exactly, as many as can at `least` px or more (the rest scroll in below); null where `usual`
// fits.
export function fitHeight(room, chrome, usual, least) {
  let used = 0;
  let height = null;
  for (let k = 1; k <= chrome.length; k++) {
    used += chrome[k - 1];
    const share = Math.floor((room - used) / k);
    if (share < least) break;
    height = k === chrome.length ? Math.min(share, usual) : share;
  }
  return height === usual ? null : height;
}

// What a plot's value axis says: its unit, or the group's note where the file gives none (an
// analog channel: "no unit in file", not a bare number that reads as volts or newtons).
export const axisLabel = (group) => group.unit || group.unitNote || '';
const labelSize = (group, scale) => (axisLabel(group) ? Math.round(18 * scale) : 0);

// The axis label `text` where it fits along the plotting area's height (`room`, in the units of
// width(text)), else '': a label longer than a short plot runs past both its ends ("o unit in f").
export const fittedLabel = (text, width, room) => (text && width(text) <= room ? text : '');

// The y axis' label as uPlot calls it on each draw, its font set on the context: `text` where it
// fits the plot's height, else none and no room kept for it (taken back once it fits again: the
// height does not depend on it, so one more layout settles it); onLabel(shown) is told what was
// drawn ('' for none: the card says it in its header).
function yLabel(text, onLabel) {
  let size = 0; // the label's room (px) while it is drawn, as restyle sets it
  return (u, i) => {
    const axis = u.axes[i];
    const shown = fittedLabel(text, (t) => u.ctx.measureText(t).width, u.bbox.height);
    if (axis.labelSize) size = axis.labelSize;
    const room = shown ? size : 0;
    if (axis.labelSize !== room) {
      axis.labelSize = room;
      queueMicrotask(() => u.root.isConnected && u.redraw(false, true));
    }
    onLabel?.(shown);
    return shown;
  };
}

// Sets an axis font ([font, device px, css px] once uPlot has it) to `css` pixels.
function resizeFont(f, css) {
  const ratio = f[1] / f[2];
  f[2] = css;
  f[1] = Math.round(css * ratio * 10) / 10;
  f[0] = f[0].replace(/[0-9.]+px/, `${f[1]}px`);
}

// A live uPlot made by plotOptions takes type scale `scale` (its fonts and line widths) and height
// `height` (px).
export function restyle(u, { scale, height }) {
  for (const axis of u.axes) {
    resizeFont(axis.font, TICK_PX * scale);
    resizeFont(axis.labelFont, TICK_PX * scale);
    if (axis.label) axis.labelSize = Math.round(18 * scale);
  }
  for (const s of u.series.slice(1)) s.width = lineWidth(!!s.dash, scale);
  u.setSize({ width: u.width, height });
}

// range(): the shown time range [t0, t1] in s; textScale(): the type's size against the page's
// usual (1) now (the axes' sizes follow it; restyle sets their fonts); height: the plot's in px;
// onAxisLabel(shown): the y axis label drawn ('' where it did not fit), after each draw.
export function plotOptions({ group, width, range, plugins, textScale = () => 1, height = usualPlotHeight(textScale()), onAxisLabel = null }) {
  const scale = textScale();
  return {
    width,
    height,
    legend: { show: false },
    pxAlign: 0,
    cursor: {
      sync: { key: 'sixdof-time', setSeries: false },
      points: { show: false },
      drag: { x: true, y: false, setScale: false, dist: 6 },
      bind: { dblclick: () => null },
    },
    select: { show: true },
    scales: {
      x: { time: false, range: () => range() },
      y: {
        range: (u, min, max) => {
          if (min == null || max == null) return [0, 1];
          if (max - min < 1e-9) return [min - 1, max + 1];
          const pad = (max - min) * 0.08;
          return [min - pad, max + pad];
        },
      },
    },
    axes: [
      {
        stroke: () => PLOT.axis,
        font: plotFont(TICK_PX * scale),
        size: () => Math.round(30 * textScale()),
        gap: 4,
        grid: gridLines,
        ticks,
        values: (u, splits) => splits.map((v, i) => (i === splits.length - 1 ? `${tick(v)} s` : tick(v))),
      },
      {
        stroke: () => PLOT.axis,
        font: plotFont(TICK_PX * scale),
        labelFont: plotFont(TICK_PX * scale, 600),
        label: axisLabel(group) ? yLabel(axisLabel(group), onAxisLabel) : undefined,
        labelSize: labelSize(group, scale),
        labelGap: 0,
        size: () => Math.round(Y_AXIS_PX * Math.max(1, textScale() * 0.9)),
        // At least a quarter of the plot's height between ticks (uPlot's 30 px else): a short plot
        // of -4..4 deg got a tick every 5, its one label "0". Never closer than the labels' type.
        space: (u, i, min, max, dim) => Math.max(16 * textScale(), Math.min(30 * textScale(), dim / 4)),
        values: (u, splits) => splits.map((v) => tick(v)),
        gap: 4,
        grid: gridLines,
        ticks,
      },
    ],
    series: [
      { label: 'Time (s)' },
      ...group.series.map((s) => ({
        label: s.label,
        stroke: () => ink(s.color), // the light theme's darker ink there, redrawn on a switch
        width: lineWidth(!!s.dash, scale),
        dash: s.dash, // filled samples (state/filled.js), a compared trial's series (state/compare.js)
        spanGaps: false,
        points: { show: false },
      })),
    ],
    plugins,
  };
}
