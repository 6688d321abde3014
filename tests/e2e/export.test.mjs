// Export: CSV against the native CLI, the wide CSV against the file's own columns, PNG pictures
// with legends, video at capture time (read back with mediabunny in Node: duration, frame count,
// size; one frame decoded in the page), the view behind the dialog while it encodes, Stop. And what
// an export is of: a range typed in the transport (the range a drag sets), derived series added
// with the Add form, which stays open for the next.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ALL_FORMATS, BufferSource, EncodedPacketSink, Input } from 'mediabunny';
import { usePngDecoder } from './png.mjs';
import { fields } from './csv.mjs';

export const tests = [];
// timeout: ms, for a test that needs more than the runner's default (software video encoding).
const test = (name, fn, timeout) => tests.push({ name, fn, timeout });
const VIDEO_TEST_MS = 300_000;
const PICTURES_TEST_MS = 180_000; // five pictures decoded and scanned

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
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && page.problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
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

// How many pixels of each '#rrggbb' colour the PNG's top `rows` rows hold, decoded by the browser.
const colourCounts = (page, bytes, hexes, rows) =>
  page.evaluate(
    async ([b64, hexes, rows]) => {
      const blob = new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' });
      const bmp = await createImageBitmap(blob);
      const c = new OffscreenCanvas(bmp.width, bmp.height);
      const g = c.getContext('2d');
      g.drawImage(bmp, 0, 0);
      const d = g.getImageData(0, 0, c.width, Math.min(rows, c.height)).data;
      const want = hexes.map((h) => Number.parseInt(h.trim().slice(1), 16));
      const counts = want.map(() => 0);
      for (let i = 0; i < d.length; i += 4) {
        const n = want.indexOf((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
        if (n >= 0) counts[n]++;
      }
      return counts;
    },
    [bytes.toString('base64'), hexes, rows],
  );

// The video dialog from the Export menu, with these choices.
async function videoDialog(page, { size, fps, format }) {
  await page.click('#export-button');
  await page.click('[data-export="webm"]');
  await page.waitForSelector('#video-dialog[open] select[name=format] option', { state: 'attached' });
  await page.selectOption('#video-dialog select[name=size]', size);
  await page.selectOption('#video-dialog select[name=fps]', String(fps));
  await page.waitForFunction((f) => [...document.querySelectorAll('#video-dialog select[name=format] option')].some((o) => o.value === f), format);
  await page.selectOption('#video-dialog select[name=format]', format);
}

// Duration, size, frame count and codec of a video file, read with mediabunny; and its packets.
async function readVideo(bytes) {
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = await input.getPrimaryVideoTrack();
  const packets = [];
  for await (const p of new EncodedPacketSink(track).packets()) packets.push(p);
  return {
    duration: await input.computeDuration(),
    width: track.displayWidth,
    height: track.displayHeight,
    codec: track.codec,
    config: await track.getDecoderConfig(),
    packets,
  };
}

// Frame `n` of the video decoded in the page by WebCodecs, as PNG bytes.
async function decodeFrame(page, video, n) {
  const { config, packets } = video;
  const desc = config.description ? Buffer.from(config.description instanceof ArrayBuffer ? new Uint8Array(config.description) : new Uint8Array(config.description.buffer, config.description.byteOffset, config.description.byteLength)).toString('base64') : null;
  const sent = packets.slice(0, n + 1).map((p) => ({ data: Buffer.from(p.data).toString('base64'), key: p.type === 'key', t: Math.round(p.timestamp * 1e6) }));
  const url = await page.evaluate(
    async ({ codec, codedWidth, codedHeight, desc, sent }) => {
      const bytes = (b64) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const frames = [];
      const dec = new VideoDecoder({ output: (f) => frames.push(f), error: (e) => frames.push(e) });
      dec.configure({ codec, codedWidth, codedHeight, ...(desc ? { description: bytes(desc) } : {}) });
      for (const p of sent) dec.decode(new EncodedVideoChunk({ type: p.key ? 'key' : 'delta', timestamp: p.t, data: bytes(p.data) }));
      await dec.flush();
      const last = frames[frames.length - 1];
      if (!(last instanceof VideoFrame)) throw new Error(String(last));
      const c = document.createElement('canvas');
      c.width = last.displayWidth;
      c.height = last.displayHeight;
      c.getContext('2d').drawImage(last, 0, 0);
      frames.forEach((f) => f.close?.());
      return c.toDataURL('image/png');
    },
    { codec: config.codec, codedWidth: config.codedWidth, codedHeight: config.codedHeight, desc, sent },
  );
  return Buffer.from(url.split(',')[1], 'base64');
}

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

  // Esc closes the menu with the focus anywhere (here: nowhere, after a click elsewhere left it).
  await page.click('#export-button');
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press('Escape');
  assert.equal(await page.locator('#export-menu').isVisible(), false, 'Esc closes the Export menu');
  assert.equal(await page.locator('#export-button').getAttribute('aria-expanded'), 'false');
  assert.deepEqual(page.problems, []);
});

