// C3D in the viewer (issue 29): a .c3d chosen in Open file opens as the measurement of its parts
// (markers, analog, force plates), with each part in Info under the name its TSV export would have;
// a broken C3D shows the C3D reader's sentence. Expected values are the readmes' and the
// generator's (tests/data/c3d), not the viewer's.
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

async function openPage(ctx, viewport = { width: 1280, height: 720 }) {
  const context = await ctx.browser.newContext({ viewport, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  await page.goto(ctx.baseUrl);
  await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: 30_000 });
  return page;
}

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
