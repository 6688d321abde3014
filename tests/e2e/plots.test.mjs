// Custom plots (issue 14): a plot of several series built in the Channels tab or by
// window.viewer.addPlot, its values against the file's own rows, its share link (and a link's
// unknown series dropped with a notice), a measurement's series on their own files' time, the
// exported PNG; and the 3D toolbar in one row on a phone. Screenshots: tests/artifacts/plots-*.png.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterOpen } from './open.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn, timeout: 180_000 });

const SAMPLE = 'tests/data/samples/qtm-3d-2016-dynamic.tsv'; // 53 markers, 100 Hz
const MARKERS = ['L_HEAD', 'R_HEAD', 'SGL', 'SJN'];
const MEASUREMENT = ['walk_01.tsv', 'walk_01_a.tsv'].map((f) => `tests/data/measurement/${f}`);

const state = (page) => page.evaluate(() => window.viewer.state());
const frames2 = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
const shot = (ctx, page, name) => page.screenshot({ path: join(ctx.artifacts, `plots-${name}.png`) });
const noticeText = (page) => page.evaluate(() => (document.querySelector('#notice').hidden ? '' : document.querySelector('#notice').textContent));

async function newPage(context, url) {
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && page.problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  page.on('console', (m) => m.type() === 'error' && page.problems.push(`console.error: ${m.text()}`));
  await page.goto(url, { waitUntil: 'domcontentloaded', timeout: 60_000 });
  await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 60_000 });
  return page;
}