const DEMO = 'public/demo/gimbal-aircraft_6D.tsv';

// A TSV's column header and data rows as the file writes them.
function tsvRows(ctx, file) {
  const lines = readFileSync(join(ctx.root, file), 'latin1').split(/\r?\n/);
  const at = lines.findIndex((l) => l.startsWith('Frame\t'));
  return { header: lines[at].split('\t'), rows: lines.slice(at + 1).filter(Boolean).map((l) => l.split('\t')) };
}

test('export: a range typed in the transport is the range a drag sets: loop, statistics, link and the wide CSV follow', async (ctx) => {
  const { page, dir } = await open(ctx);
  await page.click('.range-btn');
  await page.waitForSelector('.range-form:not([hidden])');
  // Filled with the whole capture; a reversed range cannot be set, and the form says why.
  assert.deepEqual(await page.$$eval('.range-form input', (e) => e.map((i) => i.value)), ['0.000', '15.997']);
  await page.fill('.range-form input >> nth=0', '4');
  await page.fill('.range-form input >> nth=1', '2');
  assert.equal(await page.isDisabled('.range-form button[type=submit]'), true);
  assert.equal(await page.textContent('.range-note'), 'The end must be after the start.');
  await page.fill('.range-form input >> nth=0', '1.5');
  await page.fill('.range-form input >> nth=1', '4');
  assert.equal(await page.textContent('.range-note'), '751 frames: 451–1201');
  await page.screenshot({ path: join(ctx.artifacts, 'export-range-typed-1280x720.png') });
  await page.press('.range-form input >> nth=1', 'Enter');
  await page.waitForSelector('.range-form', { state: 'hidden' });
  const s = await page.evaluate(() => window.viewer.state());
  assert.deepEqual(s.range, [1.5, 4]);
  assert.equal(s.loop, true, 'a typed range turns the loop on, as a drag does');
  assert.equal(s.time, 1.5, 'the playhead moves into the range');
  assert.equal(await page.getAttribute('.range-btn', 'aria-label'), 'Range 1.500–4.000 s');
  assert.equal(await page.evaluate(() => document.querySelector('.range-btn').classList.contains('on')), true);
  assert.equal(await page.isVisible('#timeline-range'), true);
  await page.waitForFunction(() => /[#&]range=1\.5,4(&|$)/.test(location.hash), null, { timeout: 5000 });
  await page.click('#tab-info');
  await page.waitForFunction(() => document.querySelector('[data-testid=info-stats] h3')?.textContent === 'Statistics (1.500 – 4.000 s)', null, { timeout: 10_000 });
  const st = await page.evaluate(() => window.viewer.stats('aircraft', 'position'));
  assert.deepEqual(st.range, [1.5, 4]);

  // The wide CSV of the range: a row per frame 451..1201, each value the file's own.
  assert.deepEqual(await page.$$eval('#export-menu [data-export^=csv]', (b) => b.map((x) => x.textContent)), ['CSV · range, visible channels', 'CSV · wide, a row per frame']);
  const wide = await exportFile(page, dir, 'csv-wide');
  assert.equal(wide.name, 'gimbal-aircraft_6D_1.50-4.00s_wide.csv');
  const lines = wide.bytes.toString('utf8').trim().split('\n').map(fields);
  const head = lines[0];
  assert.deepEqual(head.slice(0, 5), ['time', 'frame', 'gimbal x (mm)', 'gimbal y (mm)', 'gimbal z (mm)']);
  assert.ok(head.includes('aircraft Roll (deg)') && head.includes('aircraft rot8'), head.join(','));
  assert.equal(lines.length - 1, 751);
  const file = tsvRows(ctx, DEMO);
  const col = (name) => file.header.indexOf(name);
  const want = { 'gimbal x (mm)': col('gimbal X'), 'aircraft z (mm)': col('aircraft X') + 2, 'aircraft Roll (deg)': col('aircraft X') + 3, 'aircraft residual (mm)': col('aircraft X') + 6, 'aircraft rot8': col('aircraft X') + 15 };
  let compared = 0;
  for (const r of lines.slice(1)) {
    const row = file.rows[Number(r[1]) - 1];
    assert.equal(Number(r[0]), Number(row[1]));
    for (const [name, k] of Object.entries(want)) {
      const v = r[head.indexOf(name)];
      if (v === '') assert.equal(Number(row[k]), 0, `${name}, frame ${r[1]}: empty, the file has ${row[k]}`);
      else assert.ok(Math.abs(Number(v) - Number(row[k])) < 1e-9, `${name}, frame ${r[1]}: ${v} vs ${row[k]}`);
      compared++;
    }
  }
  console.log(`      ${compared} wide cells equal to the file's own columns`);

  // Whole capture clears it, and the loop is as it was.
  await page.click('.range-btn');
  await page.click('.range-form button:text-is("Whole capture")');
  const s2 = await page.evaluate(() => window.viewer.state());
  assert.equal(s2.range, null);
  assert.equal(s2.loop, false);
  // A range set by a drag fills the form; Escape closes it.
  await page.evaluate(() => window.viewer.setRange(2, 3));
  await page.click('.range-btn');
  assert.deepEqual(await page.$$eval('.range-form input', (e) => e.map((i) => i.value)), ['2.000', '3.000']);
  await page.keyboard.press('Escape');
  assert.equal(await page.isHidden('.range-form'), true);
  assert.deepEqual(page.problems, []);
});

test('export: the Add form stays open after Add, its kind and fields kept, for the next item; a CSV of the derived series alone', async (ctx) => {
  const { page, dir } = await open(ctx);
  await page.click('#tab-channels');
  await page.click('.derive-summary');
  await page.selectOption('.derive-form select >> nth=0', 'speed');
  const shown = page.locator('.derive-field:not([hidden])');
  await shown.nth(1).locator('select').selectOption({ label: 'gimbal' });
  await shown.nth(2).locator('input').fill('10');
  await page.click('.derive-actions button[type=submit]');
  await page.waitForSelector('.derive-added:not([hidden])', { timeout: 20_000 });
  assert.equal(await page.getAttribute('#tab-channels', 'aria-selected'), 'true', 'the Add switched away from the form');
  assert.equal(await page.evaluate(() => document.querySelector('.derive-add').open), true);
  assert.equal(await page.textContent('.derive-added span'), 'Added gimbal speed, low-pass 10 Hz.');
  // Kind and fields as they were; the same SPEC again is not offered; another item is.
  assert.equal(await page.inputValue('.derive-form select >> nth=0'), 'speed');
  assert.equal(await shown.nth(2).locator('input').inputValue(), '10');
  assert.equal(await page.isDisabled('.derive-actions button[type=submit]'), true);
  assert.equal(await page.textContent('.derive-spec'), 'speed:gimbal:10 is plotted already.');
  await page.screenshot({ path: join(ctx.artifacts, 'export-add-form-kept-1280x720.png') });
  await shown.nth(1).locator('select').selectOption({ label: 'aircraft' });
  assert.equal(await page.isHidden('.derive-added'), true);
  assert.equal(await page.textContent('.derive-spec'), 'speed:aircraft:10');
  await page.click('.derive-actions button[type=submit]');
  await page.waitForFunction(() => window.viewer.state().derived.length === 2, null, { timeout: 20_000 });
  assert.deepEqual((await page.evaluate(() => window.viewer.state())).derived, ['speed:gimbal:10', 'speed:aircraft:10']);
  assert.equal(await page.getAttribute('#tab-channels', 'aria-selected'), 'true');
  // Show plot brings the Plots tab forward with the card.
  await page.waitForSelector('.derive-added:not([hidden])');
  await page.click('.derive-added button');
  assert.equal(await page.getAttribute('#tab-plots', 'aria-selected'), 'true');
  await page.waitForSelector('.plot-card[data-group="derived:speed:aircraft:10"]', { state: 'visible' });

  // With no body shown, the CSV holds the time and the two speeds alone, in both layouts.
  await page.click('#tab-channels');
  await page.click('#panel-channels .channel-tools button:text-is("None")');
  const tidy = (await exportFile(page, dir, 'csv')).bytes.toString('utf8').trim().split('\n').map(fields);
  assert.deepEqual(tidy[0], ['frame', 'time', 'speed:gimbal:10', 'speed:aircraft:10']);
  const wide = (await exportFile(page, dir, 'csv-wide')).bytes.toString('utf8').trim().split('\n').map(fields);
  assert.deepEqual(wide[0], ['time', 'frame', 'speed:gimbal:10 (mm/s)', 'speed:aircraft:10 (mm/s)']);
  for (const rows of [tidy, wide]) {
    assert.equal(rows.length, 1 + 4800);
    assert.ok(rows.every((r) => r.length === 4), 'a row with more columns than the time and the speeds');
  }
  assert.deepEqual(page.problems, []);
});

test('export: PNG of the plots (with legends) and of the 3D view (2x) are real pictures', async (ctx) => {
  const { page, dir } = await open(ctx);
  const plots = await exportFile(page, dir, 'plots-png');
  const ps = pngSize(plots.bytes);
  const cardWidth = await page.evaluate(() => Math.round(document.querySelector('.plot-card').getBoundingClientRect().width));
  assert.ok(Math.abs(ps.width - cardWidth) <= 1, `plots PNG is ${ps.width} wide, the plots ${cardWidth}`);
  assert.ok(ps.height > 300);
  assert.ok((await colours(page, plots.bytes)) > 20, 'the plots PNG is (nearly) one colour');
  // The legend: each series colour of the first plot, exactly, in the band above its plot.
  const want = await page.evaluate(() => [...document.querySelectorAll('.plot-card')[0].querySelectorAll('.legend-item')].map((b) => b.style.getPropertyValue('--c')));
  assert.ok(want.length >= 2, `the first plot has ${want.length} series`);
  const found = await colourCounts(page, plots.bytes, want, 60);
  want.forEach((c, n) => assert.ok(found[n] >= 50, `legend colour ${c}: ${found[n]} pixels in the heading band`));
  const two = await exportFile(page, dir, 'plots-png-2x');
  const found2 = await colourCounts(page, two.bytes, want, 120);
  want.forEach((c, n) => assert.ok(found2[n] >= 200, `2x legend colour ${c}: ${found2[n]} pixels`));
  writeFileSync(join(ctx.artifacts, 'export-plots.png'), plots.bytes);

  const scene = await exportFile(page, dir, 'scene-png-2x');
  const ss = pngSize(scene.bytes);
  const css = await page.evaluate(() => {
    const c = document.querySelector('.scene-canvas');
    return { w: c.clientWidth, h: c.clientHeight, cw: c.width };
  });
  assert.equal(ss.width, css.w * 2);
  assert.equal(ss.height, css.h * 2);
  // A one-colour canvas gives 1; the demo's scene 16 drawn without multisampling, as on
  // software WebGL here (scene/view.js), more with it (edge pixels blend).
  const sceneColours = await colours(page, scene.bytes);
  assert.ok(sceneColours > 8, `the 3D PNG is (nearly) one colour: ${sceneColours}`);
  assert.equal(await page.evaluate(() => document.querySelector('.scene-canvas').width), css.cw, 'the canvas did not go back to its size');
  const one = pngSize((await exportFile(page, dir, 'scene-png')).bytes);
  assert.equal(one.width, css.w);

  await page.click('#export-button');
  await page.screenshot({ path: join(ctx.artifacts, 'export-menu-1280x720.png') });
  assert.deepEqual(page.problems, []);
}, PICTURES_TEST_MS);

// One 2 s range at 25 fps exported as `format` at `size`: the file read back in Node.
async function videoOfRange(ctx, { format, size, expect }) {
  const { page, dir } = await open(ctx);
  await page.evaluate(() => window.viewer.setRange(1, 3));
  await videoDialog(page, { size, fps: 25, format: 'webm' });
  const offered = await page.evaluate(() => [...document.querySelectorAll('#video-dialog select[name=format] option')].map((o) => o.value));
  if (!offered.includes(format)) {
    assert.notEqual(format, 'webm', 'WebM/VP9 is not offered');
    console.log(`      ${format}: this Chromium does not encode it (${offered.join(', ')} offered); skipped`);
    return;
  }
  await page.selectOption('#video-dialog select[name=format]', format);
  const [w, h] = expect ?? (await page.evaluate(() => [2 * Math.floor(document.querySelector('.scene-canvas').clientWidth / 2), 2 * Math.floor(document.querySelector('.scene-canvas').clientHeight / 2)]));
  const t = performance.now();
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: VIDEO_TEST_MS - 30_000 }), page.click('#video-dialog .video-start')]);
  const path = join(dir, dl.suggestedFilename());
  await dl.saveAs(path);
  const seconds = (performance.now() - t) / 1000;
  assert.equal(dl.suggestedFilename(), `gimbal-aircraft_6D_1.00-3.00s.${format}`);
  const v = await readVideo(readFileSync(path));
  assert.ok(Math.abs(v.duration - 2) <= 1 / 25 + 1e-6, `${format}: the video is ${v.duration} s long`);
  assert.equal(v.packets.length, 50, `${format}: ${v.packets.length} frames`);
  assert.deepEqual([v.width, v.height], [w, h]);
  assert.equal(v.codec, format === 'webm' ? 'vp9' : 'avc');
  assert.equal(v.packets[0].type, 'key');
  // Frame 25 shows t = 2.000 s; decoded, it is a picture with the scene and the captions.
  const frame = await decodeFrame(page, v, 25);
  writeFileSync(join(ctx.artifacts, `export-video-frame25.${format}.png`), frame);
  assert.deepEqual(pngSize(frame), { width: w, height: h });
  assert.ok((await colours(page, frame)) > 20, `${format}: the decoded frame is (nearly) one colour`);
  console.log(`      ${format}: ${v.duration.toFixed(3)} s, ${v.packets.length} frames of ${w}x${h}, ${(readFileSync(path).length / 1e6).toFixed(2)} MB, encoded in ${seconds.toFixed(1)} s`);
  assert.match(await page.textContent('#video-dialog .video-status'), /Done/);
  await page.click('#video-dialog .video-cancel');
  assert.equal(await page.evaluate(() => document.querySelector('#video-dialog').open), false);
  assert.deepEqual((await page.evaluate(() => window.viewer.state())).range, [1, 3]);
  const sizes = await page.evaluate(() => {
    const c = document.querySelector('.scene-canvas');
    return [c.width, Math.round(c.clientWidth * Math.min(devicePixelRatio, 2))];
  });
  assert.equal(sizes[0], sizes[1], 'the 3D view did not get its size back');
  assert.deepEqual(page.problems, []);
}

