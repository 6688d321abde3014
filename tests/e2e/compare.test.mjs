// Two trials compared (issue 13): reach_01 open, reach_02 compared (tests/data/compare, written by
// make_compare.py), aligned by an event. The ghosts' screen positions, the dashed series' values
// and the Info differences are checked against the two files' own rows, read here; which trial is
// which (the tags, labels and the ghosts' look). And what a set opens with plotted (issue 31):
// a drone's 3D and 6D files (tests/data/viewer/drone_01*.tsv) plot the body first.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { near, projected } from './project.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const DIR = 'tests/data/compare';
const A = ['reach_01.tsv', 'reach_01_6D.tsv'];
const B = ['reach_02.tsv', 'reach_02_6D.tsv'];
// Fixtures as hosted URLs: names in tests/data/`dir`.
const hosted = (names, dir = 'compare') => names.map((n) => `hosted/${dir}/${n}`);

// A fixture's (of `dir`) header, its data rows as numbers, and its events ({ name: time }).
function table(ctx, name, dir = DIR) {
  const lines = readFileSync(join(ctx.root, dir, name), 'latin1').split('\r\n');
  const at = lines.findIndex((l) => l.startsWith('Frame\t'));
  const events = Object.fromEntries(lines.slice(0, at).filter((l) => l.startsWith('EVENT\t')).map((l) => l.split('\t')).map((p) => [p[1], Number(p[3])]));
  const fields = (l) => (l.endsWith('\t') ? l.slice(0, -1) : l).split('\t'); // 6D rows end in a tab
  const rows = lines.slice(at + 1).filter(Boolean).map((l) => fields(l).map(Number));
  return { header: lines[at].split('\t'), rows, events };
}

// The row of `rows` (time in column 1) nearest t, or null outside them by more than half a frame.
function nearestRow(rows, t) {
  let best = null;
  for (const r of rows) if (!best || Math.abs(r[1] - t) < Math.abs(best[1] - t)) best = r;
  const half = (rows[1][1] - rows[0][1]) / 2;
  return t < rows[0][1] - half || t > rows[rows.length - 1][1] + half ? null : best;
}

// A page with the fixtures served at hosted/; url: a link to open (the page's own context).
async function openPage(ctx, { url = ctx.baseUrl, context = null } = {}) {
  if (!context) {
    context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, serviceWorkers: 'block' });
    ctx.cleanup = () => context.close();
  }
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && page.problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  await page.route('**/hosted/**', (r) => {
    const name = decodeURIComponent(new URL(r.request().url()).pathname.split('/hosted/')[1]);
    try {
      r.fulfill({ status: 200, body: readFileSync(join(ctx.root, 'tests/data', name)), contentType: 'text/tab-separated-values' });
    } catch {
      r.fulfill({ status: 404, body: 'not found' });
    }
  });
  await page.goto(url);
  await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: 30_000 });
  return page;
}

// The legend's format: fewer decimals as the magnitude grows (3 below 100, 2 below 1000, else 1).
const shown = (v) => v.toFixed(Math.abs(v) >= 1000 ? 1 : Math.abs(v) >= 100 ? 2 : 3);

const seekTo = async (page, t) => {
  await page.evaluate((s) => window.viewer.seek(s), t);
  await page.waitForFunction((s) => Math.abs(window.viewer.state().time - s) < 1e-9, t);
};

// Mean and max |a - b| of column `col` over A's rows in [t0, t1], B at t - offset (nearest row);
// `offset` may be a function: B's time at A's time t.
function expectedDiff(a, b, col, offset, range = null) {
  const toB = typeof offset === 'function' ? offset : (t) => t - offset;
  let sum = 0;
  let max = 0;
  let n = 0;
  for (const r of a.rows) {
    if (range && (r[1] < range[0] || r[1] > range[1])) continue;
    const q = nearestRow(b.rows, toB(r[1]));
    if (!q) continue;
    const d = Math.abs(r[col] - q[col]);
    sum += d;
    max = Math.max(max, d);
    n++;
  }
  return { mean: sum / n, max, frames: n };
}

async function openPair(ctx, align = { event: 'Hit' }) {
  const page = await openPage(ctx);
  await page.evaluate((src) => window.viewer.load(src), hosted(A));
  const s = await page.evaluate(([src, how]) => window.viewer.compare(src, { align: how }), [hosted(B), align]);
  return { page, s };
}

