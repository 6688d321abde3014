// Export: CSV against the native CLI, PNG pictures, WebM video.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const SAMPLE = 'tests/data/samples/qtm-3d-2016-dynamic.tsv';
const waitState = (page, s, timeout = 30_000) => page.waitForFunction((x) => document.body.dataset.state === x, s, { timeout });

async function open(ctx, { width = 1280, height = 720 } = {}) {
  const context = await ctx.browser.newContext({ viewport: { width, height }, acceptDownloads: true });
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-export-'));
  ctx.cleanup = async () => {
    await context.close();
    rmSync(dir, { recursive: true, force: true });
  };
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  await page.goto(ctx.baseUrl);
  await waitState(page, 'ready');
  return { page, dir };
}

async function exportFile(page, dir, what, timeout = 30_000) {
  await page.click('#export-button');
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout }), page.click(`[data-export="${what}"]`)]);
  const path = join(dir, dl.suggestedFilename());
  await dl.saveAs(path);
  return { path, name: dl.suggestedFilename(), bytes: readFileSync(path) };
}

// Splits one CSV line (fields may be quoted).
function fields(line) {
  const out = [];
  let cur = '';
  let q = false;
  for (let i = 0; i < line.length; i++) {
    const ch = line[i];
    if (q) {
      if (ch === '"' && line[i + 1] === '"') (cur += '"'), i++;
      else if (ch === '"') q = false;
      else cur += ch;
    } else if (ch === '"') q = true;
    else if (ch === ',') out.push(cur), (cur = '');
    else cur += ch;
  }
  out.push(cur);
  return out;
}

function pngSize(bytes) {
  assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'not a PNG');
  assert.equal(bytes.subarray(12, 16).toString('latin1'), 'IHDR');
  return { width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) };
}

// Distinct colours of a PNG, decoded by the browser.
const colours = (page, bytes) =>
  page.evaluate(async (b64) => {
    const blob = new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' });
    const bmp = await createImageBitmap(blob);
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const g = c.getContext('2d');
    g.drawImage(bmp, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const set = new Set();
    for (let i = 0; i < d.length && set.size < 1000; i += 4 * 7) set.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    return set.size;
  }, bytes.toString('base64'));

test('export: CSV of a whole 3D file equals `sixdof convert` value for value', async (ctx) => {
  const { page, dir } = await open(ctx);
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#open-button')]);
  await chooser.setFiles(join(ctx.root, SAMPLE));
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && window.viewer.summary()?.kind === '3D');
  await page.click('#tab-channels');
  await page.click('#panel-channels .channel-tools button:text-is("All")');
  const vis = Object.values((await page.evaluate(() => window.viewer.state())).visible);
  assert.ok(vis.every((v) => Object.values(v).every(Boolean)), 'not every channel is visible');
  const csv = await exportFile(page, dir, 'csv');
  assert.equal(csv.name, 'qtm-3d-2016-dynamic.csv');
  const ref = join(dir, 'cli.csv');
  execFileSync(join(ctx.root, 'build/native/sixdof'), ['convert', join(ctx.root, SAMPLE), '-o', ref]);
  const a = csv.bytes.toString('utf8').split('\n');
  const b = readFileSync(ref, 'utf8').split('\n');
  assert.equal(a[0], b[0], 'headers differ');
  assert.equal(a.length, b.length, 'row counts differ');
  let sameBytes = 0;
  for (let i = 1; i < a.length; i++) {
    if (a[i] === b[i]) {
      sameBytes++;
      continue;
    }
    const fa = fields(a[i]);
    const fb = fields(b[i]);
    assert.equal(fa.length, fb.length, `line ${i + 1}: field counts differ`);
    fa.forEach((x, k) => {
      if (k === 2 || x === fb[k]) return assert.equal(x, fb[k], `line ${i + 1}: names differ`);
      assert.ok(x !== '' && fb[k] !== '' && Object.is(Number(x), Number(fb[k])), `line ${i + 1}, field ${k + 1}: ${x} vs ${fb[k]}`);
    });
  }
  console.log(`      ${sameBytes} of ${a.length - 1} rows byte-identical to the CLI, the rest value-identical`);

  // A range and a hidden group: only those frames, only the visible items.
  await page.evaluate(() => {
    window.viewer.setRange(1, 2);
    for (const l of Object.keys(window.viewer.state().visible).slice(1)) window.viewer.setVisible(l, 'position', false);
  });
  const part = (await exportFile(page, dir, 'csv')).bytes.toString('utf8').trim().split('\n');
  const times = part.slice(1).map((l) => Number(fields(l)[1]));
  assert.ok(times.length > 10 && times.every((t) => t >= 1 && t <= 2), 'rows outside the range');
  assert.equal(new Set(part.slice(1).map((l) => fields(l)[2])).size, 1, 'hidden markers were exported');
  assert.deepEqual(page.problems, []);
});

