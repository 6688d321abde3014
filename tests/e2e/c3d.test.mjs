// C3D in the viewer (issue 29): a .c3d chosen in Open file opens as the measurement of its parts
// (markers, analog, force plates), with each part in Info under the name its TSV export would have;
// a broken C3D shows the C3D reader's sentence; a C3D chosen with the TSVs of the same trial opens
// with them, Info saying where they differ; a hosted C3D's link (a derived series with it) reopens
// the same view, and its CSVs are `sixdof convert`'s. Expected values are the readmes', the
// generator's (tests/data/c3d) and the CLI's, not the viewer's.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fields } from './csv.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

// url: the page's address after ctx.baseUrl ('?url=hosted/...', '#...'); tests/data is served at
// hosted/. context: a context of an earlier openPage, for a second page in it.
async function openPage(ctx, viewport = { width: 1280, height: 720 }, { url = '', context = null } = {}) {
  if (!context) {
    context = await ctx.browser.newContext({ viewport, serviceWorkers: 'block', acceptDownloads: true });
    ctx.cleanup = () => context.close();
  }
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  await page.route('**/hosted/**', (r) => {
    const name = decodeURIComponent(new URL(r.request().url()).pathname.split('/hosted/')[1]);
    try {
      r.fulfill({ status: 200, body: readFileSync(join(ctx.root, 'tests/data', name)), contentType: 'application/octet-stream' });
    } catch {
      r.fulfill({ status: 404, body: 'not found' });
    }
  });
  await page.goto(ctx.baseUrl + url);
  await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: 30_000 });
  return page;
}

// path: one path, or several opened together.
async function choose(page, path) {
  await page.evaluate(() => (document.body.dataset.state = 'waiting'));
  await page.setInputFiles('#file-input', path);
  await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: 60_000 });
}

test('c3d: a C3D chosen in Open file opens its markers, analog and force plates as one measurement', async (ctx) => {
  const page = await openPage(ctx);
  await choose(page, join(ctx.root, 'tests/data/c3d/sample_02/pc_real.c3d'));
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'ready', await page.textContent('#notice'));
  const s = await page.evaluate(() => window.viewer.summary());
  // The readme: 36 markers, 16 analog channels at 200 Hz, frames 1 to 89 at 50 Hz; two plates.
  assert.deepEqual(s.files.map((f) => [f.name, f.kind, f.frequency, f.frames]), [
    ['pc_real.c3d', '3D', 50, 89],
    ['pc_real_a.c3d', 'analog', 200, 356],
    ['pc_real_f_1.c3d', 'force', 200, 356],
    ['pc_real_f_2.c3d', 'force', 200, 356],
  ]);
  assert.equal(s.files[0].items.length, 36);
  assert.match(await page.textContent('#file-meta'), /^4 files · 36 markers · /);
  await page.screenshot({ path: join(ctx.artifacts, 'c3d-sample02-1280x720.png') });
  await page.click('#tab-info');
  const rows = await page.$$eval('.info-files tbody tr', (trs) => trs.map((tr) => tr.cells[0].textContent));
  assert.deepEqual(rows.map((r) => r.replace(' (time base)', '')), ['pc_real.c3d', 'pc_real_a.c3d', 'pc_real_f_1.c3d', 'pc_real_f_2.c3d']);
  await page.screenshot({ path: join(ctx.artifacts, 'c3d-sample02-info-1280x720.png') });
  assert.deepEqual(page.problems, []);
});

test('c3d: sample_10 (a type-4 plate) at a phone size and in the light theme at 1920x1080; the drop overlay names .c3d', async (ctx) => {
  const page = await openPage(ctx, { width: 390, height: 844 });
  await choose(page, join(ctx.root, 'tests/data/c3d/sample_10/TYPE-4.C3D'));
  const s = await page.evaluate(() => window.viewer.summary());
  assert.deepEqual(s.files.map((f) => [f.name, f.kind, f.frames]), [['TYPE-4.C3D', '3D', 199], ['TYPE-4_a.C3D', 'analog', 3980], ['TYPE-4_f_1.C3D', 'force', 3980]]);
  await page.screenshot({ path: join(ctx.artifacts, 'c3d-type4-390x844.png') });
  await page.setViewportSize({ width: 1920, height: 1080 });
  await page.click('#theme-button');
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))); // drawn in the light theme
  await page.screenshot({ path: join(ctx.artifacts, 'c3d-type4-light-1920x1080.png') });
  assert.match(await page.textContent('#drop-overlay'), /Drop a QTM \.tsv export or a \.c3d file to open it/);
  assert.deepEqual(page.problems, []);
});