test('compare: a trial aligned by an event draws its ghosts at the aligned time, and summary().comparison is its summary', async (ctx) => {
  const { page, s } = await openPair(ctx);
  const a3 = table(ctx, A[0]);
  const b3 = table(ctx, B[0]);
  const b6 = table(ctx, B[1]);
  // summary().comparison: the compared set's own files, kinds, frames, rates and items.
  assert.equal(s.files.length, 2, 'the open set');
  assert.ok(s.comparison, 'summary().comparison');
  assert.deepEqual(s.comparison.files.map((f) => [f.name, f.kind, f.frames, f.frequency]), [['reach_02.tsv', '3D', 150, 100], ['reach_02_6D.tsv', '6D', 150, 100]]);
  assert.deepEqual(s.comparison.files[0].items.map((it) => [it.name, it.tracked]), [['WandTip', 150], ['WandTail', 150], ['Ref', 150], ['Stray', 150]]);
  assert.deepEqual(s.comparison.files[1].items.map((it) => it.name), ['Wand', 'Base']);
  const c = await page.evaluate(() => window.viewer.comparison());
  const offset = a3.events.Hit - b3.events.Hit; // 0.80 - 1.19
  assert.ok(Math.abs(c.offset - offset) < 1e-9, `offset ${c.offset}, expected ${offset}`);
  assert.deepEqual(c.align, { event: 'Hit' });
  assert.deepEqual(c.unmatched, ['Stray']);
  // Seek to known times: each ghost is where the compared file is at time - offset.
  const bx = b6.header.indexOf('Wand X');
  const tip = b3.header.indexOf('WandTip X');
  for (const t of [0.25, 0.5, 0.93]) {
    await seekTo(page, t);
    const row6 = nearestRow(b6.rows, t - offset);
    const row3 = nearestRow(b3.rows, t - offset);
    assert.ok(Math.abs(row6[1] - (t - offset)) < 1e-6, 'the fixture has a row at the aligned time');
    near(await page.evaluate(() => window.viewer.screenPoint('cmp:f1.b0')), await projected(page, row6.slice(bx, bx + 3)), `t=${t}: ghost Wand`);
    near(await page.evaluate(() => window.viewer.screenPoint('cmp:m0')), await projected(page, row3.slice(tip, tip + 3)), `t=${t}: ghost WandTip`);
  }
  // Past the compared trial's end (1.49 s): at t = 1.19, t - offset = 1.58: no ghost.
  await seekTo(page, 1.19);
  assert.equal(await page.evaluate(() => window.viewer.screenPoint('cmp:f1.b0')), null, 'no ghost past the compared trial');
  assert.deepEqual(page.problems, []);
});

test('compare: pointing at a matched ghost offers its match\'s plot and a click shows it; an unmatched ghost says it is not in the open capture and a click does nothing', async (ctx) => {
  const { page } = await openPair(ctx);
  await seekTo(page, 0.5);
  const tipAt = async (id) => {
    const p = await page.evaluate((i) => window.viewer.screenPoint(i), id);
    assert.ok(p, `${id} is drawn`);
    await page.mouse.move(p.x, p.y);
    await page.waitForFunction(() => !document.querySelector('.scene-tip').hidden);
    return { p, text: await page.evaluate(() => document.querySelector('.scene-tip').textContent) };
  };
  const stray = await tipAt('cmp:m3');
  assert.match(stray.text, /Stray · reach_02 \(compared\)/, 'the tip names the compared trial');
  assert.match(stray.text, /not in the open capture/);
  const before = await page.evaluate(() => ({ plots: window.viewer.state().plots, visible: JSON.stringify(window.viewer.state().visible) }));
  await page.mouse.click(stray.p.x, stray.p.y);
  await page.waitForTimeout(300);
  const after = await page.evaluate(() => ({ plots: window.viewer.state().plots, visible: JSON.stringify(window.viewer.state().visible) }));
  assert.deepEqual(after, before, 'a click on an unmatched ghost changed the plots');
  // WandTip's ghost: its match's position plot, shown by a click when hidden.
  await page.evaluate(() => window.viewer.setVisible('WandTip', 'position', false));
  assert.equal((await page.evaluate(() => window.viewer.state().visible)).WandTip.position, false);
  const tip = await tipAt('cmp:m0');
  assert.match(tip.text, /WandTip · reach_02 \(compared\)/);
  assert.match(tip.text, /click to plot/);
  await page.mouse.click(tip.p.x, tip.p.y);
  await page.waitForFunction(() => window.viewer.state().visible.WandTip.position === true);
  assert.deepEqual(page.problems, []);
});

