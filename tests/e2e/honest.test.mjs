// The viewer says what it sees: warnings that change the picture (notice and Info badge), files
// that are not QTM TSV (the reader's sentence, the open capture stays), a cancelled open is not an
// error, a range loops, the hovered time on a plot, gaps (Info, timeline, G keys), a body never
// tracked plotted last. Expected values come from the files and tests/data/fixtures/expected.json.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterOpen, cancelOnProgress } from './open.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name: `honest: ${name}`, fn });

const DEMO = 'public/demo/gimbal-aircraft_6D.tsv';
const DATA = 'tests/data/viewer';

async function openPage(ctx, { width = 1280, height = 720 } = {}) {
  const context = await ctx.browser.newContext({ viewport: { width, height } });
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && page.problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  page.on('console', (m) => m.type() === 'error' && page.problems.push(`console.error: ${m.text()}`));
  ctx.cleanup = () => context.close();
  await page.goto(ctx.baseUrl);
  await waitState(page, 'ready');
  return page;
}

const waitState = (page, s, timeout = 30_000) => page.waitForFunction((x) => document.body.dataset.state === x, s, { timeout });
const state = (page) => page.evaluate(() => window.viewer.state());
const summary = (page) => page.evaluate(() => window.viewer.summary());
const notice = (page) =>
  page.evaluate(() => {
    const n = document.querySelector('#notice');
    return { shown: !n.hidden, kind: n.dataset.kind, text: n.textContent.replace(/\s+/g, ' ').replace('×', '').trim() };
  });

// Opens a file through the file input and waits until that open has ended (in `expected`).
const openFile = (page, file, expected = 'ready') => afterOpen(page, () => page.setInputFiles('#file-input', file), expected);

// Drops a file on the page as a user's drag and drop does (a drop event carrying a File).
async function dropFile(page, path, name) {
  const b64 = readFileSync(path).toString('base64');
  await page.evaluate(
    ({ b64, name }) => {
      const bytes = Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0));
      const dt = new DataTransfer();
      dt.items.add(new File([bytes], name));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    },
    { b64, name },
  );
}

async function shoot(page, ctx, name) {
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  await page.waitForTimeout(200);
  await page.screenshot({ path: join(ctx.artifacts, name) });
}

const noProblems = (page) => assert.deepEqual(page.problems, []);

test('a file whose time goes back shows a warning notice and a badge on Info, details in Info', async (ctx) => {
  const page = await openPage(ctx);
  assert.equal(await page.isVisible('#tab-info .tab-badge'), false, 'the demo reads cleanly: no badge');
  await openFile(page, join(ctx.root, DATA, '6d-time-backwards.tsv'));
  const n = await notice(page);
  assert.ok(n.shown, 'no notice');
  assert.equal(n.kind, 'warning');
  assert.match(n.text, /Time goes back/);
  // The reader's own sentence: frame 21 (file line 31) goes back to 0 s.
  assert.match(n.text, /Line 31, column 2: time goes back from 0\.19 s to 0 s/);
  assert.match(n.text, /Info tab/);
  assert.equal((await state(page)).error, '', 'a warning is not an error');
  assert.equal(await page.textContent('#tab-info .tab-badge'), '1');
  await shoot(page, ctx, 'honest-time-backwards-1280x720.png');
  await page.click('#tab-info');
  const warnings = await page.locator('.info-table.warnings').textContent();
  assert.match(warnings, /TIME_NOT_INCREASING/);
  // A truncated file: its warning shows in the notice too.
  await openFile(page, join(ctx.root, 'tests/data/malformed/truncated-last-row.tsv'));
  const t = await notice(page);
  assert.equal(t.kind, 'warning');
  assert.match(t.text, /Line 16: the file ends inside this row/);
  assert.equal(await page.isVisible('#tab-info .tab-badge'), true);
  // A clean file again: no badge, no notice.
  await openFile(page, join(ctx.root, DEMO));
  assert.equal(await page.isVisible('#tab-info .tab-badge'), false);
  assert.equal((await notice(page)).shown, false);
  noProblems(page);
});