test('export: video WebM/VP9 of a 2 s range at 25 fps is 2 s long, 50 frames of 1280x720', (ctx) => videoOfRange(ctx, { format: 'webm', size: '1280x720', expect: [1280, 720] }), VIDEO_TEST_MS);
test('export: video MP4/H.264 of a 2 s range at 25 fps, at the view size', (ctx) => videoOfRange(ctx, { format: 'mp4', size: 'view' }), VIDEO_TEST_MS);

test('export: Stop ends a video export with no download and the view as it was', async (ctx) => {
  const { page } = await open(ctx);
  await page.evaluate(() => window.viewer.seek(5));
  const before = await page.evaluate(() => window.viewer.state().time);
  await videoDialog(page, { size: '1920x1080', fps: 60, format: 'webm' });
  const downloads = [];
  page.on('download', (d) => downloads.push(d));
  await page.click('#video-dialog .video-start');
  await page.waitForFunction(() => /Frame [3-9]\d* of 960/.test(document.querySelector('#video-dialog .video-status').textContent), null, { timeout: 60_000 });
  await page.screenshot({ path: join(ctx.artifacts, 'export-video-dialog-1280x720.png') });
  await page.click('#video-dialog .video-cancel');
  await page.waitForFunction(() => /Stopped/.test(document.querySelector('#video-dialog .video-status').textContent), null, { timeout: 30_000 });
  await page.waitForTimeout(2000);
  assert.equal(downloads.length, 0, 'a stopped export downloaded a file');
  assert.equal(await page.evaluate(() => document.querySelector('#video-dialog').open), true);
  assert.equal(await page.evaluate(() => document.querySelector('#video-dialog progress').hidden), true);
  assert.equal(await page.evaluate(() => window.viewer.state().time), before, 'the playhead did not go back');
  assert.equal(await page.evaluate(() => document.querySelector('#video-dialog .video-start').disabled), false);
  assert.deepEqual(page.problems, []);
}, VIDEO_TEST_MS);