test('compare: Copy link keeps the comparison: a new page compares the same trial, aligned by the same event, then by the offset typed', async (ctx) => {
  const { page, s } = await openPair(ctx);
  const c = await page.evaluate(() => window.viewer.comparison());
  const link = await page.evaluate(() => window.viewer.link());
  const q = new URLSearchParams(link.split('#')[1]);
  assert.deepEqual(q.getAll('cmp').map((u) => u.split('/').pop()), B);
  assert.equal(q.get('align'), 'event:Hit');
  const again = await openPage(ctx, { url: link, context: page.context() });
  await again.waitForFunction(() => window.viewer.comparison() !== null, null, { timeout: 30_000 });
  const c2 = await again.evaluate(() => window.viewer.comparison());
  assert.deepEqual([c2.name, c2.align, c2.offset, c2.unmatched], [c.name, c.align, c.offset, c.unmatched]);
  assert.deepEqual((await again.evaluate(() => window.viewer.summary())).comparison.files.map((f) => f.name), s.comparison.files.map((f) => f.name));
  await seekTo(again, 0.5);
  await seekTo(page, 0.5);
  near(await again.evaluate(() => window.viewer.screenPoint('cmp:f1.b0')), await page.evaluate(() => window.viewer.screenPoint('cmp:f1.b0')), 'the ghost in the new page');
  // An offset typed in the bar: the link carries it instead of the event.
  await page.fill('.compare-offset', '0.1');
  await page.waitForFunction(() => window.viewer.comparison().offset === 0.1);
  const link2 = await page.evaluate(() => window.viewer.link());
  assert.equal(new URLSearchParams(link2.split('#')[1]).get('cmpoff'), '0.1');
  const third = await openPage(ctx, { url: link2, context: page.context() });
  await third.waitForFunction(() => window.viewer.comparison()?.offset === 0.1, null, { timeout: 30_000 });
  // Closed: the link compares nothing.
  await page.click('.compare-close');
  await page.waitForFunction(() => window.viewer.comparison() === null);
  assert.equal(new URLSearchParams((await page.evaluate(() => window.viewer.link())).split('#')[1]).has('cmp'), false);
  for (const p of [page, again, third]) assert.deepEqual(p.problems, []);
});

test('compare: a link that compared a local file names it and asks for it', async (ctx) => {
  const page = await openPage(ctx);
  await page.setInputFiles('#compare-input', join(ctx.root, DIR, B[0]));
  await page.waitForFunction(() => window.viewer.comparison() !== null, null, { timeout: 30_000 });
  const link = await page.evaluate(() => window.viewer.link());
  assert.equal(new URLSearchParams(link.split('#')[1]).get('cmpfile'), B[0]);
  const again = await openPage(ctx, { url: link, context: page.context() });
  await again.waitForFunction(() => !document.querySelector('#notice').hidden, null, { timeout: 30_000 });
  assert.match((await again.textContent('#notice')).replace(/\s+/g, ' '), /This link compared reach_02\.tsv Drop that file with Shift held/);
  assert.equal(await again.evaluate(() => window.viewer.comparison()), null);
  for (const p of [page, again]) assert.deepEqual(p.problems, []);
});

test('compare: a compared measurement\'s force plates get ghost arrows, at the compared time and the open capture\'s scale', async (ctx) => {
  const page = await openPage(ctx);
  const files = ['walk_01.tsv', 'walk_01_f_1.tsv'].map((f) => join(ctx.root, 'tests/data/measurement', f));
  const before = await page.evaluate(() => JSON.stringify(window.viewer.summary()));
  await page.setInputFiles('#file-input', files);
  await page.waitForFunction((b) => document.body.dataset.state === 'ready' && JSON.stringify(window.viewer.summary()) !== b, before, { timeout: 30_000 });
  await page.setInputFiles('#compare-input', files);
  await page.waitForFunction(() => window.viewer.comparison() !== null, null, { timeout: 30_000 });
  const plate = await page.evaluate(() => window.viewer.summary().files.findIndex((f) => /force/i.test(f.kind)));
  assert.ok(plate > 0, 'the force file is in the set');
  const id = `f${plate}.p0`;
  // A time with load on the plate: the ghost's arrow is where the open one's is (offset 0).
  const loaded = await page.evaluate((i) => {
    for (let t = 0.2; t < 3; t += 0.05) {
      window.viewer.seek(t);
      if (window.viewer.screenPoint(i)) return t;
    }
    return null;
  }, id);
  assert.ok(loaded !== null, 'no time with load on the plate');
  await seekTo(page, loaded + 0.1);
  near(await page.evaluate((i) => window.viewer.screenPoint(`cmp:${i}`), id), await page.evaluate((i) => window.viewer.screenPoint(i), id), 'the ghost arrow at offset 0');
  // Offset 0.1 s: the ghost's centre of pressure is where the open capture's is 0.1 s before.
  await page.fill('.compare-offset', '0.1');
  await page.waitForFunction(() => window.viewer.comparison().offset === 0.1);
  await seekTo(page, loaded + 0.1);
  const ghost = await page.evaluate((i) => window.viewer.screenPoint(`cmp:${i}`), id);
  await seekTo(page, loaded);
  near(ghost, await page.evaluate((i) => window.viewer.screenPoint(i), id), 'the ghost arrow at offset 0.1');
  assert.deepEqual(page.problems, []);
});