async function open(ctx, { width = 1280, height = 800, url = ctx.baseUrl, downloads = false } = {}) {
  const context = await ctx.browser.newContext({ viewport: { width, height }, acceptDownloads: downloads, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  return { context, page: await newPage(context, url) };
}

const choose = (page, files) => afterOpen(page, () => page.setInputFiles('#file-input', files));

// A QTM file's data rows by column name: { time: [...], col(name) -> [numbers] }.
function table(ctx, path) {
  const lines = readFileSync(join(ctx.root, path), 'latin1').split(/\r?\n/);
  const at = lines.findIndex((l) => /^(Frame|SAMPLE)\t/.test(l));
  const header = lines[at].split('\t');
  const rows = lines.slice(at + 1).filter(Boolean).map((l) => l.split('\t'));
  const col = (name) => {
    const k = header.indexOf(name);
    assert.ok(k >= 0, `${path} has no column ${name}`);
    return rows.map((r) => Number(r[k]));
  };
  return { time: col(header[1]), col };
}

// The legend text the plots show (web/app/format.js reading()).
function readingOf(v) {
  const a = Math.abs(v);
  return v.toFixed(a >= 1000 ? 1 : a >= 100 ? 2 : 3);
}

// The custom card of id: its heading, legend labels and values.
const card = (page, id) =>
  page.evaluate((g) => {
    const c = document.querySelector(`.plot-card[data-group="${CSS.escape(g)}"]`);
    if (!c) return null;
    const texts = (sel) => [...c.querySelectorAll(sel)].map((e) => e.textContent);
    return { name: c.querySelector('.plot-item').textContent, title: c.querySelector('.plot-title').textContent, labels: texts('.legend-label'), values: texts('.legend-value'), canvas: !!c.querySelector('canvas') };
  }, id);

// Seeks and waits until the playhead is at frame index `index` and the legends have been written.
async function seekIndex(page, t, index) {
  await page.evaluate((x) => window.viewer.seek(x), t);
  await page.waitForFunction((i) => window.viewer.state().index === i, index);
  await frames2(page);
}

test('plots: every plot canvas is drawn by the CPU (willReadFrequently), custom plots too', async (ctx) => {
  const { page } = await open(ctx);
  await page.evaluate(() => window.viewer.addPlot([{ item: 'aircraft', component: 'X' }, { item: 'gimbal', component: 'X' }]));
  await frames2(page);
  const attrs = await page.evaluate(() =>
    [...document.querySelectorAll('.plot-card canvas')].map((c) => c.getContext('2d').getContextAttributes().willReadFrequently),
  );
  assert.ok(attrs.length >= 4, `plot canvases: ${attrs.length}`);
  assert.deepEqual(attrs, attrs.map(() => true));
  assert.deepEqual(page.problems, []);
});

test('plots: Ctrl+wheel zooms every plot about the pointer, a horizontal or Shift wheel pans, a plain wheel scrolls the list; the link keeps the range', async (ctx) => {
  const { page } = await open(ctx);
  const span = await page.evaluate(() => (window.viewer.seek(1e9), window.viewer.state().time)); // the demo starts at 0 s
  const box = await page.locator('.plot-card .u-over').first().boundingBox();
  const timeAt = (f, r) => r[0] + f * (r[1] - r[0]);
  // Zoom in about 30 % across the plot: that time stays 30 % across.
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  const before = [0, span];
  const at = timeAt(0.3, before);
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, -300);
  await page.keyboard.up('Control');
  await page.waitForFunction(() => window.viewer.state().range !== null);
  const zoomed = (await state(page)).range;
  const want = Math.exp(-300 * 0.002) * span;
  assert.ok(Math.abs(zoomed[1] - zoomed[0] - want) < 0.02 * span, `zoomed to ${JSON.stringify(zoomed)}, width ${want} expected`);
  assert.ok(Math.abs((at - zoomed[0]) / (zoomed[1] - zoomed[0]) - 0.3) < 0.01, `the pointer's time moved: ${JSON.stringify(zoomed)}`);
  assert.equal((await state(page)).loop, true, 'a first range turns Loop on, as a drag zoom');
  // Pan right by a horizontal wheel of a tenth of the plot's width: a tenth of the range later.
  await page.mouse.wheel(box.width / 10, 0);
  await page.waitForFunction((z) => window.viewer.state().range[0] !== z[0], zoomed);
  const panned = (await state(page)).range;
  const w = zoomed[1] - zoomed[0];
  assert.ok(Math.abs(panned[0] - (zoomed[0] + w / 10)) < 0.01 * w && Math.abs(panned[1] - panned[0] - w) < 1e-6 * span, `panned to ${JSON.stringify(panned)} from ${JSON.stringify(zoomed)}`);
  // Shift+wheel pans back (left), and never past the start.
  await page.keyboard.down('Shift');
  await page.mouse.wheel(0, -box.width * 20);
  await page.keyboard.up('Shift');
  await page.waitForFunction(() => window.viewer.state().range[0] === 0);
  const start = (await state(page)).range;
  assert.ok(Math.abs(start[1] - w) < 1e-6 * span, `the width changed at the start: ${JSON.stringify(start)}`);
  // A plain wheel scrolls the plot list, the range stays.
  const scrolled = await page.evaluate(() => document.querySelector('#panel-plots').scrollTop);
  await page.mouse.wheel(0, 200);
  await page.waitForTimeout(300);
  assert.deepEqual((await state(page)).range, start);
  assert.ok((await page.evaluate(() => document.querySelector('#panel-plots').scrollTop)) > scrolled, 'the list did not scroll');
  // The link keeps the range.
  const link = await page.evaluate(() => window.viewer.link());
  assert.ok(new URLSearchParams(link.split('#')[1]).get('range')?.startsWith('0,'), link);
  assert.deepEqual(page.problems, []);
});

test('plots: a plot of four markers\' X built in the Channels tab: 4 series with the file\'s values; hover; the link reopens it; PNG', async (ctx) => {
  const { context, page } = await open(ctx, { downloads: true });
  await choose(page, join(ctx.root, SAMPLE));
  await page.click('#tab-channels');
  await page.click('.plot-builder-summary');
  await page.selectOption('.plot-builder-items', MARKERS.map((label) => ({ label })));
  await page.selectOption('.plot-builder-component', 'X');
  await page.click('.plot-builder-add');
  assert.deepEqual(await page.$$eval('.plot-builder-chip span', (e) => e.map((x) => x.textContent)), MARKERS.map((m) => `${m} X`));
  await shot(ctx, page, 'builder-1280x800');
  await page.click('.plot-builder-make');
  await page.waitForFunction(() => window.viewer.state().customPlots.length === 1);
  // The pointer off the plots: where Make was clicked, the new plot may lie under it in the Plots
  // tab, and its legend would show the hovered time's values, not the playhead's.
  await page.mouse.move(5, 5);
  const s = await state(page);
  const [plot] = s.customPlots;
  assert.deepEqual(plot.series.map((x) => [x.item, x.component, x.label]), MARKERS.map((m, k) => [`m${k}`, 'x', m]));
  assert.equal(await page.locator('#tab-plots').getAttribute('aria-selected'), 'true', 'the Plots tab shows the new plot');

  // At frame 101 (index 100, 1.00 s) the legend shows the file's own X of each marker.
  const file = table(ctx, SAMPLE);
  await seekIndex(page, file.time[100], 100);
  const c = await card(page, plot.id);
  assert.ok(c.canvas, 'the card has its plot');
  assert.equal(c.title, 'X (mm)');
  assert.deepEqual(c.labels, MARKERS);
  assert.deepEqual(c.values, MARKERS.map((m) => readingOf(file.col(`${m} X`)[100])));

  // Pointing at the plot: the hovered time, and every series' value at that time.
  const box = await page.locator(`.plot-card[data-group="${plot.id}"] .u-over`).boundingBox();
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  await page.waitForFunction((g) => !document.querySelector(`.plot-card[data-group="${g}"] .plot-hover-time`).hidden, plot.id);
  const hovered = await page.evaluate((g) => document.querySelector(`.plot-card[data-group="${g}"] .plot-hover-time`).textContent, plot.id);
  const th = Number(hovered.replace(' s', ''));
  const ih = file.time.findIndex((t) => Math.abs(t - th) < 5e-4);
  assert.ok(ih > 0 && ih !== 100, `hovered ${hovered}`);
  const ch = await card(page, plot.id);
  assert.deepEqual(ch.values, MARKERS.map((m) => readingOf(file.col(`${m} X`)[ih])), `values at the hovered ${hovered}`);
  await shot(ctx, page, 'four-markers-1280x800');
  await page.mouse.move(5, 5);

  // The exported plots picture holds the custom plot (its legend drawn in).
  const [dl] = await Promise.all([page.waitForEvent('download'), page.evaluate(() => window.viewer.exportAs('plots-png'))]);
  await dl.saveAs(join(ctx.artifacts, 'plots-export.png'));

  // The link keeps it; a new page with the link asks for the file, which restores the plot.
  await page.waitForFunction(() => location.hash.includes('plot=m0:x,m1:x,m2:x,m3:x'));
  const link = await page.evaluate(() => window.viewer.link());
  const page2 = await newPage(context, link);
  await page2.waitForSelector('#notice:not([hidden])');
  await choose(page2, join(ctx.root, SAMPLE));
  await page2.waitForFunction(() => window.viewer.state().customPlots.length === 1);
  assert.deepEqual((await state(page2)).customPlots.map((p) => p.series), s.customPlots.map((p) => p.series));

  // Removing it from its card empties the list and the link.
  await page.click(`.plot-card[data-group="${plot.id}"] .plot-remove`);
  assert.deepEqual((await state(page)).customPlots, []);
  await page.waitForFunction(() => !location.hash.includes('plot='));
  assert.deepEqual(page.problems, []);
  assert.deepEqual(page2.problems, []);
});

test('plots: window.viewer.addPlot: the speed of two bodies, mixed series; a link reopens them; unknown series dropped with a notice', async (ctx) => {
  const { context, page } = await open(ctx);
  const id = await page.evaluate(() => window.viewer.addPlot([{ derived: 'speed:aircraft' }, { derived: 'speed:gimbal', component: 'speed' }]));
  assert.equal(typeof id, 'string');
  const id2 = await page.evaluate(() => window.viewer.addPlot([{ item: 'aircraft', component: 'Z' }, { item: 'b0', component: 'residual' }]));
  const s = await state(page);
  assert.deepEqual(s.customPlots.map((p) => p.id), [id, id2]);
  assert.deepEqual(s.customPlots[0].series.map((x) => [x.derived, x.component]), [['speed:aircraft', 0], ['speed:gimbal', 0]]);
  assert.deepEqual(s.derived, [], 'a custom plot of a derived series adds no derived card');
  await page.evaluate(() => document.querySelector('#panel-plots').scrollTo(0, 0));
  await shot(ctx, page, 'api-1280x800');
  // Its values are the derived series' own (window.viewer.derive: the analysis in the wasm).
  await page.evaluate(() => window.viewer.seek(7.5));
  await page.waitForFunction(() => Math.abs(window.viewer.state().time - 7.5) < 0.01);
  await frames2(page);
  const index = (await state(page)).index;
  const expected = await page.evaluate(async (i) => {
    const out = [];
    for (const spec of ['speed:aircraft', 'speed:gimbal']) out.push((await window.viewer.derive(spec)).values[0][i]);
    return out;
  }, index);
  await frames2(page);
  const c = await card(page, id);
  assert.deepEqual(c.values, expected.map(readingOf));
  assert.equal(c.title, 'speed (mm/s)');
  assert.deepEqual(c.labels, ['aircraft', 'gimbal']);
  const c2 = await card(page, id2);
  assert.equal(c2.labels.length, 2);
  assert.equal(c2.title, '(mm)');
  assert.deepEqual(c2.labels, ['aircraft Z', 'gimbal Residual']);

  // An unknown series alone rejects with its name.
  const err = await page.evaluate(() => window.viewer.addPlot([{ item: 'nobody', component: 'x' }]).then(() => '', (e) => e.message));
  assert.match(err, /nobody/);

  // The link reopens both plots (the demo: no src).
  await page.waitForFunction(() => (location.hash.match(/plot=/g) ?? []).length === 2);
  const link = await page.evaluate(() => window.viewer.link());
  const page2 = await newPage(context, link);
  await page2.waitForFunction(() => window.viewer.state().customPlots.length === 2);
  assert.deepEqual((await state(page2)).customPlots.map((p) => p.series), s.customPlots.map((p) => p.series));

  // Unknown series in a link: dropped with a notice; the known one plotted; nothing breaks.
  const bad = `${ctx.baseUrl}#t=1&plot=b1:x,m99:x,zz,b7:q&plot=m99:y&plot=%E0%A4%A@0`;
  const page3 = await newPage(context, bad);
  await page3.waitForFunction(() => window.viewer.state().customPlots.length === 1);
  await page3.waitForSelector('#notice:not([hidden])');
  const note = await noticeText(page3);
  for (const t of ['m99', 'zz', 'b7']) assert.ok(note.includes(t), `the notice names ${t}: ${note}`);
  assert.deepEqual((await state(page3)).customPlots[0].series.map((x) => [x.item, x.component]), [['b1', 'x']]);
  assert.equal((await state(page3)).error, '', 'a dropped series is a note, not an error');
  await shot(ctx, page3, 'link-dropped-1280x800');
  for (const p of [page, page2, page3]) assert.deepEqual(p.problems, []);
});

test('plots: a measurement: a marker and an analog channel in one plot, each at its own file\'s samples', async (ctx) => {
  const { page } = await open(ctx);
  await choose(page, MEASUREMENT.map((f) => join(ctx.root, f)));
  const ids = await page.evaluate(() => window.viewer.summary().files.map((f) => f.name));
  assert.deepEqual(ids, ['walk_01.tsv', 'walk_01_a.tsv']);
  // The analog channel first: the pointer reads its samples (500 Hz).
  const id = await page.evaluate(() => window.viewer.addPlot([{ item: 'FP1 Fz', component: 'v' }, { item: 'HeadFront', component: 'x' }]));
  const s = await state(page);
  assert.deepEqual(s.customPlots[0].series.map((x) => [x.item, x.component]), [['f1.c0', 'v'], ['m0', 'x']]);
  const cam = table(ctx, MEASUREMENT[0]);
  const analog = table(ctx, MEASUREMENT[1]);
  for (const i of [10, 37]) {
    await seekIndex(page, cam.time[i], i);
    const j = analog.time.findIndex((t) => Math.abs(t - cam.time[i]) < 1e-9);
    const c = await card(page, id);
    assert.deepEqual(c.values, [readingOf(analog.col('FP1 Fz')[j]), readingOf(cam.col('HeadFront X')[i])], `at ${cam.time[i]} s`);
    assert.deepEqual(c.labels, ['FP1 Fz', 'HeadFront X']);
    assert.equal(c.title, '', 'no unit: the analog file does not say its channel\'s');
  }
  // Under the pointer: the hovered time is an analog sample's (between two camera frames), and
  // the header shows that sample's value and the camera frame at or before it.
  const box = await page.locator(`.plot-card[data-group="${id}"] .u-over`).boundingBox();
  let between = null;
  for (let f = 0.4; f < 0.6 && !between; f += 0.0037) {
    await page.mouse.move(box.x + box.width * f, box.y + box.height / 2);
    await frames2(page);
    const label = await page.evaluate((g) => document.querySelector(`.plot-card[data-group="${g}"] .plot-hover-time`).textContent, id);
    const t = Number(label.replace(' s', ''));
    const j = analog.time.findIndex((x) => Math.abs(x - t) < 5e-4);
    if (j < 0 || Math.abs(t * 50 - Math.round(t * 50)) < 1e-6) continue; // on a camera frame
    const i = cam.time.findLastIndex((x) => x <= t + 1e-9);
    between = { t, values: (await card(page, id)).values, want: [readingOf(analog.col('FP1 Fz')[j]), readingOf(cam.col('HeadFront X')[i])] };
  }
  assert.ok(between, 'the pointer never showed an analog sample between camera frames');
  assert.deepEqual(between.values, between.want, `at the hovered ${between.t} s`);
  await shot(ctx, page, 'measurement-1280x800');
  assert.deepEqual(page.problems, []);
});

test("plots: pointing at a file's plot of another rate than the time base's shows that file's sample time and value", async (ctx) => {
  const { page } = await open(ctx);
  await choose(page, MEASUREMENT.map((f) => join(ctx.root, f)));
  assert.ok(await page.evaluate(() => window.viewer.setVisible('FP1 Fz', 'values', true)), 'no FP1 Fz plot');
  const group = 'f1.c0:values'; // the analog file (500 Hz); the 3D file (50 Hz) is the time base
  await page.evaluate((g) => document.querySelector(`.plot-card[data-group="${g}"]`).scrollIntoView(), group);
  await page.waitForSelector(`.plot-card[data-group="${group}"] canvas`);
  await frames2(page);
  const analog = table(ctx, MEASUREMENT[1]);
  const box = await page.locator(`.plot-card[data-group="${group}"] .u-over`).boundingBox();
  let between = null;
  for (let f = 0.4; f < 0.6 && !between; f += 0.0037) {
    await page.mouse.move(box.x + box.width * f, box.y + box.height / 2);
    await frames2(page);
    const label = await page.evaluate((g) => document.querySelector(`.plot-card[data-group="${g}"] .plot-hover-time`).textContent, group);
    const t = Number(label.replace(' s', ''));
    if (Math.abs(t * 50 - Math.round(t * 50)) < 1e-6) continue; // on a camera frame
    const j = analog.time.findIndex((x) => Math.abs(x - t) < 5e-4);
    between = { t, j, value: await page.textContent(`.plot-card[data-group="${group}"] .legend-value`) };
  }
  assert.ok(between, "the pointer on the analog plot never showed an analog sample's time between camera frames");
  assert.ok(between.j >= 0, `the hovered ${between.t} s is no analog sample's time`);
  assert.equal(between.value, readingOf(analog.col('FP1 Fz')[between.j]), `FP1 Fz at the hovered ${between.t} s`);
  assert.deepEqual(page.problems, []);
});

// Every event name and dashed line the plots draw: CanvasRenderingContext2D wrapped before the
// page runs, each call kept with its canvas (numbered), in device px; a name with its card's group.
function recordEventDraws(names) {
  const P = CanvasRenderingContext2D.prototype;
  const { fillText, moveTo } = P;
  const ids = new WeakMap();
  let n = 0;
  const canvasId = (c) => {
    if (!ids.has(c)) ids.set(c, ++n);
    return ids.get(c);
  };
  window.__eventDraws = [];
  P.fillText = function (text, x, y, ...rest) {
    if (names.includes(text)) {
      window.__eventDraws.push({ kind: 'name', canvas: canvasId(this.canvas), group: this.canvas.closest('.plot-card')?.dataset.group ?? null, text, x, y, align: this.textAlign, font: this.font, width: this.measureText(text).width });
    }
    return fillText.call(this, text, x, y, ...rest);
  };
  P.moveTo = function (x, y) {
    if (this.getLineDash().length) window.__eventDraws.push({ kind: 'line', canvas: canvasId(this.canvas), x });
    return moveTo.call(this, x, y);
  };
}

// The plots redrawn (a theme set redraws every live plot), then what they drew of the events.
async function eventDraws(page) {
  await page.evaluate(() => {
    window.__eventDraws = [];
    window.viewer.setTheme('dark');
  });
  await frames2(page);
  return page.evaluate(() => window.__eventDraws);
}

// Each name's horizontal extent [left, right] in device px and the dashed lines inside it.
function namesCrossed(draws) {
  const names = draws.filter((d) => d.kind === 'name');
  assert.ok(names.length >= 2, `event names drawn: ${JSON.stringify(draws)}`);
  return names
    .map((d) => {
      const left = d.align === 'right' || d.align === 'end' ? d.x - d.width : d.align === 'center' ? d.x - d.width / 2 : d.x;
      const crossing = draws.filter((l) => l.kind === 'line' && l.canvas === d.canvas && l.x >= left - 1 && l.x <= left + d.width + 1);
      return crossing.length ? `${d.text} at ${Math.round(left)}..${Math.round(left + d.width)} (${d.align}) crossed at ${crossing.map((l) => l.x)}` : null;
    })
    .filter(Boolean);
}

const namePx = (draws) => Math.min(...draws.filter((d) => d.kind === 'name').map((d) => parseFloat(/([0-9.]+)px/.exec(d.font)[1])));

test('plots: event names sit beside their dashed lines, not through them ("LH$"), and grow in presentation', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1920, height: 1080 }, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  await context.addInitScript(recordEventDraws, ['LHS', 'RHS']);
  const page = await newPage(context, ctx.baseUrl);
  const files = ['walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_a.tsv', 'walk_01_f_1.tsv', 'walk_01_f_2.tsv', 'walk_01_s_Walker.tsv'];
  await choose(page, files.map((f) => join(ctx.root, 'tests/data/measurement', f)));
  await frames2(page);
  const off = await eventDraws(page);
  assert.deepEqual(namesCrossed(off), [], 'a name drawn through by a dashed line');
  await page.locator('.plot-card').first().screenshot({ path: join(ctx.artifacts, 'plots-event-names-1920x1080.png') });

  await page.evaluate(() => window.viewer.setPresentation(true));
  await page.selectOption('#present-focus', await page.evaluate(() => document.querySelector('.plot-card').dataset.group));
  await frames2(page);
  await frames2(page);
  const on = await eventDraws(page);
  assert.deepEqual(namesCrossed(on), [], 'a name drawn through by a dashed line in presentation');
  assert.ok(namePx(on) >= namePx(off) * 1.3, `event names ${namePx(off)} px -> ${namePx(on)} px in presentation`);
  await shot(ctx, page, 'event-names-present-1920x1080');
  assert.deepEqual(page.problems, []);
});

