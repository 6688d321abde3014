// Cycles (issue 27) in the viewer, on the real running trial with its two force plates: a force
// plot switched to % of cycle draws, Left and Right, what normaliseCycles gives in Node on the
// same file's arrays (to the bit) and both sides' colours on its canvas; the playhead in each
// side's cycle; the Info tab's cycle table, its row count and a value against the force file's
// own rows (split here); the tidy CSV of the curves and the table's CSV; the plots PNG of the %
// plot; the link's pct=; screenshots at 1280x720 and 390 wide, dark and light
// (tests/artifacts/cycles-*.png).
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { deriveSeries, normaliseCycles, openCaptures } from '../../web/lib/index.js';
import { afterOpen, frames2, until } from './open.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn, timeout: 240_000 });

const BASE = 'qtm-running-JDX_S999_run_0021';
const NAMES = [`${BASE}.tsv`, `${BASE}_f_1.tsv`, `${BASE}_f_2.tsv`];
const COLORS = { Left: '#ff6b6b', Right: '#4dabf7' }; // web/app/theme.js CYCLE_COLORS

async function exportFile(page, dir, what) {
  await page.click('#export-button');
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 30_000 }), page.click(`[data-export="${what}"]`)]);
  const path = join(dir, dl.suggestedFilename());
  await dl.saveAs(path);
  return { name: dl.suggestedFilename(), bytes: readFileSync(path) };
}

// A QTM force file's rows, split by hand: { time, col(name) }.
function forceRows(path) {
  const lines = readFileSync(path, 'latin1').split(/\r?\n/);
  const at = lines.findIndex((l) => l.startsWith('SAMPLE\t'));
  const header = lines[at].split('\t');
  const rows = lines.slice(at + 1).filter(Boolean).map((l) => l.split('\t'));
  return { time: rows.map((r) => Number(r[1])), col: (c) => rows.map((r) => Number(r[header.indexOf(c)])) };
}

// How many pixels of the canvas near each colour (within 40 in each channel, any alpha over 0).
const canvasColours = (page, selector, hexes) =>
  page.evaluate(
    ([sel, hexes]) => {
      const c = document.querySelector(sel);
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      const want = hexes.map((h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16)));
      const counts = want.map(() => 0);
      for (let i = 0; i < d.length; i += 4) {
        if (!d[i + 3]) continue;
        want.forEach((w, k) => {
          if (Math.abs(d[i] - w[0]) < 40 && Math.abs(d[i + 1] - w[1]) < 40 && Math.abs(d[i + 2] - w[2]) < 40) counts[k]++;
        });
      }
      return counts;
    },
    [selector, hexes],
  );