test('compare: matching plots get the compared series dashed, named by the compared trial, shifted by the alignment; the offset typed moves them and their header values at once', async (ctx) => {
  const { page } = await openPair(ctx);
  const b6 = table(ctx, B[1]);
  const a6 = table(ctx, A[1]);
  const offset = a6.events.Hit - b6.events.Hit;
  await page.waitForFunction(() => window.viewer.plotSeries()['f1.b0:position']);
  const series = await page.evaluate(() => window.viewer.plotSeries()['f1.b0:position']);
  assert.deepEqual(series.map((x) => x.label), ['X', 'Y', 'Z', 'X · reach_02', 'Y · reach_02', 'Z · reach_02']);
  assert.deepEqual(series.map((x) => !!x.dash), [false, false, false, true, true, true]);
  // The legend: the compared series after a tag with the compared trial's name.
  const tags = await page.$$eval('.plot-card[data-group="f1.b0:position"] .legend-compared', (ps) => ps.map((p) => [p.querySelector('.legend-trial').textContent, p.querySelectorAll('.legend-item').length]));
  assert.deepEqual(tags, [['reach_02', 3]]);
  // The legend's compared values at the playhead: the compared file at time - offset.
  const legend = async () => page.evaluate(() => [...document.querySelectorAll('.plot-card[data-group="f1.b0:position"] .legend-item')].map((b) => [b.querySelector('.legend-label').textContent, b.querySelector('.legend-value').textContent]));
  const bx = b6.header.indexOf('Wand X');
  await seekTo(page, 0.5);
  let row = nearestRow(b6.rows, 0.5 - offset);
  const want = (r) => [['X', shown(r[bx])], ['Y', shown(r[bx + 1])], ['Z', shown(r[bx + 2])]];
  assert.deepEqual((await legend()).slice(3), want(row));
  // The bar is the legend: the open trial solid, the compared one dashed.
  assert.equal(await page.isVisible('.compare-bar'), true);
  assert.deepEqual(await page.$$eval('.compare-legend > *', (es) => es.map((e) => e.className + ':' + e.textContent)), ['compare-sample solid:', 'compare-own:reach_01', 'compare-label:vs', 'compare-sample dashed:', 'compare-name:reach_02']);
  // The offset typed in the bar: the dashed series, their header values and the ghost follow
  // (compared time = t - 0.1), the playhead staying where it is.
  await page.fill('.compare-offset', '0.1');
  await page.waitForFunction(() => window.viewer.comparison().offset === 0.1);
  row = nearestRow(b6.rows, 0.4);
  assert.deepEqual((await legend()).slice(3), want(row), 'the header values at the new offset');
  near(await page.evaluate(() => window.viewer.screenPoint('cmp:f1.b0')), await projected(page, row.slice(bx, bx + 3)), 'ghost Wand at offset 0.1');
  // Screenshot for a look: ghosts beside the trial, dashed lines in the plots.
  await page.evaluate(() => window.viewer.setCompareOffset(0)); // half a cycle apart from the trial, to be seen
  await page.evaluate(() => window.viewer.seek(0.6));
  await page.waitForTimeout(0); // a turn of the event loop, no timing: the screenshot waits for a frame itself
  await page.screenshot({ path: join(ctx.artifacts, 'compare.png') });
  // Close: no ghost, no dashed series; a new open clears a comparison too.
  await page.click('.compare-close');
  await page.waitForFunction(() => window.viewer.summary().comparison === null);
  assert.equal(await page.evaluate(() => window.viewer.screenPoint('cmp:f1.b0')), null);
  assert.deepEqual((await page.evaluate(() => window.viewer.plotSeries()['f1.b0:position'])).map((x) => x.label), ['X', 'Y', 'Z']);
  await page.evaluate((src) => window.viewer.compare(src), hosted([B[1]]));
  assert.ok(Math.abs((await page.evaluate(() => window.viewer.comparison().offset)) - 0) < 1e-9, "align 'start': both start at 0 s");
  await page.evaluate((src) => window.viewer.load(src), hosted([A[1]]));
  assert.equal(await page.evaluate(() => window.viewer.summary().comparison), null, 'a new open closes the comparison');
  assert.equal(await page.isVisible('.compare-bar'), false);
  assert.deepEqual(page.problems, []);
});