// Pixels of a page screenshot inside the 3D view but clear of the dialog and of what floats over
// the view (toolbar, scale badge, axes legend) that are far from the dark background: the scene's
// bodies, grid, names and captions, dimmed by the dialog's backdrop.
async function sceneBehindDialog(page) {
  const b64 = (await page.screenshot()).toString('base64');
  await usePngDecoder(page);
  return page.evaluate(async (b64) => {
    const rect = (sel) => document.querySelector(sel).getBoundingClientRect();
    const view = rect('.viewport');
    const dialog = rect('#video-dialog');
    const top = Math.ceil(rect('.view-tools').bottom) + 4;
    const bottom = Math.floor(Math.min(rect('.scale-badge').top, rect('.axes-legend').top)) - 4;
    const right = Math.floor(Math.min(view.right, dialog.left)) - 4;
    const d = await window.decodePng(b64);
    let bright = 0;
    for (let y = top; y < bottom; y++) {
      for (let x = Math.ceil(view.left); x < right; x++) {
        const i = 4 * (y * d.width + x);
        if (Math.max(d.data[i], d.data[i + 1], d.data[i + 2]) > 60) bright++;
      }
    }
    return { bright, area: (bottom - top) * (right - Math.ceil(view.left)) };
  }, b64);
}

test('export: while a video is encoded the 3D view behind the dialog shows the frame being encoded, not a blank view', async (ctx) => {
  const { page } = await open(ctx);
  // 8 s, 200 frames: the encoder must still be at work when the test has looked and clicks Stop.
  // With 2 s (50 frames) the wait for "Stopped" timed out in two full runs of two tests at a time
  // (an encode that ended first says "Done", and Stop is then Close); alone the click came at
  // frame 9 of 50.
  await page.evaluate(() => window.viewer.setRange(1, 9));
  await videoDialog(page, { size: '1280x720', fps: 25, format: 'webm' });
  await page.click('#video-dialog .video-start');
  await page.waitForFunction(() => /Frame ([3-9]|\d\d+) of 200/.test(document.querySelector('#video-dialog .video-status').textContent), null, { timeout: 60_000 });
  const shown = await page.evaluate(() => {
    const c = document.querySelector('.viewport > canvas.video-shown');
    return c && { width: c.width, height: c.height, visible: getComputedStyle(c).visibility === 'visible' && c.clientWidth > 0 };
  });
  const behind = await sceneBehindDialog(page);
  await page.screenshot({ path: join(ctx.artifacts, 'export-video-encoding-1280x720.png') });
  assert.ok(behind.bright > 300, `the view behind the dialog is blank: ${behind.bright} of ${behind.area} pixels are not background`);
  assert.deepEqual(shown, { width: 1280, height: 720, visible: true }, 'the frame being encoded is shown in the view');
  await page.click('#video-dialog .video-cancel');
  await page.waitForFunction(() => /Stopped/.test(document.querySelector('#video-dialog .video-status').textContent), null, { timeout: 30_000 });
  assert.equal(await page.locator('.video-shown').count(), 0, 'the view has its own canvas back');
  assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector('.scene-canvas')).visibility), 'visible');
  assert.deepEqual(page.problems, []);
}, VIDEO_TEST_MS);