test('cycles: the running trial over % of cycle, Left and Right, its cycle table, CSVs, PNG and link', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, acceptDownloads: true, serviceWorkers: 'block' });
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-cycles-'));
  ctx.cleanup = async () => {
    await context.close();
    rmSync(dir, { recursive: true, force: true });
  };
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && problems.push(`console.error: ${m.text()}`));
  await page.goto(ctx.baseUrl, { waitUntil: 'domcontentloaded', timeout: 60_000 });
  await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 60_000 });
  const paths = NAMES.map((n) => join(ctx.root, 'tests/data/samples', n));
  await afterOpen(page, () => page.setInputFiles('#file-input', paths));
  // The plates' contacts are found after the open: cycles follow.
  await until(page, async () => (await window.viewer.cycles())?.cycles.length > 0, null, 'the cycles');

  // The loaded plate's force plot (the other reads its neighbour's vibration) to % of cycle, by its
  // card's toggle; the table has every plotted series' extremes.
  const group = await page.evaluate(async () => {
    const { cycles } = await window.viewer.cycles();
    const peak = (id) => Math.max(...cycles.flatMap((c) => c.series.filter((s) => s.group === id && s.label === 'Z').map((s) => s.max - s.min)));
    const ids = Object.keys(window.viewer.plotSeries()).filter((id) => id.endsWith(':force'));
    return ids.sort((a, b) => peak(b) - peak(a))[0];
  });
  assert.ok(group, `no force plot among ${await page.evaluate(() => Object.keys(window.viewer.plotSeries()).join(', '))}`);
  const card = `.plot-card[data-group="${group}"]`;
  await page.click(`${card} .cycle-toggle`);
  await page.waitForFunction((sel) => document.querySelector(`${sel} .cycle-area canvas`), card, { timeout: 30_000 });
  await frames2(page);
  assert.equal(await page.getAttribute(`${card} .cycle-toggle`, 'aria-pressed'), 'true');
  assert.equal(await page.evaluate((sel) => getComputedStyle(document.querySelector(`${sel} .uplot:not(.cycle-area .uplot)`)).display, card), 'none', 'the time plot still shows');

  const c = await page.evaluate(() => window.viewer.cycles());
  assert.equal(c.error, null);
  assert.deepEqual(c.percent, [group]);
  const drawn = c.drawn.find((d) => d.group === group);
  assert.equal(drawn.series, 'Z', 'a force plot over the cycle shows the vertical force first');
  assert.deepEqual(drawn.sides.map((s) => s.context), ['Left', 'Right']);
  for (const s of drawn.sides) assert.ok(s.cycles.length >= 10, `${s.context}: ${s.cycles.length} cycles`);
  const legend = await page.textContent(`${card} .cycle-legend`);
  for (const s of drawn.sides) assert.ok(legend.includes(`${s.context}${s.cycles.length} cycles`), `legend: ${legend}`);

  // The same curves from the file's own arrays in Node, through the same C++ (to the bit).
  const summary = await page.evaluate(() => window.viewer.summary());
  const fileName = summary.files[drawn.file].name;
  const set = await openCaptures(paths.map((p, i) => new File([readFileSync(p)], NAMES[i])));
  const capture = set.files.find((f) => f.name === fileName)?.capture;
  assert.ok(capture, `no ${fileName} in openCaptures' files`);
  const plate = capture.forcePlates[0];
  const fz = capture.channels[plate.force[2]].values;
  for (const s of drawn.sides) {
    const r = await normaliseCycles(fz, capture.time, s.cycles);
    assert.deepEqual(s.mean, [...r.mean], `${s.context}: the mean`);
    assert.deepEqual(s.sd, [...r.sd], `${s.context}: the SD`);
    assert.deepEqual(s.curves, r.curves.map((x) => [...x]), `${s.context}: the cycles`);
  }
  // Both sides drawn on the canvas in their colours.
  const counts = await canvasColours(page, `${card} .cycle-area canvas`, [COLORS.Left, COLORS.Right]);
  assert.ok(counts[0] > 500 && counts[1] > 500, `side colours on the canvas: ${counts}`);

  // The playhead inside a Left cycle: a line at its % of that cycle.
  const left = drawn.sides[0].cycles[2];
  const at = left.start + 0.25 * (left.end - left.start);
  await page.evaluate((t) => window.viewer.seek(t), at);
  await frames2(page);
  const heads = await page.evaluate((sel) => [...document.querySelectorAll(`${sel} .cycle-playhead`)].map((l) => ({ shown: l.style.display !== 'none', x: l.style.transform })), card);
  assert.equal(heads.length, 2);
  assert.ok(heads[0].shown, 'no playhead in the Left cycle');
  const x25 = await page.evaluate((sel) => {
    const over = document.querySelector(`${sel} .cycle-area .u-over`);
    return over.getBoundingClientRect().width * 0.25;
  }, card);
  const x = Number(/translateX\(([-\d.]+)px\)/.exec(heads[0].x)[1]);
  assert.ok(Math.abs(x - x25) < 1.5, `the Left playhead at ${x} px, 25 % is ${x25} px`);
  await page.screenshot({ path: join(ctx.artifacts, 'cycles-plot-1280.png') });
  await page.locator(card).screenshot({ path: join(ctx.artifacts, 'cycles-plot-card-1280.png') });

  // The cycle table in Info: a row per cycle; the vertical force's max from the file's rows.
  await page.click('#tab-info');
  await page.waitForFunction(() => document.querySelector('[data-testid="info-cycles"]')?.dataset.ready, null, { timeout: 30_000 });
  const rows = await page.locator('.cycle-timing tbody tr').count();
  assert.equal(await page.locator('.cycle-values tbody tr').count(), rows);
  assert.equal(rows, c.cycles.length);
  const key = await page.evaluate((g) => [...document.querySelectorAll('.cycle-table-series option')].find((o) => o.value === `${g}\u0000Z`)?.value, group);
  assert.ok(key, 'the table cannot show the vertical force');
  await page.selectOption('.cycle-table-series', key);
  const cellsOf = (sel) => page.evaluate((s) => [...document.querySelectorAll(`${s} tbody tr`)].map((tr) => [tr.dataset.context, ...[...tr.cells].map((td) => td.textContent)]), sel);
  const headOf = (sel) => page.evaluate((s) => [...document.querySelectorAll(`${s} thead th`)].map((th) => th.textContent), sel);
  const cells = await cellsOf('.cycle-values');
  const head = await headOf('.cycle-values');
  const timing = await cellsOf('.cycle-timing');
  const timingHead = await headOf('.cycle-timing');
  const maxCol = head.findIndex((h) => h.startsWith('Max ('));
  const rowsOf = forceRows(join(ctx.root, 'tests/data/samples', fileName));
  const z = rowsOf.col('Force_Z');
  const first = c.cycles.find((x) => x.context === 'Right');
  let max = -Infinity;
  for (let i = 0; i < rowsOf.time.length; i++) if (rowsOf.time[i] >= first.start && rowsOf.time[i] <= first.end && z[i] > max) max = z[i];
  const row = cells[c.cycles.indexOf(first)];
  assert.equal(row[0], 'Right');
  assert.equal(row[maxCol + 1], max.toFixed(2), `the table's max ${row[maxCol + 1]}, the file's ${max}`);
  assert.equal(timing[c.cycles.indexOf(first)][timingHead.indexOf('Cadence (steps/min)') + 1], (120 / (first.end - first.start)).toFixed(1));
  // Under each table, a row per side of its mean ± SD (sample SD): the durations of the C++'s
  // cycles, the Right maxima from the file's rows.
  const footOf = (sel) => page.evaluate((s) => [...document.querySelectorAll(`${s} tfoot tr`)].map((tr) => [tr.dataset.context, ...[...tr.cells].map((td) => td.textContent)]), sel);
  const meanSd = (v) => {
    const m = v.reduce((a, b) => a + b, 0) / v.length;
    return [m, Math.sqrt(v.reduce((a, b) => a + (b - m) ** 2, 0) / (v.length - 1))];
  };
  const timingFoot = await footOf('.cycle-timing');
  assert.deepEqual(timingFoot.map((r) => r[0]), ['Left', 'Right']);
  const rightCycles = c.cycles.filter((x) => x.context === 'Right');
  const [dm, ds] = meanSd(rightCycles.map((x) => x.end - x.start));
  const rightFoot = timingFoot[1];
  assert.equal(rightFoot[1], `Right mean \u00b1 SD (n = ${rightCycles.length})`);
  // The label spans # and Side: the columns after it are the header's from Start on.
  assert.equal(rightFoot[1 + timingHead.indexOf('Duration (s)') - 1], `${dm.toFixed(3)} \u00b1 ${ds.toFixed(3)}`);
  assert.equal(rightFoot[1 + timingHead.indexOf('Start (s)') - 1], '', 'a mean of start times is shown');
  const maxima = rightCycles.map((cy) => {
    let m = -Infinity;
    for (let i = 0; i < rowsOf.time.length; i++) if (rowsOf.time[i] >= cy.start && rowsOf.time[i] <= cy.end && z[i] > m) m = z[i];
    return m;
  });
  const [mm, ms] = meanSd(maxima);
  const valuesFoot = (await footOf('.cycle-values')).find((r) => r[0] === 'Right');
  assert.equal(valuesFoot[1 + maxCol - 1], `${mm.toFixed(2)} \u00b1 ${ms.toFixed(2)}`);
  // The vertical force at each event of the cycle: at the foot strike and off (force samples), the file's rows.
  const atHead = await headOf('.cycle-at-events');
  assert.deepEqual(atHead, ['#', 'Side', 'At foot strike', 'At opposite foot off', 'At opposite foot strike', 'At foot off']);
  const atRow = (await cellsOf('.cycle-at-events'))[c.cycles.indexOf(first)];
  for (const [col, t] of [['At foot strike', first.start], ['At foot off', first.middle]]) {
    const i = rowsOf.time.indexOf(t);
    assert.ok(i >= 0, `${col}: no row of the force file at ${t}`);
    assert.equal(atRow[atHead.indexOf(col) + 1], z[i].toFixed(2), `${col}: the table's ${atRow[atHead.indexOf(col) + 1]}, the file's ${z[i]}`);
  }
  // A footer's first mean sits right-aligned under its column's values, as every other does.
  const edges = await page.evaluate(() => {
    const t = document.querySelector('.cycle-at-events');
    const right = (e) => {
      const r = document.createRange();
      r.selectNodeContents(e);
      return r.getBoundingClientRect().right;
    };
    return [right(t.querySelector('tbody tr td:nth-child(3)')), right(t.querySelector('tfoot tr td span'))];
  });
  assert.ok(Math.abs(edges[0] - edges[1]) < 1.5, `the footer's first mean ends at ${edges[1]} px, its column's values at ${edges[0]} px`);
  // Every table of the section fits the panel at 1280 px: no sideways scrolling.
  const wide = await page.evaluate(() => [...document.querySelectorAll('.cycle-table-scroll')].filter((b) => b.scrollWidth > b.clientWidth + 1).length);
  assert.equal(wide, 0, 'a cycle table is wider than the Info panel');
  await page.evaluate(() => document.querySelector('[data-testid="info-cycles"]').scrollIntoView({ block: 'start' }));
  await page.screenshot({ path: join(ctx.artifacts, 'cycles-table-1280.png') });
  await page.evaluate(() => document.querySelector('.cycle-at-events').scrollIntoView({ block: 'end' }));
  await page.screenshot({ path: join(ctx.artifacts, 'cycles-at-events-1280.png') });

  // The CSVs: the curves as sixdof cycles writes them, the table a row per cycle and series.
  const curves = (await exportFile(page, dir, 'cycle-curves-csv')).bytes.toString('utf8').trim().split('\n');
  assert.equal(curves[0], 'trial,file,context,cycle,percent,series,value');
  const mine = curves.filter((l) => l.includes(`,${fileName},Left,`) && l.split(',')[5].endsWith(' Force Z'));
  assert.equal(mine.length, (drawn.sides[0].cycles.length + 2) * 101);
  const at50 = mine.find((l) => l.split(',')[3] === '3' && l.split(',')[4] === '50');
  assert.equal(Number(at50.split(',')[6]), drawn.sides[0].curves[2][50]);
  const meanRow = mine.find((l) => l.split(',')[3] === 'mean' && l.split(',')[4] === '0');
  assert.equal(Number(meanRow.split(',')[6]), drawn.sides[0].mean[0]);
  const table = (await exportFile(page, dir, 'cycles-csv')).bytes.toString('utf8').trim().split('\n');
  assert.ok(table[0].startsWith('trial,cycle,context,start,end,duration,stance_percent'));
  assert.ok(table[0].endsWith(',at_foot_strike,at_opposite_foot_off,at_opposite_foot_strike,at_foot_off'), table[0]);
  const perCycle = c.cycles[0].series.length;
  assert.equal(table.length - 1, c.cycles.length * perCycle);

  // The plots picture holds the % plot: both side colours, its heading.
  await page.click('#tab-plots');
  await frames2(page);
  const png = (await exportFile(page, dir, 'plots-png')).bytes;
  const pic = await page.evaluate(async ([b64, hexes]) => {
    const bmp = await createImageBitmap(new Blob([Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0))], { type: 'image/png' }));
    const cv = new OffscreenCanvas(bmp.width, bmp.height);
    const g = cv.getContext('2d');
    g.drawImage(bmp, 0, 0);
    const d = g.getImageData(0, 0, cv.width, cv.height).data;
    const want = hexes.map((h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16)));
    const n = want.map(() => 0);
    for (let i = 0; i < d.length; i += 4) want.forEach((w, k) => Math.abs(d[i] - w[0]) < 40 && Math.abs(d[i + 1] - w[1]) < 40 && Math.abs(d[i + 2] - w[2]) < 40 && n[k]++);
    return n;
  }, [png.toString('base64'), [COLORS.Left, COLORS.Right]]);
  assert.ok(pic[0] > 500 && pic[1] > 500, `side colours in the plots PNG: ${pic}`);

  // The link keeps the plot's % mode.
  const link = await page.evaluate(() => window.viewer.link());
  assert.ok(link.includes(`pct=${encodeURIComponent(group)}`), link);

  // A phone's width and the light theme: still drawn, nothing broken.
  await page.click('#theme-button');
  await frames2(page);
  await page.locator(card).scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(ctx.artifacts, 'cycles-plot-1280-light.png') });
  await page.locator(card).screenshot({ path: join(ctx.artifacts, 'cycles-plot-card-1280-light.png') });
  await page.click('#theme-button');
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(300);
  await frames2(page);
  await page.evaluate((sel) => document.querySelector(sel).scrollIntoView({ block: 'start' }), card);
  await page.screenshot({ path: join(ctx.artifacts, 'cycles-plot-390.png') });
  await page.locator(card).screenshot({ path: join(ctx.artifacts, 'cycles-plot-card-390.png') });
  const box = await page.locator(`${card} .cycle-area canvas`).boundingBox();
  assert.ok(box && box.width > 250 && box.width <= 390, `the % plot is ${box?.width} px wide on a phone`);
  await page.click('#tab-info');
  await page.evaluate(() => document.querySelector('[data-testid="info-cycles"]').scrollIntoView({ block: 'start' }));
  await page.screenshot({ path: join(ctx.artifacts, 'cycles-table-390.png') });

  // The same trial compared (Compare…): its own cycles as a dashed ensemble, equal to this one's.
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.click('#tab-plots');
  await page.setInputFiles('#compare-input', paths);
  await until(page, async () => (await window.viewer.cycles())?.drawn[0]?.compared?.sides.length > 0, null, 'the compared ensemble');
  const afterCmp = await page.evaluate(() => window.viewer.cycles());
  const withCmp = afterCmp.drawn.find((d) => d.group === group);
  assert.ok(withCmp?.compared, `no compared ensemble: ${JSON.stringify(afterCmp.drawn.map((d) => [d.group, d.series, !!d.compared, d.compared?.error]))} percent ${afterCmp.percent}`);
  assert.deepEqual(withCmp.compared.sides.map((s) => s.mean), withCmp.sides.map((s) => s.mean), 'the same trial compared: other means');
  assert.ok((await page.textContent(`${card} .cycle-legend`)).includes(`Left · ${withCmp.compared.name}`));
  await page.waitForFunction((sel) => document.querySelector(`${sel} .cycle-area canvas`), card);
  await frames2(page);
  await page.locator(card).screenshot({ path: join(ctx.artifacts, 'cycles-plot-card-compared-1280.png') });
  // Each side's name in its colour: the dark theme's own, not the light one's ink.
  const inks = await page.evaluate((sel) => [...document.querySelectorAll(`${sel} .cycle-side-name`)].map((e) => getComputedStyle(e).color), card);
  assert.deepEqual(inks, ['rgb(255, 107, 107)', 'rgb(77, 171, 247)', 'rgb(255, 107, 107)', 'rgb(77, 171, 247)']);
  await page.evaluate(() => window.viewer.closeComparison());
  await until(page, async () => { const d = (await window.viewer.cycles())?.drawn[0]; return d && !d.compared; }, null, 'the comparison closed');

  // A derived series over % of cycle: the heels' distance, as deriveSeries gives it in Node.
  const SPEC = 'distance:R_heel_B:L_heel_B';
  const before = new Set(await page.evaluate(() => Object.keys(window.viewer.plotSeries())));
  await page.evaluate((spec) => window.viewer.derive(spec), SPEC);
  await frames2(page);
  const derivedId = (await page.evaluate(() => Object.keys(window.viewer.plotSeries()))).find((id) => !before.has(id));
  assert.ok(derivedId, 'no plot of the derived series');
  await page.evaluate((id) => window.viewer.setCyclePlot(id, true), derivedId);
  await until(page, async (id) => (await window.viewer.cycles()).drawn.some((d) => d.group === id), derivedId, 'the derived series over % of cycle');
  const dd = (await page.evaluate(() => window.viewer.cycles())).drawn.find((d) => d.group === derivedId);
  const base = set.files.find((f) => f.name === summary.files[dd.file].name).capture;
  const heels = await deriveSeries(base, SPEC);
  for (const s of dd.sides) {
    const r = await normaliseCycles(heels.values[0], base.time, s.cycles);
    assert.deepEqual(s.mean, [...r.mean], `the derived series, ${s.context}: the mean`);
    assert.deepEqual(s.curves, r.curves.map((x) => [...x]), `the derived series, ${s.context}: the cycles`);
  }
  await page.evaluate((id) => window.viewer.setCyclePlot(id, false), derivedId);

  // The range snapped: to the first Right cycle (its strikes' own times), then the typed ends to the nearest events.
  await page.click('.range-btn');
  await page.selectOption('.range-cycle', String(first.index));
  assert.deepEqual(await page.evaluate(() => window.viewer.state().range), [first.start, first.end]);
  assert.match(await page.textContent('.range-note'), /^\d+ frames: /);
  await page.evaluate(() => document.querySelector('.range-cycle').blur());
  await page.fill('.range-fields input >> nth=0', String(first.start + 0.01));
  await page.fill('.range-fields input >> nth=1', String(first.middle - 0.01));
  await page.click('.range-to-events');
  assert.deepEqual(await page.evaluate(() => window.viewer.state().range), [first.start, first.middle]);
  await page.locator('.range-form').screenshot({ path: join(ctx.artifacts, 'cycles-range-snap-1280.png') });
  await page.click('.range-form button:text("Whole capture")');
  assert.equal(await page.evaluate(() => window.viewer.state().range), null);

  // Back to time: the time plot again.
  await page.click('#tab-plots');
  await page.click(`${card} .cycle-toggle`);
  await frames2(page);
  assert.equal(await page.evaluate((sel) => document.querySelector(`${sel} .cycle-view`).hidden, card), true);
  assert.deepEqual((await page.evaluate(() => window.viewer.cycles())).percent, []);
  assert.deepEqual(problems, []);
});