test('export: PNG of the plots and of the 3D view (2x) are real pictures; WebM of the range', async (ctx) => {
  const { page, dir } = await open(ctx);
  const plots = await exportFile(page, dir, 'plots-png');
  const ps = pngSize(plots.bytes);
  const cardWidth = await page.evaluate(() => Math.round(document.querySelector('.plot-card').getBoundingClientRect().width));
  assert.ok(Math.abs(ps.width - cardWidth) <= 1, `plots PNG is ${ps.width} wide, the plots ${cardWidth}`);
  assert.ok(ps.height > 300);
  assert.ok((await colours(page, plots.bytes)) > 20, 'the plots PNG is (nearly) one colour');

  const scene = await exportFile(page, dir, 'scene-png-2x');
  const ss = pngSize(scene.bytes);
  const css = await page.evaluate(() => {
    const c = document.querySelector('.scene-canvas');
    return { w: c.clientWidth, h: c.clientHeight, cw: c.width };
  });
  assert.equal(ss.width, css.w * 2);
  assert.equal(ss.height, css.h * 2);
  assert.ok((await colours(page, scene.bytes)) > 20, 'the 3D PNG is (nearly) one colour');
  assert.equal(await page.evaluate(() => document.querySelector('.scene-canvas').width), css.cw, 'the canvas did not go back to its size');
  const one = pngSize((await exportFile(page, dir, 'scene-png')).bytes);
  assert.equal(one.width, css.w);

  // Video: half a second of range at 1x.
  await page.evaluate(() => window.viewer.setRange(2, 2.5));
  const canRecord = await page.evaluate(() => typeof MediaRecorder !== 'undefined' && ['video/webm;codecs=vp8', 'video/webm;codecs=vp9', 'video/webm'].some((t) => MediaRecorder.isTypeSupported(t)));
  if (!canRecord) {
    console.log('      WebM skipped: this Chromium has no WebM MediaRecorder');
  } else {
    // Either a download, or the page says it could not record (headless Chromium on software
    // WebGL sometimes delivers no frames to MediaRecorder): then skip with the reason.
    await page.click('#export-button');
    const got = await Promise.race([
      page.waitForEvent('download', { timeout: 60_000 }).then((dl) => ({ dl })),
      page.waitForFunction(() => /Export failed/.test(document.querySelector('#notice').textContent) && !document.querySelector('#notice').hidden, null, { timeout: 60_000 }).then(() => ({ failed: true })),
      page.click('[data-export="webm"]').then(() => new Promise(() => {})),
    ]);
    if (got.failed) {
      const why = await page.textContent('#notice');
      assert.match(why, /recorded no video|cannot encode/, why);
      console.log(`      WebM assertion skipped: ${why.replace(/\s+/g, ' ').trim()}`);
    } else {
      const path = join(dir, got.dl.suggestedFilename());
      await got.dl.saveAs(path);
      const bytes = readFileSync(path);
      assert.match(got.dl.suggestedFilename(), /\.webm$/);
      assert.ok(bytes.length > 1000, `the video is ${bytes.length} bytes`);
      assert.deepEqual([...bytes.subarray(0, 4)], [0x1a, 0x45, 0xdf, 0xa3], 'not a WebM (EBML) file');
      console.log(`      WebM: ${bytes.length} bytes`);
    }
    // setRange turned Loop on; the export gives it back as it was.
    assert.equal((await page.evaluate(() => window.viewer.state())).loop, true);
  }
  await page.click('#export-button');
  await page.screenshot({ path: join(ctx.artifacts, 'export-menu-1280x720.png') });
  assert.deepEqual(page.problems, []);
});