test('compare: Info gives the mean and max |difference| of each matched series, as the two files say', async (ctx) => {
  const { page } = await openPair(ctx);
  const a3 = table(ctx, A[0]);
  const b3 = table(ctx, B[0]);
  const a6 = table(ctx, A[1]);
  const b6 = table(ctx, B[1]);
  const offset = a6.events.Hit - b6.events.Hit;
  const check = async (range) => {
    const diffs = await page.evaluate(() => window.viewer.comparison().differences);
    const find = (item, quantity, series) => diffs.find((d) => d.item === item && d.quantity === quantity && d.series === series);
    const cases = [
      ['Wand', 'position', 'X', a6, b6, a6.header.indexOf('Wand X')],
      ['Wand', 'position', 'Z', a6, b6, a6.header.indexOf('Wand X') + 2],
      ['Wand', 'angles', 'Yaw', a6, b6, a6.header.indexOf('Wand X') + 5],
      ['WandTail', 'position', 'Y', a3, b3, a3.header.indexOf('WandTail Y')],
    ];
    for (const [item, q, s, a, b, col] of cases) {
      const got = find(item, q, s);
      const want = expectedDiff(a, b, col, offset, range);
      assert.ok(got, `${item} ${q} ${s}: no difference row`);
      assert.equal(got.frames, want.frames, `${item} ${q} ${s}: frames`);
      assert.ok(Math.abs(got.mean - want.mean) < 1e-6 && Math.abs(got.max - want.max) < 1e-6, `${item} ${q} ${s}: ${got.mean}, ${got.max}; expected ${want.mean}, ${want.max}`);
    }
    assert.equal(diffs.some((d) => d.item.startsWith('Stray')), false, 'an unmatched marker has no difference');
    return diffs;
  };
  const all = await check(null);
  // A's frames whose aligned time (t + 0.39 s) is inside B (0-1.49 s, half a frame more): 0-1.10 s.
  assert.equal(all.find((d) => d.item === 'Wand' && d.series === 'X').frames, 111);
  await page.evaluate(() => window.viewer.setRange(0.3, 0.9));
  await page.waitForFunction(() => window.viewer.state().range?.[0] === 0.3);
  await check([0.3, 0.9]);
  // The Info section says it in text.
  await page.click('#tab-info');
  await page.waitForSelector('[data-section="compare"]');
  const text = await page.textContent('[data-section="compare"]');
  assert.match(text, /reach_02\.tsv, reach_02_6D\.tsv/);
  assert.match(text, /Event “Hit”/);
  assert.match(text, /Stray/);
  const want = expectedDiff(a6, b6, a6.header.indexOf('Wand X'), offset, [0.3, 0.9]);
  await page.waitForFunction(() => document.querySelector('[data-section="compare"]').textContent.includes('range 0.300'));
  const row = await page.evaluate(() => [...document.querySelectorAll('[data-section="compare"] .info-compare tr')].map((tr) => [...tr.children].map((td) => td.textContent)).find((r) => r[0] === 'Wand' && r[1] === 'Position X'));
  assert.deepEqual(row, ['Wand', 'Position X', `${want.mean.toFixed(2)} mm`, `${want.max.toFixed(2)} mm`, String(want.frames)]);
  await page.evaluate(() => document.querySelector('[data-section="compare"]').scrollIntoView());
  await page.screenshot({ path: join(ctx.artifacts, 'compare-info.png') });
  assert.deepEqual(page.problems, []);
});

test('compare: a cycle normalised between two events puts both trials in phase from Start to Hit', async (ctx) => {
  const { page } = await openPair(ctx, { events: ['Start', 'Hit'] });
  const a6 = table(ctx, A[1]);
  const b6 = table(ctx, B[1]);
  // B's time at A's time t: Start at Start, Hit at Hit, linear between (and beyond).
  const [a1, a2, b1, b2] = [a6.events.Start, a6.events.Hit, b6.events.Start, b6.events.Hit];
  const toB = (t) => b1 + ((t - a1) * (b2 - b1)) / (a2 - a1);
  const c = await page.evaluate(() => window.viewer.comparison());
  assert.ok(Math.abs(c.scale - (b2 - b1) / (a2 - a1)) < 1e-9 && Math.abs(c.offset - (a1 - b1)) < 1e-9, `scale ${c.scale}, offset ${c.offset}`);
  const bx = b6.header.indexOf('Wand X');
  for (const [t, pct] of [[0.2, 0], [0.5, 50], [0.8, 100]]) {
    await seekTo(page, t);
    const row = nearestRow(b6.rows, toB(t));
    assert.ok(Math.abs(row[1] - toB(t)) < 1e-6);
    near(await page.evaluate(() => window.viewer.screenPoint('cmp:f1.b0')), await projected(page, row.slice(bx, bx + 3)), `t=${t}: ghost Wand in the cycle`);
    assert.equal(await page.textContent('.compare-cycle'), `${pct} %`);
  }
  assert.equal(await page.inputValue('.compare-align'), 'cycle:Start\u0000Hit');
  const diffs = await page.evaluate(() => window.viewer.comparison().differences);
  const x = diffs.find((d) => d.item === 'Wand' && d.quantity === 'position' && d.series === 'X');
  const want = expectedDiff(a6, b6, bx, toB);
  assert.equal(x.frames, want.frames);
  assert.ok(Math.abs(x.mean - want.mean) < 1e-6 && Math.abs(x.max - want.max) < 1e-6, `${x.mean}, ${x.max}; expected ${want.mean}, ${want.max}`);
  // In phase, only the width (4 %) and the 5 mm differ: less than aligned by Hit alone.
  const byHit = expectedDiff(a6, b6, bx, a2 - b2);
  assert.ok(want.mean < byHit.mean, `normalised ${want.mean} against ${byHit.mean} by Hit`);
  await page.screenshot({ path: join(ctx.artifacts, 'compare-cycle.png') });
  assert.deepEqual(page.problems, []);
});

