// The % of cycle plot's benchmark (issue 27): the plot of 1,000 cycles (500 Left, 500 Right, each
// 101 points from normaliseCycles on the wasm) as the viewer draws it (web/app/plots/cycle-plot.js:
// uPlot's axes and means, the band and every thin line in one path per side), redrawn N times;
// beside the floor, the same canvas drawing the same 1,000 polylines with strokeCurves and no
// uPlot, and the way not taken, a uPlot series per cycle. Frame times: median and worst of N
// redraws, each ended by reading a pixel back (the drawing done, not queued). Never passes or fails.

const POINTS = 101;
const WIDTH = 800;
const HEIGHT = 300;

const median = (a) => {
  const s = [...a].sort((x, y) => x - y);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

// 1,000 cycles of a vertical-force-like series at 1 kHz: each side's cycles of 1.1 s, Left
// starting half a stride after Right; the curves and ensembles through normaliseCycles.
async function cycleData(normaliseCycles, count) {
  const stride = 1.1;
  const perSide = count / 2;
  const seconds = (perSide + 1) * stride;
  const n = Math.round(seconds * 1000);
  const time = new Float64Array(n);
  const fz = new Float64Array(n);
  let s = 7;
  const noise = () => ((s = (s * 1103515245 + 12345) % 2147483648) / 2147483648 - 0.5) * 60;
  for (let k = 0; k < n; k++) {
    const t = k / 1000;
    time[k] = t;
    const phase = (t % (stride / 2)) / 0.4;
    fz[k] = (phase < 1 ? 900 * Math.sin(Math.PI * phase) : 0) + noise();
  }
  const cycles = (offset) => Array.from({ length: perSide }, (_, i) => ({ start: offset + i * stride, end: offset + (i + 1) * stride }));
  const sides = [];
  for (const [context, offset] of [['Left', stride / 2], ['Right', 0]]) {
    const c = cycles(offset).filter((x) => x.end <= seconds);
    const r = await normaliseCycles(fz, time, c, { points: POINTS });
    sides.push({ context, cycles: c, ...r });
  }
  return sides;
}

const flush = (ctx) => ctx.getImageData(0, 0, 1, 1); // waits for the drawing, on the CPU canvas

// Times `draw()` N times (ms each), `ctx` flushed after each.
async function timeDraws(draw, ctx, runs) {
  const out = [];
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    await draw();
    flush(ctx);
    out.push(performance.now() - t0);
  }
  return out;
}

// deps: { normaliseCycles, createCycleView, strokeCurves, createUPlot, uPlot }.
export async function runCyclesBench(deps, { runs = 30, count = 1000 } = {}) {
  const { normaliseCycles, createCycleView, strokeCurves, createUPlot } = deps;
  const t0 = performance.now();
  const sides = await cycleData(normaliseCycles, count);
  const normaliseMs = performance.now() - t0;
  const curves = sides.reduce((n, s) => n + s.curves.length, 0);
  const style = () => ({ scale: 1, height: HEIGHT });

  // The viewer's view.
  const box = document.createElement('div');
  box.style.width = `${WIDTH}px`;
  document.body.append(box);
  const t1 = performance.now();
  const view = createCycleView(box, { unit: 'N', width: WIDTH, style });
  view.setData({ sides });
  flush(view.u.ctx);
  const firstMs = performance.now() - t1;
  const micro = () => new Promise((ok) => queueMicrotask(ok)); // uPlot commits in a microtask
  const viewer = await timeDraws(async () => {
    view.u.redraw(false, false);
    await micro();
  }, view.u.ctx, runs);

  // The floor: a plain canvas of the plot's size, the same polylines, no uPlot.
  const canvas = document.createElement('canvas');
  canvas.width = view.u.ctx.canvas.width;
  canvas.height = view.u.ctx.canvas.height;
  document.body.append(canvas);
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  const { left, top, width, height } = view.u.bbox;
  const yPos = (v) => top + (1 - (v + 200) / 1400) * height;
  const floor = await timeDraws(() => {
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    for (const s of sides) strokeCurves(ctx, s.curves, { left, width, yPos });
  }, ctx, runs);

  // The way not taken: a uPlot series per cycle.
  const box2 = document.createElement('div');
  document.body.append(box2);
  const x = Float64Array.from({ length: POINTS }, (_, i) => (i * 100) / (POINTS - 1));
  const all = sides.flatMap((s) => s.curves);
  const t2 = performance.now();
  const many = createUPlot(
    { width: WIDTH, height: HEIGHT, legend: { show: false }, cursor: { show: false }, scales: { x: { time: false } }, series: [{}, ...all.map(() => ({ stroke: 'rgba(77,171,247,0.1)', width: 1, points: { show: false } }))] },
    [x, ...all],
    box2,
  );
  flush(many.ctx);
  const manyFirstMs = performance.now() - t2;
  const perSeries = await timeDraws(async () => {
    many.redraw(false, false);
    await micro();
  }, many.ctx, Math.min(runs, 10));
  many.destroy();
  view.destroy();
  return {
    curves,
    points: POINTS,
    runs,
    normaliseMs,
    firstMs,
    manyFirstMs,
    viewer: { median: median(viewer), worst: Math.max(...viewer) },
    floor: { median: median(floor), worst: Math.max(...floor) },
    perSeries: { median: median(perSeries), worst: Math.max(...perSeries) },
  };
}

export function formatCyclesResult(where, r) {
  const f = (v) => v.toFixed(2);
  return [
    `${where}: the % of cycle plot of ${r.curves} cycles x ${r.points} points, ${r.runs} redraws (target: no frame over 50 ms)`,
    `  normaliseCycles (wasm), both sides      ${f(r.normaliseMs)} ms`,
    `  the viewer's plot, first draw          ${f(r.firstMs)} ms`,
    `  the viewer's plot, redraw              median ${f(r.viewer.median)} ms, worst ${f(r.viewer.worst)} ms`,
    `  floor: the same polylines, no uPlot    median ${f(r.floor.median)} ms, worst ${f(r.floor.worst)} ms`,
    `  ratio viewer / floor                   ${(r.viewer.median / r.floor.median).toFixed(2)} (median)`,
    `  a uPlot series per cycle, redraw       median ${f(r.perSeries.median)} ms, worst ${f(r.perSeries.worst)} ms (first draw ${f(r.manyFirstMs)} ms)`,
  ].join('\n');
}
