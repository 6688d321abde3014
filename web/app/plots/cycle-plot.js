// A plot over 0-100 % of a cycle (issue 27): one series of a plot group, every cycle a thin line,
// the mean of each side a thick line and its mean ± 1 SD a band, Left and Right in their colours
// (theme.js CYCLE_COLORS) on one plot, what the C++ computed (state/cycles.js: normaliseCycles).
// uPlot draws the axes and the means; the band and the thin lines are drawn on its canvas before
// the means, each side's cycles as one path (a uPlot series per cycle costs far more at 1,000
// cycles: bench/cycles/). The playhead shows, in its side's colour, where the current time lies in
// the cycle of each side holding it. A compared trial's ensemble (its own cycles, state/cycles.js)
// is drawn dashed: its means and a fainter band, no thin lines.
//
// attachCycles(plot, ...) gives a plot card (plots/plot.js) its time / % of cycle toggle and
// this view, switched by the cycles state (state/cycles.js setPercent), so a link keeps it. A
// series of one side (the right knee) whose other side is plotted too (the left knee: cycles.js
// partnerOf) can be drawn Left against Right on one figure: each knee over its own side's cycles.
import { el } from '../dom.js';
import { round } from '../format.js';
import { CYCLE_COLORS, ink, lightInk } from '../theme.js';
import { createUPlot } from './uplot.js';
import { axisLabel, plotOptions, restyle, usualPlotHeight } from './options.js';
import { runAfter } from './plot.js';

const MEAN_WIDTH = 2.4; // px at the usual type size
const BAND_ALPHA = 0.2;
const COMPARED_BAND_ALPHA = 0.1;
const COMPARED_DASH = [7, 4];

// How strongly each thin line shows among n: a dozen read as lines, a thousand as a haze.
export const cycleAlpha = (n) => Math.min(0.45, Math.max(0.08, 1.5 / Math.sqrt(Math.max(1, n))));

// Draws every curve of `curves` (arrays of `points` values over 0-100 %) as one path on ctx, in
// device pixels: x from `left` over `width`, y through yPos(v). NaN breaks a line. The same loop
// the benchmark's floor draws plain polylines with (bench/cycles/).
export function strokeCurves(ctx, curves, { left, width, yPos }) {
  ctx.beginPath();
  for (const c of curves) {
    const step = width / (c.length - 1);
    let down = false;
    for (let i = 0; i < c.length; i++) {
      const v = c[i];
      if (v !== v) {
        down = false;
        continue;
      }
      const x = left + i * step;
      const y = yPos(v);
      if (down) ctx.lineTo(x, y);
      else ctx.moveTo(x, y);
      down = true;
    }
  }
  ctx.stroke();
}

// The band of mean ± sd as one filled path (NaN points left out).
function fillBand(ctx, mean, sd, { left, width, yPos }) {
  const step = width / (mean.length - 1);
  const up = [];
  const down = [];
  for (let i = 0; i < mean.length; i++) {
    if (Number.isFinite(mean[i]) && Number.isFinite(sd[i])) {
      up.push([left + i * step, yPos(mean[i] + sd[i])]);
      down.push([left + i * step, yPos(mean[i] - sd[i])]);
    }
  }
  if (up.length < 2) return;
  ctx.beginPath();
  ctx.moveTo(up[0][0], up[0][1]);
  for (const [x, y] of up) ctx.lineTo(x, y);
  for (let i = down.length - 1; i >= 0; i--) ctx.lineTo(down[i][0], down[i][1]);
  ctx.closePath();
  ctx.fill();
}

// The least and greatest value of the curves and of mean ± sd, for the y axis: [min, max] or null.
function extent(sides) {
  let lo = Infinity;
  let hi = -Infinity;
  const take = (v) => {
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  };
  for (const s of sides) {
    for (const c of s.curves) for (let i = 0; i < c.length; i++) if (c[i] === c[i]) take(c[i]);
    for (let i = 0; i < s.mean.length; i++) if (Number.isFinite(s.mean[i] + s.sd[i])) (take(s.mean[i] + s.sd[i]), take(s.mean[i] - s.sd[i]));
  }
  return lo <= hi ? [lo, hi] : null;
}