test('a dropped PNG says it is a PNG image and what to do; the open capture stays; CSVs name their separator', async (ctx) => {
  const page = await openPage(ctx);
  const before = await summary(page);
  await dropFile(page, join(ctx.root, DATA, 'image.png'), 'photo.png');
  await waitState(page, 'error');
  let n = await notice(page);
  assert.match(n.text, /Could not open “photo\.png”/);
  assert.match(n.text, /this is a PNG image, not a QTM TSV export/);
  assert.match(n.text, /export the measurement as TSV/);
  assert.deepEqual(await summary(page), before, 'the open capture changed');
  assert.ok((await state(page)).error.includes('PNG image'));
  await shoot(page, ctx, 'honest-png-1280x720.png');
  await openFile(page, join(ctx.root, DATA, 'excel-comma.csv'), 'error');
  n = await notice(page);
  assert.match(n.text, /this looks like a comma-separated file; QTM TSV exports are tab-separated/);
  assert.match(n.text, /Text \(Tab delimited\)/);
  await openFile(page, join(ctx.root, DATA, 'excel-semicolon.csv'), 'error');
  assert.match((await notice(page)).text, /semicolon-separated/);
  // A binary file: the reader's sentence, then what to do.
  await openFile(page, join(ctx.root, 'tests/data/malformed/binary.bin'), 'error');
  assert.match((await notice(page)).text, /this is a binary file, not a QTM TSV text export\. Open a TSV or C3D file that QTM exports \(File > Export > To TSV, or To C3D\)\./);
  assert.deepEqual(await summary(page), before);
  noProblems(page);
});

test('cancelling an open leaves state().error empty', async (ctx) => {
  const page = await openPage(ctx);
  await openFile(page, join(ctx.root, DATA, 'image.png'), 'error');
  assert.notEqual((await state(page)).error, '');
  // A big open (the demo's rows repeated to ~60 MB, made in the page), cancelled from the progress bar.
  const cancelled = await cancelOnProgress(page);
  await page.evaluate(async () => {
    const text = await (await fetch('./demo/gimbal-aircraft_6D.tsv')).text();
    const lines = text.split('\r\n');
    const head = lines.slice(0, 12).join('\r\n');
    const rows = lines.slice(12).filter(Boolean).join('\r\n');
    const parts = [head];
    for (let size = 0; size < 60e6; size += rows.length) parts.push(rows);
    window.viewer.load(new File([parts.join('\r\n') + '\r\n'], 'big_6D.tsv')).catch(() => null);
  });
  const { onScreen, uncovered } = await cancelled();
  assert.deepEqual({ onScreen, uncovered }, { onScreen: true, uncovered: true }, 'the Cancel button could not be clicked');
  await waitState(page, 'ready');
  const s = await state(page);
  assert.equal(s.error, '');
  assert.match((await notice(page)).text, /cancelled/);
  noProblems(page);
});

