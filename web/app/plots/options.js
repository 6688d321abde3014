// uPlot options for one plot group: the time axis, a y axis in the group's unit, a series per
// quantity, the shared cursor, and drag-to-select; behaviour comes in as plugins. Colours are read
// from the live theme when drawn; setPlotStyle() rescales type and heights of every live plot.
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

// The text scale (1: the page's own size), the one plot shown large ({ id, height }) or null, and
// the height of every other plot (null: the usual one for the scale).
const style = { scale: 1, focus: null, height: null };
const live = new Map(); // uPlot -> its group's id, while it exists

// The text scale now (1: the page's own size), for what plugins draw on the canvas.
export const plotTextScale = () => style.scale;

// The usual height of a plot at text scale `scale`: it grows with the type, up to 1.8 times.
export const usualPlotHeight = (scale) => Math.round(PLOT_HEIGHT * Math.min(scale, 1.8));
// A plot's height now: the focused plot's own, else the one set for all, else the usual height.
export const plotHeight = (id) => (style.focus?.id === id ? style.focus.height : (style.height ?? usualPlotHeight(style.scale)));
const labelSize = (group) => (group.unit ? Math.round(18 * style.scale) : 0);

// Sets an axis font ([font, device px, css px] once uPlot has it) to `css` pixels.
function resizeFont(f, css) {
  const ratio = f[1] / f[2];
  f[2] = css;
  f[1] = Math.round(css * ratio * 10) / 10;
  f[0] = f[0].replace(/[0-9.]+px/, `${f[1]}px`);
}

function restyle(u) {
  const id = live.get(u);
  for (const axis of u.axes) {
    resizeFont(axis.font, TICK_PX * style.scale);
    resizeFont(axis.labelFont, TICK_PX * style.scale);
    if (axis.label) axis.labelSize = Math.round(18 * style.scale);
  }
  u.setSize({ width: u.width, height: plotHeight(id) });
}

// scale: the type's size against the page's usual (1); focus: { id, height } of a plot to show
// large, or null; height: every other plot's height in px, or null for the usual. Every live plot
// takes it at once, new plots when they are made.
export function setPlotStyle({ scale = 1, focus = null, height = null } = {}) {
  style.scale = scale;
  style.focus = focus;
  style.height = height;
  for (const u of live.keys()) restyle(u);
}

// Redraws every live plot (after a theme change: its colours are read when drawn).
export function redrawPlots() {
  for (const u of live.keys()) u.redraw(false, false);
}

const stylePlugin = (id) => ({
  hooks: {
    init: (u) => void live.set(u, id),
    destroy: (u) => void live.delete(u),
  },
});

// range(): the shown time range [t0, t1] in s.
export function plotOptions({ group, width, range, plugins }) {
  return {
    width,
    height: plotHeight(group.id),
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
        font: plotFont(TICK_PX * style.scale),
        size: () => Math.round(30 * style.scale),
        gap: 4,
        grid: gridLines,
        ticks,
        values: (u, splits) => splits.map((v, i) => (i === splits.length - 1 ? `${tick(v)} s` : tick(v))),
      },
      {
        stroke: () => PLOT.axis,
        font: plotFont(TICK_PX * style.scale),
        labelFont: plotFont(TICK_PX * style.scale, 600),
        label: group.unit || undefined,
        labelSize: labelSize(group),
        labelGap: 0,
        size: () => Math.round(Y_AXIS_PX * Math.max(1, style.scale * 0.9)),
        // At least a quarter of the plot's height between ticks (uPlot's 30 px else): a short plot
        // of -4..4 deg got a tick every 5, its one label "0".
        space: (u, i, min, max, dim) => Math.max(16, Math.min(30, dim / 4)),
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
        width: 1.6,
        dash: s.dash, // filled samples (state/filled.js)
        spanGaps: false,
        points: { show: false },
        ...(s.dash ? { dash: s.dash, width: 1.3 } : {}), // a compared trial's series (state/compare.js)
      })),
    ],
    plugins: [...plugins, stylePlugin(group.id)],
  };
}