// Each plot's data area (uPlot's over layer) in its canvas' device px, by group: { top, height }.
const dataAreas = (page) =>
  page.evaluate(() =>
    Object.fromEntries(
      [...document.querySelectorAll('.plot-card[data-group]')].filter((c) => c.querySelector('.u-over')).map((c) => {
        const over = c.querySelector('.u-over').getBoundingClientRect();
        const canvas = c.querySelector('.uplot canvas').getBoundingClientRect();
        return [c.dataset.group, { top: (over.top - canvas.top) * devicePixelRatio, height: over.height * devicePixelRatio }];
      }),
    ),
  );

test('plots: event names above the data, not over a force peak; "no unit in file" only where it fits the plot, else in the header (TYPE-4 C3D)', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1920, height: 1080 }, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  await context.addInitScript(recordEventDraws, ['Foot Strike', 'Foot Off', 'no unit in file']);
  const page = await newPage(context, ctx.baseUrl);
  await choose(page, [join(ctx.root, 'tests/data/c3d/sample_10/TYPE-4.C3D')]);
  await frames2(page);
  // Both layouts a teacher meets: the page, and presenting the 3D view with the plots (short plots).
  for (const presenting of [false, true]) {
    if (presenting) {
      await page.evaluate(() => window.viewer.setPresentation(true));
      await page.selectOption('#present-focus', 'both');
      await frames2(page);
      await frames2(page);
    }
    const where = presenting ? 'presenting' : 'on the page';
    const draws = await eventDraws(page);
    const areas = await dataAreas(page);
    const names = draws.filter((d) => d.text === 'Foot Strike' && areas[d.group]);
    assert.ok(names.length >= 3, `"Foot Strike" drawn on the force and analog plots ${where}: ${JSON.stringify(draws)}`);
    const px = (d) => parseFloat(/([0-9.]+)px/.exec(d.font)[1]);
    const over = names.filter((d) => d.y + px(d) > areas[d.group].top + 0.5).map((d) => `${d.group}: ${d.y}+${px(d)} > ${areas[d.group].top}`);
    assert.deepEqual(over, [], `an event name reaching into the data ${where}`);
    const labels = draws.filter((d) => d.text === 'no unit in file' && areas[d.group]);
    const cut = labels.filter((d) => d.width > areas[d.group].height + 0.5).map((d) => `${d.group}: ${d.width} along ${areas[d.group].height}`);
    assert.deepEqual(cut, [], `an axis label longer than its plot ${where}`);
    const heads = await page.evaluate(() =>
      Object.fromEntries([...document.querySelectorAll('.plot-card[data-group*=":values"]')].map((c) => [c.dataset.group, c.querySelector('.plot-axis-note:not([hidden])')?.textContent ?? ''])),
    );
    const channels = Object.keys(heads);
    assert.ok(channels.length >= 3, `analog channels plotted: ${channels}`);
    for (const g of channels.filter((g) => areas[g])) {
      const onAxis = labels.some((d) => d.group === g);
      assert.equal(heads[g], onAxis ? '' : 'no unit in file', `${g} ${where}: "no unit in file" on its axis or in its header, once`);
    }
    if (presenting) assert.ok(channels.some((g) => heads[g]), 'presenting, a short analog plot says "no unit in file" in its header');
    await shot(ctx, page, `c3d-type4-events-${presenting ? 'present-' : ''}1920x1080`);
  }
  assert.deepEqual(page.problems, []);
});

