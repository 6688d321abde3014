// The plots as one picture (Export): every drawn plot stacked, each under its heading (the item
// and the plot's title) and a legend of its shown series in their colours, at `scale` times the
// screen's pixels, on the page's background colour.
import { PLOTS_IMAGE } from '../theme.js';
import { canvasPng } from '../dom.js';

const PAD = 14; // left and right margin, CSS px
const TITLE_TOP = 12;
const TITLE_PX = 15;
const LEGEND_PX = 13;
const LEGEND_LINE = 20; // one legend line's height
const SWATCH = 12;
const ENTRY_GAP = 18; // between legend entries
const BOTTOM_PAD = 8;
const titleFont = (k) => `600 ${TITLE_PX * k}px system-ui, sans-serif`;
const legendFont = (k) => `500 ${LEGEND_PX * k}px system-ui, sans-serif`;

// Where each legend entry of `series` goes in a picture `width` wide (all in output pixels):
// [{ label, color, x, line }], wrapping onto more lines as needed.
function legendLayout(g, series, width, k) {
  g.font = legendFont(k);
  const out = [];
  let x = PAD * k;
  let line = 0;
  for (const s of series) {
    const w = (SWATCH + 6) * k + g.measureText(s.label).width;
    if (x > PAD * k && x + w > width - PAD * k) {
      line++;
      x = PAD * k;
    }
    out.push({ ...s, x, line });
    x += w + ENTRY_GAP * k;
  }
  return out;
}

// plots: [{ card, canvas, heading, series: [{ label, color, shown }] }] in page order.
export function plotsImage(plots, scale = 1) {
  if (!plots.length) return Promise.reject(new Error('There are no plots to export: show some in the Channels tab.'));
  const k = scale;
  const width = Math.round(Math.max(...plots.map((p) => p.card.getBoundingClientRect().width)) * k);
  const measure = document.createElement('canvas').getContext('2d');
  const sections = plots.map((p) => {
    const legend = legendLayout(measure, (p.series ?? []).filter((s) => s.shown !== false), width, k);
    const lines = legend.length ? legend[legend.length - 1].line + 1 : 0;
    const head = (TITLE_TOP + TITLE_PX + 10 + lines * LEGEND_LINE) * k;
    const r = p.canvas.getBoundingClientRect();
    const left = (r.left - p.card.getBoundingClientRect().left) * k;
    return { p, legend, head, left, w: r.width * k, h: r.height * k, height: Math.round(head + r.height * k + BOTTOM_PAD * k) };
  });
  const out = document.createElement('canvas');
  out.width = width;
  out.height = sections.reduce((s, x) => s + x.height, 0);
  const g = out.getContext('2d');
  g.fillStyle = PLOTS_IMAGE.background;
  g.fillRect(0, 0, out.width, out.height);
  g.textBaseline = 'top';
  let y = 0;
  sections.forEach((sec, n) => {
    g.fillStyle = PLOTS_IMAGE.title;
    g.font = titleFont(k);
    g.fillText(sec.p.heading, PAD * k, y + TITLE_TOP * k);
    const legendTop = y + (TITLE_TOP + TITLE_PX + 8) * k;
    g.font = legendFont(k);
    for (const e of sec.legend) {
      const ly = legendTop + e.line * LEGEND_LINE * k;
      g.fillStyle = e.color;
      g.fillRect(e.x, ly + 2 * k, SWATCH * k, SWATCH * k);
      g.fillStyle = PLOTS_IMAGE.title;
      g.fillText(e.label, e.x + (SWATCH + 6) * k, ly + 1 * k);
    }
    g.drawImage(sec.p.canvas, sec.left, y + sec.head, sec.w, sec.h);
    y += sec.height;
    if (n < sections.length - 1) {
      g.fillStyle = PLOTS_IMAGE.rule;
      g.fillRect(0, y - k, out.width, k);
    }
  });
  return canvasPng(out);
}