test('compare: a file dropped with Shift held is compared, not opened', async (ctx) => {
  const page = await openPage(ctx);
  await page.evaluate((src) => window.viewer.load(src), hosted([A[1]]));
  const b64 = readFileSync(join(ctx.root, DIR, B[1])).toString('base64');
  const dt = await page.evaluateHandle((data) => {
    const d = new DataTransfer();
    d.items.add(new File([Uint8Array.from(atob(data), (ch) => ch.charCodeAt(0))], 'reach_02_6D.tsv', { type: 'text/tab-separated-values' }));
    return d;
  }, b64);
  await page.dispatchEvent('body', 'dragenter', { dataTransfer: dt });
  await page.dispatchEvent('body', 'drop', { dataTransfer: dt, shiftKey: true });
  await page.waitForFunction(() => window.viewer.summary().comparison !== null, null, { timeout: 30_000 });
  const s = await page.evaluate(() => window.viewer.summary());
  assert.equal(s.files[0].name, 'reach_01_6D.tsv', 'the open capture stays');
  assert.equal(s.comparison.name, 'reach_02_6D.tsv');
  // Bad input to compare: the message names the file, the comparison before stays.
  const err = await page.evaluate(() => window.viewer.compare('hosted/compare/nope.tsv').then(() => 'resolved', (e) => e.message));
  assert.notEqual(err, 'resolved');
  assert.match(await page.textContent('#notice'), /Could not compare “nope\.tsv”/);
  assert.equal((await page.evaluate(() => window.viewer.summary())).comparison.name, 'reach_02_6D.tsv');
  const noEvent = await page.evaluate(() => window.viewer.compare('hosted/compare/reach_02_6D.tsv', { align: { event: 'Nope' } }).then(() => 'resolved', (e) => e.message));
  assert.match(noEvent, /no event “Nope” in the open capture/);
  assert.deepEqual(page.problems, []);
});

// Two frames drawn (the 3D view renders on the next animation frame).
const drawn = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));

// The page's pixels ([r, g, b]) in a square `half` px each way round point p.
async function pixels(page, p, half = 8) {
  const png = (await page.screenshot({ clip: { x: p.x - half, y: p.y - half, width: 2 * half, height: 2 * half } })).toString('base64');
  return page.evaluate(async (data) => {
    const img = new Image();
    img.src = `data:image/png;base64,${data}`;
    await img.decode();
    const c = Object.assign(document.createElement('canvas'), { width: img.width, height: img.height });
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const out = [];
    for (let i = 0; i < d.length; i += 4) out.push([d[i], d[i + 1], d[i + 2]]);
    return out;
  }, png);
}
const median = (px) => [0, 1, 2].map((k) => px.map((q) => q[k]).sort((a, b) => a - b)[px.length >> 1]);
// Mean ink of pixels against the pixels `under` (one colour, or one per pixel): the largest
// channel's |difference|, 0-255.
const ink = (px, under) => px.reduce((s, q, i) => s + Math.max(...q.map((v, k) => Math.abs(v - (Array.isArray(under[0]) ? under[i] : under)[k]))), 0) / px.length;