test('c3d: a broken C3D shows the C3D reader sentence with its byte, and the demo stays open', async (ctx) => {
  const page = await openPage(ctx);
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-c3d-e2e-'));
  try {
    const bytes = readFileSync(join(ctx.root, 'tests/data/c3d/generated/gen-intel-int.c3d'));
    bytes[512 + 3] = 90;
    const path = join(dir, 'broken.c3d');
    writeFileSync(path, bytes);
    await choose(page, path);
    const text = await page.evaluate(() => document.body.textContent);
    assert.match(text, /At byte 515: the processor type is 90; a C3D says 84 \(Intel\), 85 \(DEC\) or 86 \(MIPS\)\./);
    const s = await page.evaluate(() => window.viewer.summary());
    assert.equal(s.files?.[0]?.name ?? s.name, 'gimbal-aircraft_6D.tsv');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  assert.deepEqual(page.problems, []);
});

test('c3d: a C3D chosen with the TSVs of the same trial opens as one measurement, Info listing where they differ', async (ctx) => {
  const page = await openPage(ctx);
  const tsvs = ['walk_01.tsv', 'walk_01_a.tsv', 'walk_01_f_1.tsv', 'walk_01_f_2.tsv'];
  await choose(page, [join(ctx.root, 'tests/data/c3d/generated/walk_01.c3d'), ...tsvs.map((n) => join(ctx.root, 'tests/data/measurement', n))]);
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'ready', await page.textContent('#notice'));
  const s = await page.evaluate(() => window.viewer.summary());
  assert.deepEqual(s.files.map((f) => f.name), ['walk_01.c3d', 'walk_01_a.c3d', 'walk_01_f_1.c3d', 'walk_01_f_2.c3d', ...tsvs]);
  assert.equal(await page.isVisible('#notice'), false, 'a file was said not to belong to the measurement');
  await page.click('#tab-info');
  const section = page.locator('[data-section="c3d-tsv"]');
  assert.equal(await section.locator('h3').textContent(), 'C3D and TSV (2 of 4 differ)');
  const tables = await section.locator('table').evaluateAll((ts) => ts.map((t) => [t.dataset.pair, [...t.tBodies[0].rows].map((tr) => [...tr.cells].map((c) => c.textContent))]));
  const force = [['Moment unit', 'Nmm (read as N·m)', 'N·m'], ['Coordinates', 'lab', 'local']];
  assert.deepEqual(tables, [['walk_01_f_1.c3d', force], ['walk_01_f_2.c3d', force]]);
  assert.equal(await section.locator('.info-ok').textContent(), 'The same frames, rate, time span, events and units: walk_01.c3d and walk_01.tsv; walk_01_a.c3d and walk_01_a.tsv.');
  // Right after the Files section.
  assert.equal(await page.evaluate(() => document.querySelector('[data-section="files"]').nextElementSibling.dataset.section), 'c3d-tsv');
  await section.scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(ctx.artifacts, 'c3d-with-tsv-info-1280x720.png') });
  await page.setViewportSize({ width: 390, height: 844 });
  await page.click('#theme-button');
  await section.scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(ctx.artifacts, 'c3d-with-tsv-info-light-390x844.png') });
  await page.setViewportSize({ width: 1920, height: 1080 });
  await section.scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(ctx.artifacts, 'c3d-with-tsv-info-light-1920x1080.png') });
  await page.click('#theme-button');
  await page.setViewportSize({ width: 390, height: 844 });
  await section.scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(ctx.artifacts, 'c3d-with-tsv-info-390x844.png') });
  assert.deepEqual(page.problems, []);
});

// The CSVs an Export menu entry downloads (one per file of a measurement): { name: text }.
async function exportCsvs(page, dir, what, count) {
  const saved = {};
  const all = new Promise((done, fail) => {
    const timer = setTimeout(() => fail(new Error(`${Object.keys(saved).length} of ${count} downloads`)), 30_000);
    page.on('download', async (dl) => {
      const path = join(dir, dl.suggestedFilename());
      await dl.saveAs(path);
      saved[dl.suggestedFilename()] = readFileSync(path, 'utf8');
      if (Object.keys(saved).length === count) clearTimeout(timer), done();
    });
  });
  await page.click('#export-button');
  await page.click(`[data-export="${what}"]`);
  await all;
  return saved;
}