test("plots: a custom plot draws the measurement's events as a file's plot does, where the time base has none", async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  await context.addInitScript(recordEventDraws, ['LHS', 'RHS']);
  const page = await newPage(context, ctx.baseUrl);
  // The skeleton first: it is the time base (the first camera file), and has no events; QTM wrote
  // them (LHS 0.1 s, RHS 0.6 s) into the 3D file.
  await choose(page, ['walk_01_s_Walker.tsv', 'walk_01.tsv'].map((f) => join(ctx.root, 'tests/data/measurement', f)));
  assert.deepEqual(await page.evaluate(() => window.viewer.summary().files.map((f) => f.name)), ['walk_01_s_Walker.tsv', 'walk_01.tsv']);
  const onBase = await page.evaluate(() => window.viewer.addPlot([{ item: 'Hips', component: 'x' }]));
  const onOther = await page.evaluate(() => window.viewer.addPlot([{ item: 'HeadFront', component: 'x' }, { item: 'Hips', component: 'z' }]));
  const s = await state(page);
  assert.ok(!s.customPlots[0].series[0].item.startsWith('f'), `Hips is the time base's: ${s.customPlots[0].series[0].item}`);
  assert.equal(s.customPlots[1].series[0].item, 'f1.m0', "HeadFront is the 3D file's (file 1)");
  await page.evaluate(() => window.viewer.setVisible('HeadFront', 'position', true));
  await frames2(page);
  const names = (draws) => {
    const by = {};
    for (const d of draws.filter((x) => x.kind === 'name')) (by[d.group] ??= new Set()).add(d.text);
    return Object.fromEntries(Object.entries(by).map(([g, set]) => [g, [...set].sort()]));
  };
  const drawn = names(await eventDraws(page));
  const filePlot = 'f1.m0:position';
  assert.deepEqual(drawn[filePlot], ['LHS', 'RHS'], `a file's plot (${filePlot}) draws the 3D file's events: ${JSON.stringify(drawn)}`);
  assert.deepEqual(drawn[onBase], ['LHS', 'RHS'], `the custom plot of the time base's segment: ${JSON.stringify(drawn)}`);
  assert.deepEqual(drawn[onOther], ['LHS', 'RHS'], `the custom plot of two files: ${JSON.stringify(drawn)}`);
  await page.evaluate(() => document.querySelector('#panel-plots').scrollTo(0, 0));
  await shot(ctx, page, 'custom-events-1280x800');
  assert.deepEqual(page.problems, []);
});