test('compare: the compared trial\'s body is drawn lighter than the open trial\'s (a faint fill in a dashed outline), in both themes', async (ctx) => {
  const { page } = await openPair(ctx);
  for (const theme of ['dark', 'light']) {
    await page.evaluate((t) => window.viewer.setTheme(t), theme);
    if (!(await page.evaluate(() => window.viewer.comparison()))) await page.evaluate((src) => window.viewer.compare(src, { align: { event: 'Hit' } }), hosted(B));
    await page.evaluate(() => window.viewer.setCompareOffset(0)); // the ghost Wand half a cycle away from the open one
    await seekTo(page, 0.6);
    await drawn(page);
    const ghostAt = await page.evaluate(() => window.viewer.screenPoint('cmp:f1.b0'));
    const mainAt = await page.evaluate(() => window.viewer.screenPoint('f1.b0'));
    assert.ok(ghostAt && mainAt && Math.hypot(ghostAt.x - mainAt.x, ghostAt.y - mainAt.y) > 60, `${theme}: the two Wands overlap on screen`);
    const ghost = await pixels(page, ghostAt);
    const main = await pixels(page, mainAt);
    // The view where the ghost was, with no ghost: the ghost's ink is against it, pixel by pixel
    // (the open Wand's trail passes there), the open Wand's against its background colour.
    await page.evaluate(() => window.viewer.closeComparison());
    await drawn(page);
    const under = await pixels(page, ghostAt);
    const [g, m] = [ink(ghost, under), ink(main, median(under))];
    console.log(`      ${theme}: ink of the ghost Wand ${g.toFixed(1)}, of the open Wand ${m.toFixed(1)} (0-255)`);
    assert.ok(g > 3, `${theme}: the ghost is not drawn (${g})`);
    assert.ok(g < 0.5 * m, `${theme}: the ghost (${g.toFixed(1)}) is not lighter than the open trial's body (${m.toFixed(1)})`);
  }
  assert.deepEqual(page.problems, []);
});

test('compare: with Names on, the compared trial\'s bodies are named in the view ("Wand · reach_02", dashed), as text; Names off hides them', async (ctx) => {
  const { page } = await openPair(ctx);
  await page.evaluate(() => window.viewer.setCompareOffset(0)); // the ghost Wand apart from the open one
  await seekTo(page, 0.6);
  await page.setChecked('#labels', true);
  await drawn(page);
  const names = () =>
    page.evaluate(() =>
      [...document.querySelectorAll('.scene-label.body')].filter((l) => getComputedStyle(l).display !== 'none').map((l) => {
        const r = l.getBoundingClientRect();
        return { text: l.textContent, ghost: l.classList.contains('ghost'), children: l.children.length, border: getComputedStyle(l).borderTopStyle, x: r.left + r.width / 2, bottom: r.bottom };
      }),
    );
  const on = await names();
  const ghost = on.filter((n) => n.ghost);
  const sorted = (list) => list.map((n) => [n.text, n.children, n.border]).sort();
  assert.deepEqual(sorted(ghost), [['Base · reach_02', 0, 'dashed'], ['Wand · reach_02', 0, 'dashed']], `the ghosts' names: ${JSON.stringify(on)}`);
  assert.deepEqual(sorted(on.filter((n) => !n.ghost)), [['Base', 0, 'solid'], ['Wand', 0, 'solid']], "the open trial's names");
  // Over its own body: the name's foot above the ghost Wand's screen point, centred on it.
  const at = await page.evaluate(() => window.viewer.screenPoint('cmp:f1.b0'));
  const wand = ghost.find((n) => n.text.startsWith('Wand'));
  assert.ok(Math.abs(wand.x - at.x) < 4 && wand.bottom <= at.y, `the ghost Wand's name at ${wand.x},${wand.bottom}, its body at ${at.x},${at.y}`);
  await page.screenshot({ path: join(ctx.artifacts, 'compare-ghost-names-1280x720.png') });
  await page.evaluate(() => window.viewer.setTheme('light'));
  await drawn(page);
  await page.screenshot({ path: join(ctx.artifacts, 'compare-ghost-names-light-1280x720.png') });
  await page.setChecked('#labels', false);
  await drawn(page);
  assert.deepEqual(await names(), [], 'Names off: no body named');
  assert.deepEqual(page.problems, []);
});

// --- what a set opens with plotted, and the plots' headers --------------------------------------

const DRONE = ['drone_01.tsv', 'drone_01_6D.tsv'];
const DRONE_DIR = 'tests/data/viewer';
const cardIds = (page) => page.$$eval('.plot-card', (cs) => cs.map((c) => c.dataset.group));