test("c3d: a hosted C3D's link reopens its view and derived series; its CSVs are `sixdof convert`'s, the derived column with them", async (ctx) => {
  const page = await openPage(ctx, undefined, { url: '?url=hosted/c3d/generated/walk_01.c3d' });
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'ready', await page.textContent('#notice'));
  const s = await page.evaluate(() => window.viewer.summary());
  assert.deepEqual(s.files.map((f) => f.name), ['walk_01.c3d', 'walk_01_a.c3d', 'walk_01_f_1.c3d', 'walk_01_f_2.c3d']);
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-c3d-e2e-'));
  try {
    // Every channel shown: one CSV per part, each the CLI's CSV of that part value for value.
    await page.click('#tab-channels');
    await page.click('#panel-channels .channel-tools button:text-is("All")');
    const csvs = await exportCsvs(page, dir, 'csv', 4);
    execFileSync(join(ctx.root, 'build/native/sixdof'), ['convert', join(ctx.root, 'tests/data/c3d/generated/walk_01.c3d'), '-o', join(dir, 'cli.csv')]);
    for (const suffix of ['', '_a', '_f_1', '_f_2']) {
      const a = csvs[`walk_01${suffix}.csv`].trim().split('\n');
      const b = readFileSync(join(dir, `cli${suffix}.csv`), 'utf8').trim().split('\n');
      assert.equal(a[0], b[0], `walk_01${suffix}.csv: the columns differ`);
      assert.equal(a.length, b.length, `walk_01${suffix}.csv: the row counts differ`);
      for (let i = 1; i < a.length; i++) {
        if (a[i] === b[i]) continue;
        const [fa, fb] = [fields(a[i]), fields(b[i])];
        fa.forEach((x, k) => assert.ok(x === fb[k] || (x !== '' && Object.is(Number(x), Number(fb[k]))), `walk_01${suffix}.csv line ${i + 1}, field ${k + 1}: ${x} vs ${fb[k]}`));
      }
    }
    assert.deepEqual(fields(csvs['walk_01_f_1.csv'].split('\n')[0]).slice(0, 3), ['frame', 'time', 'Force_X']);

    // A derived series of a marker, the time, one plate's values shown: the link carries them.
    await page.evaluate(() => window.viewer.derive('speed:LHeelBack:10'));
    await page.click('#tab-channels');
    await page.click('#panel-channels .channel-tools button:text-is("None")');
    assert.ok(await page.evaluate(() => window.viewer.setVisible('Force plate 1', 'force', true)));
    await page.evaluate(() => window.viewer.seek(0.5));
    await page.waitForFunction(() => /t=0\.5(&|$)/.test(window.viewer.link()) && /speed%3ALHeelBack%3A10|speed:LHeelBack:10/.test(window.viewer.link()));
    const state = await page.evaluate(() => window.viewer.state());
    const link = await page.evaluate(() => window.viewer.link());
    assert.deepEqual(new URLSearchParams(new URL(link).hash.slice(1)).getAll('src').map((u) => u.split('/').pop()), ['walk_01.c3d']);
    // The derived column in the 3D part's CSV, the plate's in its own.
    const shown = await exportCsvs(page, dir, 'csv', 2);
    assert.deepEqual(Object.keys(shown).sort(), ['walk_01.csv', 'walk_01_f_1.csv']);
    assert.deepEqual(fields(shown['walk_01.csv'].split('\n')[0]), ['frame', 'time', 'speed:LHeelBack:10']);
    assert.equal(shown['walk_01.csv'].trim().split('\n').length, 1 + 50);
    assert.deepEqual(fields(shown['walk_01_f_1.csv'].split('\n')[0]), ['frame', 'time', 'Force_X', 'Force_Y', 'Force_Z']);

    // The link alone, in a new page: the same files, time, derived series and shown groups.
    const page2 = await openPage(ctx, undefined, { url: new URL(link).hash, context: page.context() });
    assert.deepEqual(await page2.evaluate(() => window.viewer.summary()), s);
    await page2.waitForFunction(() => window.viewer.state().time === 0.5 && window.viewer.state().derived.length === 1, null, { timeout: 20_000 });
    const state2 = await page2.evaluate(() => window.viewer.state());
    assert.deepEqual(state2.derived, ['speed:LHeelBack:10']);
    assert.deepEqual(state2.visible, state.visible);
    await page2.screenshot({ path: join(ctx.artifacts, 'c3d-link-reopened-1280x720.png') });
    assert.deepEqual(page2.problems, []);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  assert.deepEqual(page.problems, []);
});