const sideColor = (context) => ink(CYCLE_COLORS[context] ?? CYCLE_COLORS.General);

// The view in `container`: setData({ sides: [{ context, curves, mean, sd }], compared: the same
// of a compared trial (its curves not drawn), or [] }) draws it;
// place(t) the playhead at time t (s) in each side's cycle ({ context, cycles: [{ start, end }] }
// of the data); resize(width), restyle(style), redraw(), destroy().
export function createCycleView(container, { unit = '', width, style = () => ({ scale: 1, height: usualPlotHeight(1) }) }) {
  let sides = [];
  let compared = [];
  let range = null;
  let u = null;
  let lines = [];
  const points = () => sides[0]?.mean.length ?? 101;

  function drawUnder(plot) {
    const { ctx } = plot;
    const { left, top, width: w, height: h } = plot.bbox;
    const { min, max } = plot.scales.y;
    if (!(max > min)) return;
    const yPos = (v) => top + (1 - (v - min) / (max - min)) * h;
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, top, w, h);
    ctx.clip();
    for (const s of compared) {
      ctx.fillStyle = sideColor(s.context);
      ctx.globalAlpha = COMPARED_BAND_ALPHA;
      fillBand(ctx, s.mean, s.sd, { left, width: w, yPos });
    }
    for (const s of sides) {
      ctx.fillStyle = sideColor(s.context);
      ctx.globalAlpha = BAND_ALPHA;
      fillBand(ctx, s.mean, s.sd, { left, width: w, yPos });
    }
    ctx.lineWidth = Math.max(1, devicePixelRatio * 0.8);
    for (const s of sides) {
      ctx.strokeStyle = sideColor(s.context);
      ctx.globalAlpha = cycleAlpha(s.curves.length);
      strokeCurves(ctx, s.curves, { left, width: w, yPos });
    }
    ctx.restore();
  }

  function options(w) {
    const scale = style().scale;
    const o = plotOptions({ group: { unit, series: [] }, width: w, range: () => [0, 100], plugins: [], textScale: () => style().scale, height: style().height });
    o.cursor = { show: false };
    o.select = { show: false };
    o.scales.x = { time: false, range: () => [0, 100] };
    o.scales.y.range = () => {
      if (!range) return [0, 1];
      const [a, b] = range;
      if (b - a < 1e-9) return [a - 1, b + 1];
      const pad = (b - a) * 0.06;
      return [a - pad, b + pad];
    };
    o.axes[0].values = (plot, splits) => splits.map((v, i) => (i === splits.length - 1 ? `${round(v, 1)} %` : String(round(v, 1))));
    o.axes[0].splits = () => [0, 20, 40, 60, 80, 100];
    o.series = [
      { label: '% of cycle' },
      ...sides.map((s) => ({ label: `${s.context} mean`, stroke: () => sideColor(s.context), width: MEAN_WIDTH * Math.max(1, scale * 0.75), points: { show: false }, spanGaps: false })),
      ...compared.map((s) => ({ label: `${s.context} mean, compared`, stroke: () => sideColor(s.context), width: MEAN_WIDTH * Math.max(1, scale * 0.75), dash: COMPARED_DASH, points: { show: false }, spanGaps: false })),
    ];
    o.hooks = { drawAxes: [drawUnder] };
    return o;
  }
  const data = () => {
    const n = points();
    const x = Float64Array.from({ length: n }, (_, i) => (i * 100) / (n - 1));
    return [x, ...sides.map((s) => s.mean), ...compared.map((s) => s.mean)];
  };

  function build(w) {
    u?.destroy();
    for (const l of lines) l.remove();
    u = createUPlot(options(w), data(), container);
    lines = sides.map((s) => {
      const line = el('div', 'cycle-playhead');
      line.style.setProperty('--c', sideColor(s.context));
      line.style.display = 'none';
      u.over.appendChild(line);
      return line;
    });
  }

  const view = {
    get u() {
      return u;
    },
    get canvas() {
      return u?.ctx.canvas ?? null;
    },
    setData(next) {
      sides = next.sides;
      compared = next.compared ?? [];
      range = extent([...sides, ...compared.map((s) => ({ ...s, curves: [] }))]);
      build(width);
    },
    // The playhead at time t: in each side's cycle that holds it, as % of that cycle.
    place(t) {
      if (!u) return;
      sides.forEach((s, k) => {
        const c = s.cycles;
        let a = 0;
        let b = c.length;
        while (a < b) {
          const m = (a + b) >> 1;
          if (c[m].start <= t) a = m + 1;
          else b = m;
        }
        const cy = c[a - 1];
        const line = lines[k];
        if (!cy || t > cy.end) {
          if (line.style.display !== 'none') line.style.display = 'none';
          return;
        }
        line.style.display = '';
        line.style.transform = `translateX(${u.valToPos(((t - cy.start) / (cy.end - cy.start)) * 100, 'x').toFixed(1)}px)`;
      });
    },
    resize(w) {
      width = w;
      if (u && Math.abs(u.width - w) >= 2) u.setSize({ width: w, height: u.height });
    },
    restyle() {
      if (!u) return;
      restyle(u, style());
      for (const s of u.series.slice(1)) s.width = MEAN_WIDTH * Math.max(1, style().scale * 0.75);
      u.redraw(false, false);
    },
    redraw() {
      if (!u) return;
      lines.forEach((l, k) => l.style.setProperty('--c', sideColor(sides[k].context)));
      u.redraw(false, false);
    },
    destroy() {
      u?.destroy();
      u = null;
    },
  };
  return view;
}