test('opening a set: a drone\'s 3D and 6D files plot the body first and its five markers, Channels ticks them, and CSV writes both files', async (ctx) => {
  const page = await openPage(ctx);
  await page.evaluate((src) => window.viewer.load(src), hosted(DRONE, 'viewer'));
  const { visible } = await page.evaluate(() => window.viewer.state());
  assert.deepEqual(visible.Drone, { position: true, angles: true, residual: true }, 'the body is plotted');
  for (let k = 1; k <= 5; k++) assert.deepEqual(visible[`Drone - ${k}`], { position: true }, `marker ${k} is plotted`);
  assert.deepEqual((await cardIds(page)).slice(0, 4), ['f1.b0:position', 'f1.b0:angles', 'f1.b0:residual', 'm0:position'], 'the body\'s plots first');
  assert.equal(await page.isVisible('.plot-more'), false, 'every item is plotted: no count');
  await page.click('#tab-channels');
  assert.equal(await page.isChecked('.channel-item[data-item-id="f1.b0"] .channel-name input'), true, 'the body is ticked');
  // The CSV export, as it opens: one CSV per file, the body's and the markers' (tidy: a row per
  // frame and item), their values the files' own.
  const downloads = [];
  page.on('download', (d) => downloads.push(d));
  await page.evaluate(() => window.viewer.exportAs('csv'));
  for (let n = 0; n < 100 && downloads.length < 2; n++) await page.waitForTimeout(100);
  assert.deepEqual(downloads.map((d) => d.suggestedFilename()).sort(), ['drone_01.csv', 'drone_01_6D.csv']);
  const csv = async (name) => readFileSync(await downloads.find((d) => d.suggestedFilename() === name).path(), 'utf8').trim().split(/\r?\n/).map((l) => l.split(','));
  const [bodyHead, ...bodyRows] = await csv('drone_01_6D.csv');
  const [markerHead, ...markerRows] = await csv('drone_01.csv');
  const six = table(ctx, DRONE[1], DRONE_DIR);
  const three = table(ctx, DRONE[0], DRONE_DIR);
  assert.deepEqual(bodyHead.slice(0, 6), ['frame', 'time', 'body', 'x', 'y', 'z']);
  assert.equal(bodyRows.filter((r) => r[2] === 'Drone').length, six.rows.length);
  assert.deepEqual(bodyRows[10].slice(3, 6).map(Number), six.rows[10].slice(2, 5), 'frame 11 of the body');
  assert.deepEqual(markerHead.slice(0, 6), ['frame', 'time', 'marker', 'x', 'y', 'z']);
  assert.deepEqual([...new Set(markerRows.map((r) => r[2]))], ['Drone - 1', 'Drone - 2', 'Drone - 3', 'Drone - 4', 'Drone - 5']);
  const m5 = markerRows.find((r) => r[0] === '11' && r[2] === 'Drone - 5');
  const col = three.header.indexOf('Drone - 5 X');
  assert.deepEqual(m5.slice(3, 6).map(Number), three.rows[10].slice(col, col + 3), 'frame 11 of marker 5');
  assert.deepEqual(page.problems, []);
});

test('opening a set: a file of 53 markers plots the first 8 and the plots say "8 of 53 items plotted"', async (ctx) => {
  const page = await openPage(ctx);
  await page.evaluate((src) => window.viewer.load(src), hosted(['qtm-3d-2016-dynamic.tsv'], 'samples'));
  assert.equal((await cardIds(page)).length, 8);
  assert.equal(await page.textContent('.plot-more'), '8 of 53 items plotted: tick the others in the Channels tab.');
  assert.equal(await page.isVisible('.plot-more'), true);
  await page.evaluate(() => window.viewer.setVisible('L_TTC', 'position', true));
  assert.equal(await page.textContent('.plot-more'), '9 of 53 items plotted: tick the others in the Channels tab.');
  await page.click('#tab-channels');
  await page.click('.channel-tools button:has-text("None")');
  await page.click('#tab-plots');
  assert.equal(await page.isVisible('.plot-more'), false, 'nothing plotted: the empty message alone');
  assert.equal(await page.isVisible('.plot-empty'), true);
  assert.deepEqual(page.problems, []);
});

test('series header: a plot shown after viewer.seek while the Plots tab is hidden shows its values at the playhead, not "—"', async (ctx) => {
  const page = await openPage(ctx);
  await page.evaluate((src) => window.viewer.load(src), hosted(DRONE, 'viewer'));
  await page.click('#tab-channels');
  await page.evaluate(() => window.viewer.setVisible('Drone - 5', 'position', false));
  await seekTo(page, 0.25);
  await page.evaluate(() => window.viewer.setVisible('Drone - 5', 'position', true));
  const three = table(ctx, DRONE[0], DRONE_DIR);
  const col = three.header.indexOf('Drone - 5 X');
  const row = nearestRow(three.rows, 0.25);
  const want = row.slice(col, col + 3).map(shown);
  const values = () => page.$$eval('.plot-card[data-group="m4:position"] .legend-value', (vs) => vs.map((v) => v.textContent));
  assert.deepEqual(await values(), want, 'while the Plots tab is hidden');
  await page.click('#tab-plots');
  await page.waitForSelector('.plot-card[data-group="m4:position"] canvas');
  assert.deepEqual(await values(), want, 'once it is shown');
  assert.deepEqual(page.problems, []);
});