test('a range dragged on a plot turns Loop on and playback loops over it', async (ctx) => {
  const page = await openPage(ctx);
  assert.equal((await state(page)).loop, false);
  const box = await page.locator('.plot-card .u-over').first().boundingBox();
  const y = box.y + box.height / 2;
  const drag = async () => {
    await page.mouse.move(box.x + box.width * 0.25, y);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.4, y, { steps: 5 });
    await page.mouse.move(box.x + box.width * 0.5, y, { steps: 5 });
    await page.mouse.up();
  };
  await drag();
  const s = await state(page);
  assert.ok(s.range && s.range[1] - s.range[0] > 3, `range ${JSON.stringify(s.range)}`);
  assert.equal(s.loop, true, 'the range did not turn Loop on');
  assert.equal(await page.getAttribute('#loop', 'aria-pressed'), 'true');
  const [a, b] = s.range;
  // Played from just before the range's end: it wraps to the range's start and goes on playing
  // (waited for on the playhead, not on a clock: a loaded machine draws few frames a second).
  await page.evaluate((t) => {
    window.viewer.seek(t);
    window.viewer.play();
  }, b - 0.2);
  // (The seek lands on the frame at or before b - 0.2, so wait for a time near the start.)
  await page.waitForFunction((t) => window.viewer.state().time < t, a + 1.5, { timeout: 15_000 });
  const wrapped = await state(page);
  await page.evaluate(() => window.viewer.pause());
  assert.equal(wrapped.playing, true, 'playback stopped at the range end');
  assert.ok(wrapped.time >= a && wrapped.time < a + 1.5, `did not wrap to the range start: ${wrapped.time} in [${a}, ${b}]`);
  // A double-click resets the range and gives the loop back as it was (off).
  await page.mouse.dblclick(box.x + box.width * 0.5, y);
  const reset = await state(page);
  assert.equal(reset.range, null);
  assert.equal(reset.loop, false);
  // Loop turned off over a new range: the range plays once and stops at its end.
  await drag();
  const again = await state(page);
  assert.equal(again.loop, true);
  const end = again.range[1];
  await page.click('#loop');
  await page.evaluate((t) => {
    window.viewer.seek(t);
    window.viewer.play();
  }, end - 0.2);
  await page.waitForFunction(() => !window.viewer.state().playing, null, { timeout: 15_000 });
  const once = await state(page);
  assert.ok(Math.abs(once.time - end) < 0.02, `stopped at ${once.time}, not ${end}`);
  // The user's own choice of Loop stays after the reset.
  await page.mouse.dblclick(box.x + box.width * 0.5, y);
  const after = await state(page);
  assert.equal(after.range, null);
  assert.equal(after.loop, false);
  noProblems(page);
});

test('pointing at a plot shows the time the header values belong to', async (ctx) => {
  const page = await openPage(ctx);
  const card = page.locator('.plot-card[data-group="b0:position"]');
  const box = await card.locator('.u-over').boundingBox();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2);
  await page.mouse.move(box.x + box.width * 0.52, box.y + box.height / 2, { steps: 3 });
  const label = card.locator('.plot-hover-time');
  await label.waitFor({ state: 'visible', timeout: 5000 });
  const text = await label.textContent();
  const m = /^(\d+\.\d{3}) s$/.exec(text);
  assert.ok(m, `label "${text}"`);
  const t = Number(m[1]);
  assert.ok(Math.abs(t - 0.52 * 15.99667) < 0.1, `hovered ${t}`);
  // The file's own row at that time: its X is what the header shows.
  const rows = readFileSync(join(ctx.root, DEMO), 'latin1').split('\r\n').slice(12).filter(Boolean).map((l) => l.split('\t'));
  const row = rows.find((r) => Math.abs(Number(r[1]) - t) < 5e-4);
  assert.ok(row, `no row at ${t} s`);
  const shown = Number(await card.locator('.legend-value').first().textContent());
  assert.ok(Math.abs(shown - Number(row[2])) <= 0.051, `header X ${shown}, file X at ${t} s ${row[2]}`);
  await shoot(page, ctx, 'honest-hover-time-1280x720.png');
  await page.mouse.move(box.x + box.width / 2, box.y - 60);
  await label.waitFor({ state: 'hidden', timeout: 5000 });
  noProblems(page);
});

// The runs of untracked frames in expected.json's list for one marker: [{ frame, frames }].
function runs(frames) {
  const out = [];
  for (const f of frames) {
    const last = out[out.length - 1];
    if (last && f === last.frame + last.frames) last.frames++;
    else out.push({ frame: f, frames: 1 });
  }
  return out;
}