// The series of `result` (state/cycles.js normalised()) a % plot of group shows first: a force
// plate's vertical force (Z), else its first.
function firstSeries(group, series) {
  if (group.quantity === 'force') {
    const z = series.findIndex((s) => s.label === 'Z');
    if (z >= 0) return z;
  }
  return 0;
}

// Gives `plot` (plots/plot.js) a button switching it between time and % of cycle, and the %
// view; cycles: state/cycles.js; playhead; style(): the plot's { scale, height }; partner(): the
// plotted group of the other side (cycles.js partnerOf), or null. Returns { exportView(), drawn(),
// partnerChanged() (call when plots came or went) }.
export function attachCycles(plot, { cycles, playhead, style, partner = () => null }) {
  const { card, group } = plot;
  const id = group.id;
  const button = card.addToggle('cycle-toggle', '% cycle', 'Show this plot over 0–100 % of each cycle (Left and Right), or over time');
  button.addEventListener('click', () => cycles.setPercent(id, !cycles.isPercent(id)));

  const box = el('div', 'cycle-view');
  box.hidden = true;
  const bar = el('div', 'cycle-bar');
  const select = el('select', 'cycle-series');
  select.title = 'The series shown over the cycle';
  select.setAttribute('aria-label', 'Series over the cycle');
  const legend = el('span', 'cycle-legend');
  // Left vs Right: this side's series and the other side's plot's, each over its own cycles.
  const pairBox = el('label', 'cycle-pair');
  const pairCheck = el('input');
  pairCheck.type = 'checkbox';
  const pairText = el('span');
  pairBox.append(pairCheck, pairText);
  pairBox.hidden = true;
  const note = el('p', 'cycle-note');
  note.hidden = true;
  const area = el('div', 'cycle-area');
  bar.append(select, pairBox, legend);
  box.append(bar, note, area);
  card.body.append(box);

  let view = null;
  let result = null; // cycles.normalised(group)'s
  let chosen = -1; // index into result.series
  let asked = 0;
  let paired = null; // the other side's group drawn with this one, or null
  const on = () => cycles.isPercent(id);
  const width = () => Math.max(120, card.body.clientWidth || card.el.clientWidth - 2);

  // Offers Left vs Right while the other side is plotted; drops it when that plot goes.
  function offerPair() {
    const other = group.item?.context ? partner() : null;
    pairBox.hidden = !other;
    if (other) {
      pairText.textContent = 'Left vs Right';
      pairBox.title = `With ${other.item.label} over its own side's cycles, each side's mean ± 1 SD`;
    }
    if (paired && paired !== other) {
      paired = null;
      pairCheck.checked = false;
      return true;
    }
    return false;
  }
  pairCheck.addEventListener('change', () => {
    paired = pairCheck.checked ? partner() : null;
    result = null;
    update();
  });

  // The item a side's curves are of on a Left-vs-Right figure ("Left knee …"), or null.
  const sideItem = (r, context) => r?.pair?.find((g) => g.item.context === context)?.item.label ?? null;

  function legendOf(r) {
    legend.replaceChildren();
    const s = r.series[chosen];
    for (const side of s?.sides ?? []) {
      const entry = el('span', 'cycle-side');
      entry.style.setProperty('--c', CYCLE_COLORS[side.context]);
      entry.style.setProperty('--c-light', lightInk(CYCLE_COLORS[side.context]));
      if (sideItem(r, side.context)) entry.title = sideItem(r, side.context);
      entry.append(el('span', 'cycle-swatch'), el('span', 'cycle-side-name', side.context), el('span', 'cycle-count', `${side.cycles.length} cycle${side.cycles.length === 1 ? '' : 's'}`));
      legend.append(entry);
    }
    const cmp = comparedSides(r, s);
    for (const side of cmp) {
      const entry = el('span', 'cycle-side cycle-compared');
      entry.style.setProperty('--c', CYCLE_COLORS[side.context]);
      entry.style.setProperty('--c-light', lightInk(CYCLE_COLORS[side.context]));
      entry.title = `Dashed: ${r.compared.name}, the compared trial, its own cycles`;
      entry.append(el('span', 'cycle-swatch dashed'), el('span', 'cycle-side-name', `${side.context} · ${r.compared.name}`), el('span', 'cycle-count', `${side.cycles.length} cycle${side.cycles.length === 1 ? '' : 's'}`));
      legend.append(entry);
    }
    if (r.compared && !cmp.length) legend.append(el('span', 'cycle-count', `${r.compared.name}: ${r.compared.error ?? 'no cycles of this series'}`));
    legend.append(el('span', 'cycle-key', 'thin: each cycle · thick: mean · band: ± 1 SD'));
  }

  // The compared trial's sides of series s (its match by label), or [].
  const comparedSides = (r, s) => (s && r?.compared?.series.find((x) => x.label === s.label)?.sides) ?? [];

  function draw() {
    const s = result?.series[chosen];
    if (!s || !s.sides.length) return;
    if (!view) view = createCycleView(area, { unit: axisLabel(group), width: width(), style });
    view.setData({ sides: s.sides, compared: comparedSides(result, s) });
    view.place(playhead.time);
  }

  function show(r) {
    result = r;
    if (r.error || !r.cycles.length || !r.series.length) {
      note.textContent = r.error ?? (r.series.length ? 'No cycles.' : 'This plot has no series of its own to show over a cycle.');
      note.hidden = false;
      bar.hidden = true;
      area.hidden = true;
      view?.destroy();
      view = null;
      area.replaceChildren();
      return;
    }
    note.hidden = true;
    bar.hidden = false;
    area.hidden = false;
    const labels = r.series.map((s) => s.label);
    if (chosen < 0 || chosen >= labels.length) chosen = firstSeries(group, r.series);
    const name = (l) => (group.title ? `${group.title} ${l}` : l);
    select.replaceChildren(...labels.map((l, i) => Object.assign(el('option', null, name(l)), { value: String(i) })));
    select.value = String(chosen);
    select.hidden = labels.length < 2;
    legendOf(r);
    draw();
  }

  select.addEventListener('change', () => {
    chosen = Number(select.value);
    legendOf(result);
    draw();
  });

  async function update() {
    const mine = ++asked;
    if (!on()) return;
    if (!result) {
      note.textContent = 'Finding the cycles…';
      note.hidden = false;
    }
    let r;
    try {
      r = paired ? await cycles.pair(group, paired) : await cycles.normalised(group);
    } catch (err) {
      r = { error: `This plot could not be shown over the cycle: ${err?.message ?? err}`, cycles: [], series: [] };
    }
    if (mine === asked && on()) show(r);
  }

  function apply() {
    const percent = on();
    button.hidden = !percent && !cycles.current.events; // a capture without events has no cycles to offer
    button.setAttribute('aria-pressed', String(percent));
    button.classList.toggle('on', percent);
    card.el.classList.toggle('cycle-mode', percent);
    box.hidden = !percent;
    if (plot.u) plot.u.root.style.display = percent ? 'none' : '';
    offerPair();
    if (percent) update();
  }

  const offMode = cycles.on('mode', (which) => which === id && apply());
  const offChange = cycles.on('change', () => {
    result = null;
    button.hidden = !on() && !cycles.current.events;
    if (on()) update();
  });

  // The plot's own methods, each followed by the view's.
  runAfter(plot, 'mount', () => apply());
  runAfter(plot, 'resize', (w) => view?.resize(w));
  runAfter(plot, 'restyle', () => view?.restyle());
  runAfter(plot, 'redraw', () => view?.redraw());
  runAfter(plot, 'placePlayhead', () => on() && view?.place(playhead.time));
  runAfter(plot, 'destroy', () => {
    offMode();
    offChange();
    view?.destroy();
  });
  apply();

  return {
    // Plots came or went: Left vs Right offered while the other side is plotted.
    partnerChanged() {
      if (offerPair() && on()) update();
    },
    // In % mode: { canvas, series: [{ label, color, shown }] } for the plots picture, else null.
    exportView() {
      if (!on() || !view?.canvas) return null;
      const s = result?.series[chosen];
      const heading = result?.pair ? result.pair.map((g) => g.item.label).join(' vs ') : card.heading;
      return {
        canvas: view.canvas,
        heading: `${heading}  % of cycle${s && result.series.length > 1 ? ` · ${s.label}` : ''}`,
        series: [
          ...(s?.sides ?? []).map((side) => ({ label: `${sideItem(result, side.context) ?? side.context} (${side.cycles.length} cycles): mean ± 1 SD`, color: ink(CYCLE_COLORS[side.context]), shown: true })),
          ...comparedSides(result, s).map((side) => ({ label: `${side.context} · ${result.compared.name} (${side.cycles.length} cycles), dashed`, color: ink(CYCLE_COLORS[side.context]), shown: true })),
        ],
      };
    },
    // What the % plot draws now, for tests and viewer.cycles(): { group, series (its label), file
    // (the model file it is of), sides: [{ context, cycles, mean, sd, curves }], compared: { name,
    // error, sides } with a comparison, pair: [Left group id, Right group id] Left vs Right } or null.
    drawn() {
      const s = result?.series[chosen];
      if (!on() || !s) return null;
      const compared = comparedSides(result, s);
      return { group: id, series: s.label, file: s.file, sides: s.sides, ...(result.pair ? { pair: result.pair.map((g) => g.id) } : {}), ...(result.compared ? { compared: { name: result.compared.name, error: result.compared.error, sides: compared } } : {}) };
    },
  };
}