// The visible controls of the 3D toolbar, the top bar and the transport, with their boxes.
const controls = (page) =>
  page.evaluate(() => {
    const box = (e) => {
      const r = e.getBoundingClientRect();
      return { name: e.textContent.trim() || e.id || e.className, left: r.left, top: r.top, right: r.right, bottom: r.bottom };
    };
    const shown = (sel) => [...document.querySelectorAll(sel)].filter((e) => e.offsetParent !== null && e.getBoundingClientRect().width > 0).map(box);
    return {
      tools: shown('.view-tools > .seg, .view-tools > .tool-field, .view-tools > .btn, .view-tools > .tool-more-menu > *'),
      other: shown('.top-actions .btn, .top-actions select, .transport .btn, .transport select, .timeline'),
      viewport: box(document.querySelector('#viewport')),
      w: innerWidth,
      h: innerHeight,
    };
  });

const overlaps = (a, b) => a.left < b.right - 0.5 && a.right > b.left + 0.5 && a.top < b.bottom - 0.5 && a.bottom > b.top + 0.5;

for (const [w, h] of [[390, 844], [844, 390], [820, 1180]]) {
  test(`plots: the 3D toolbar in one row at ${w}x${h}, nothing overlapping or off the screen; ⋯ holds the rest`, async (ctx) => {
    const { page } = await open(ctx, { width: w, height: h });
    await frames2(page);
    const c = await controls(page);
    const all = [...c.tools, ...c.other];
    const off = all.filter((r) => r.left < 0 || r.top < 0 || r.right > c.w + 0.5 || r.bottom > c.h + 0.5);
    assert.deepEqual(off, [], 'off the screen');
    const tops = c.tools.map((r) => r.top);
    const bottoms = c.tools.map((r) => r.bottom);
    const rowHeight = Math.max(...c.tools.map((r) => r.bottom - r.top));
    assert.ok(Math.max(...bottoms) - Math.min(...tops) <= rowHeight + 1, `toolbar rows: ${JSON.stringify(c.tools)}`);
    assert.ok(Math.max(...bottoms) - c.viewport.top < Math.min(60, c.viewport.bottom - c.viewport.top), 'the toolbar takes one row at the top of the scene');
    // No camera button clipped by its group (the group's overflow is hidden).
    const clipped = await page.evaluate(() => {
      const seg = document.querySelector('.view-tools .seg').getBoundingClientRect();
      return [...document.querySelectorAll('.view-tools .seg .btn')].filter((b) => {
        const r = b.getBoundingClientRect();
        return r.left < seg.left - 0.5 || r.right > seg.right + 0.5;
      }).map((b) => b.textContent);
    });
    assert.deepEqual(clipped, [], 'camera buttons cut off');
    const pairs = [];
    for (let i = 0; i < all.length; i++) for (let j = i + 1; j < all.length; j++) if (overlaps(all[i], all[j])) pairs.push(`${all[i].name} / ${all[j].name}`);
    assert.deepEqual(pairs, [], 'overlapping controls');
    await shot(ctx, page, `toolbar-${w}x${h}`);

    // Shape, Trail and Names: in the row, or in the ⋯ menu, which opens inside the screen.
    const more = page.locator('#tool-more');
    if (await more.isVisible()) {
      assert.equal(await page.locator('#trail').isVisible(), false, 'Trail waits behind ⋯');
      await more.click();
      await page.waitForSelector('#trail', { state: 'visible' });
      const menu = await page.evaluate(() => {
        const r = document.querySelector('#tool-more-menu').getBoundingClientRect();
        return { left: r.left, right: r.right, bottom: r.bottom };
      });
      assert.ok(menu.left >= 0 && menu.right <= w && menu.bottom <= h, `menu ${JSON.stringify(menu)}`);
      const before = (await state(page)).visible;
      await page.click('#labels');
      assert.equal(await page.isChecked('#labels'), false, 'Names can be cleared from the menu');
      assert.deepEqual((await state(page)).visible, before);
      await shot(ctx, page, `toolbar-${w}x${h}-more`);
      await page.mouse.click(Math.round(w / 2), Math.round(c.viewport.bottom - 20));
      await page.waitForSelector('#trail', { state: 'hidden' });
    } else {
      assert.equal(await page.locator('#trail').isVisible(), true);
    }
    // The New plot form fits the panel's width.
    await page.click('#tab-channels');
    await page.click('.plot-builder-summary');
    const form = await page.evaluate(() => {
      const panel = document.querySelector('#panel-channels').getBoundingClientRect();
      const r = (e) => e.getBoundingClientRect();
      const out = [...document.querySelectorAll('.plot-builder-form > *')].filter((e) => r(e).width > 0 && (r(e).left < panel.left - 0.5 || r(e).right > panel.right + 0.5));
      return out.map((e) => `${e.className}: ${Math.round(r(e).left)}..${Math.round(r(e).right)} in ${Math.round(panel.left)}..${Math.round(panel.right)}`);
    });
    assert.deepEqual(form, [], 'the New plot form is wider than its panel');
    await page.locator('.plot-builder').scrollIntoViewIfNeeded();
    await shot(ctx, page, `builder-${w}x${h}`);
    assert.deepEqual(page.problems, []);
  });
}