test('gaps: listed in Info, marked on the timeline, G and Shift+G seek to gap starts', async (ctx) => {
  const expected = JSON.parse(readFileSync(join(ctx.root, 'tests/data/fixtures/expected.json'), 'utf8')).find((e) => e.file === '3d-gaps.tsv');
  const want = expected.markers.flatMap((mk) => runs(mk.untracked_frames).map((r) => ({ name: mk.name, ...r })));
  const page = await openPage(ctx);
  await openFile(page, join(ctx.root, 'tests/data/fixtures/3d-gaps.tsv'));
  // Info: one row per gap, with its frame, its length and its start time (frame / 100 Hz).
  await page.click('#tab-info');
  const got = await page.$$eval('.info-table.gaps tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  assert.deepEqual(
    got.map(([name, , frame, frames]) => ({ name, frame: Number(frame), frames: Number(frames) })),
    want,
  );
  for (const [, start, frame] of got) assert.equal(start, `${((Number(frame) - 1) / 100).toFixed(3)} s`);
  // Every marker is plotted: the timeline marks the gaps of all three, merged where they overlap.
  const marks = await page.locator('.timeline-gap').count();
  assert.equal(marks, 4);
  // G from the first frame: each gap start in turn; Shift+G goes back.
  const starts = [...new Set(want.map((g) => g.frame))].sort((a, b) => a - b);
  await page.locator('.viewport, #viewport').first().click({ position: { x: 5, y: 5 } }).catch(() => null);
  await page.evaluate(() => window.viewer.seek(0));
  const seen = [];
  for (let k = 0; k < starts.length + 1; k++) {
    await page.keyboard.press('g');
    seen.push((await state(page)).frame);
  }
  assert.deepEqual(seen, [...starts, starts[starts.length - 1]]);
  await page.keyboard.press('Shift+G');
  assert.equal((await state(page)).frame, starts[starts.length - 2]);
  await shoot(page, ctx, 'honest-gaps-1280x720.png');
  // Following one marker: its gaps only.
  await page.selectOption('#follow', { label: 'ASIS_R' });
  assert.equal(await page.locator('.timeline-gap').count(), 1);
  await page.evaluate(() => window.viewer.seek(0));
  await page.keyboard.press('g');
  assert.equal((await state(page)).frame, want.find((g) => g.name === 'ASIS_R').frame);
  noProblems(page);
});

test('a body never tracked is plotted last and says so', async (ctx) => {
  const page = await openPage(ctx);
  await openFile(page, join(ctx.root, DATA, '6d-never-tracked.tsv'));
  const groups = await page.$$eval('.plot-card', (cs) => cs.map((c) => c.dataset.group));
  // The file's first body (b0, "Ghost") is never tracked: its plots come after Drone's (b1).
  assert.deepEqual(groups, ['b1:position', 'b1:angles', 'b1:residual', 'b0:position', 'b0:angles', 'b0:residual']);
  for (const g of groups) {
    const note = await page.locator(`.plot-card[data-group="${g}"] .plot-note`).count();
    assert.equal(note, g.startsWith('b0') ? 1 : 0, g);
  }
  assert.match(await page.locator('.plot-card[data-group="b0:position"] .plot-head').textContent(), /Ghost.*never tracked/);
  const s = await summary(page);
  assert.deepEqual(s.items.map((i) => [i.name, i.tracked]), [['Drone', 20], ['Ghost', 0]]);
  assert.equal(await page.locator('.timeline-gap').count(), 0, 'a never-tracked body is not a gap to mark');
  await page.locator('.plot-card[data-group="b0:position"]').scrollIntoViewIfNeeded();
  await shoot(page, ctx, 'honest-never-tracked-1280x720.png');
  await page.click('#tab-channels');
  assert.match(await page.locator('.channel-item', { hasText: 'Ghost' }).textContent(), /never tracked/);
  assert.doesNotMatch(await page.locator('.channel-item', { hasText: 'Drone' }).textContent(), /never tracked/);
  noProblems(page);
});
