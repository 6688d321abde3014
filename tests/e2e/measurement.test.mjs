// A whole measurement in the viewer (issue 13): the walk_01 set (tests/data/measurement) dropped,
// chosen or linked opens on one timeline; one seek moves every file; a failing member is named.
//
// Expected values come from the fixtures themselves (their rows, read here) and from their
// expected.json and README (written by make_measurement.py), never from the viewer's own code.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { near, projected } from './project.mjs';
import { switchBack, switchConvention } from './convention.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const DIR = 'tests/data/measurement';
const SET = ['walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_s_Walker.tsv', 'walk_01_a.tsv', 'walk_01_f_1.tsv', 'walk_01_f_2.tsv'];
// Frames with data per item where not all of them (README: LWristOut hidden at frames 20-23,
// Headband untracked at frames 33-34).
const PARTLY_TRACKED = { LWristOut: 46, Headband: 48 };

const expected = (ctx) => JSON.parse(readFileSync(join(ctx.root, DIR, 'expected.json'), 'utf8'));
const fixture = (ctx, path) => readFileSync(join(ctx.root, DIR, path));

// A fixture's header row (the one starting Frame or SAMPLE) and its data rows as numbers.
function table(ctx, path) {
  const lines = fixture(ctx, path).toString('latin1').split('\r\n');
  const at = lines.findIndex((l) => /^(Frame|SAMPLE)\t/.test(l));
  const header = lines[at].split('\t');
  const rows = lines.slice(at + 1).filter(Boolean).map((l) => l.split('\t').map(Number));
  return { header, rows };
}

async function openPage(ctx, query = '') {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, serviceWorkers: 'block' });
  const before = ctx.cleanup; // a test with two pages closes both
  ctx.cleanup = async () => {
    await context.close();
    await before?.();
  };
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && page.problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  await page.route('**/hosted/**', (r) => {
    const name = decodeURIComponent(new URL(r.request().url()).pathname.split('/hosted/')[1]);
    try {
      r.fulfill({ status: 200, body: fixture(ctx, name), contentType: 'text/tab-separated-values' });
    } catch {
      r.fulfill({ status: 404, body: 'not found' });
    }
  });
  await page.goto(ctx.baseUrl + query);
  await waitOpened(page);
  return page;
}

// Until the open in progress has ended (ready or error), however it started.
const waitOpened = (page) => page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: 30_000 });

// Drops files (paths under tests/data/measurement) on the page as a user does, and waits until
// the open they start has ended.
async function drop(page, ctx, paths) {
  const files = paths.map((p) => ({ name: p.split('/').pop(), b64: fixture(ctx, p).toString('base64') }));
  await page.evaluate(() => (document.body.dataset.state = 'waiting-for-drop'));
  const dt = await page.evaluateHandle((list) => {
    const d = new DataTransfer();
    for (const f of list) {
      const bytes = Uint8Array.from(atob(f.b64), (c) => c.charCodeAt(0));
      d.items.add(new File([bytes], f.name, { type: 'text/tab-separated-values' }));
    }
    return d;
  }, files);
  await page.dispatchEvent('body', 'dragenter', { dataTransfer: dt });
  await page.dispatchEvent('body', 'drop', { dataTransfer: dt });
  await page.waitForFunction(() => document.body.dataset.state !== 'waiting-for-drop', null, { timeout: 10_000 });
  await waitOpened(page);
}

const summary = (page) => page.evaluate(() => window.viewer.summary());
const noticeText = (page) => page.evaluate(() => (document.querySelector('#notice').hidden ? '' : document.querySelector('#notice').textContent.trim()));

// What summary().files[k] must be for fixture `name`: kind, frames and rate from expected.json;
// items and their tracked counts from the file's own columns and the README.
function expectedFile(ctx, name) {
  const e = expected(ctx).files[name];
  return {
    name,
    kind: e.kind,
    frames: e.frames,
    frequency: e.frequency,
    items: e.items.map((n) => ({ name: n, tracked: PARTLY_TRACKED[n] ?? e.frames })),
  };
}

test('measurement: the dropped walk_01 set opens every file, each with its kind, rate, frames and items', async (ctx) => {
  const page = await openPage(ctx);
  await drop(page, ctx, SET);
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'ready', await noticeText(page));
  const s = await summary(page);
  assert.equal(s.files.length, SET.length);
  for (const [k, name] of SET.entries()) {
    const want = expectedFile(ctx, name);
    const got = s.files[k];
    if (want.kind === 'skeleton') {
      // Its items are the reader's channels or (with scene/skeleton.js) its segments: both start
      // with the segment names in file order.
      assert.deepEqual({ ...got, items: undefined }, { ...want, items: undefined }, name);
      const names = [...new Set(got.items.map((it) => it.name.split(' ')[0]))];
      assert.deepEqual(names, want.items.map((it) => it.name), `${name}: items`);
    } else if (want.kind === 'force') {
      // Its item is the plate (scene/forceplates.js), named by the file's FORCE_PLATE_NAME;
      // `tracked` counts the samples with a load on it.
      const plate = readFileSync(join(ctx.root, DIR, name), 'utf8').match(/^FORCE_PLATE_NAME\t(.*)$/m)[1];
      assert.deepEqual({ ...got, items: undefined }, { ...want, items: undefined }, name);
      assert.deepEqual(got.items.map((it) => it.name), [plate], `${name}: items`);
      assert.ok(got.items[0].tracked > 0 && got.items[0].tracked <= want.frames, `${name}: loaded samples ${got.items[0].tracked}`);
    } else assert.deepEqual(got, want, name);
  }
  // The top-level keys describe the first file, as for a single file.
  const { name: _first, ...first } = s.files[0];
  assert.deepEqual({ kind: s.kind, frames: s.frames, frequency: s.frequency, items: s.items }, first);
  assert.equal(await noticeText(page), '', 'a notice for a set that belongs together');
  assert.equal(await page.textContent('#file-name'), expected(ctx).base);
  assert.match(await page.textContent('#file-meta'), /^6 files · 2 bodies · 23 markers · .* · 50 Hz · 1\.0 s$/);
  // The Info tab lists every file with its kind, rate and frames.
  await page.click('#tab-info');
  const rows = await page.$$eval('.info-files tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  assert.deepEqual(rows.map((r) => r.slice(1, 4)), SET.map((n) => expectedFile(ctx, n)).map((f) => [f.kind, `${f.frequency} Hz`, String(f.frames)]));
  assert.deepEqual(rows.map((r) => r[0].replace(' (time base)', '')), SET);
  // The skeleton's and the plates' sections, read from their own files (not the time base's: the
  // Info tab stopped short of them, its listener failing on the 3D file's missing plates).
  const sections = await page.$$eval('.info-section', (ss) =>
    ss.map((sec) => [sec.querySelector('h3')?.textContent, [...sec.querySelectorAll('tbody tr')].map((tr) => [...tr.cells].map((c) => c.textContent))]).filter(([t]) => t));
  const titled = (re) => sections.find(([t]) => re.test(t))?.[1] ?? [];
  const segments = titled(/^Skeleton/);
  assert.equal(segments.length, 21, 'skeleton segments in Info');
  assert.deepEqual(segments.find((r) => r[0] === 'Spine')?.slice(0, 2), ['Spine', 'Hips'], 'Spine’s parent');
  const plates = titled(/^Force plates$/);
  assert.equal(plates.length, 2, 'force plates in Info');
  for (const r of plates) assert.match(r.slice(1, 3).join(' | '), /^Kistler 9281E \| 600 × \d+ mm$/);
  await page.screenshot({ path: join(ctx.artifacts, 'measurement-info-1280x720.png') });
  await page.click('#tab-plots');
  assert.deepEqual(page.problems, []);
});

test('measurement: one seek moves a marker, a body and an analog reading from three files', async (ctx) => {
  const page = await openPage(ctx);
  await drop(page, ctx, SET);
  // The 6D file is file 1, the analog file 3 (ids: 'f1.b0', 'f3.c0'); the 3D file is the time base.
  const s = await summary(page);
  assert.equal(s.files[1].items[0].name, 'Pelvis cluster');
  assert.equal(s.files[3].items[0].name, 'FP1 Fz');
  assert.ok(await page.evaluate(() => window.viewer.setVisible('FP1 Fz', 'values', true)), 'no FP1 Fz plot');
  // Plotted: FP1 Fz (500 Hz) and the 6D body's position (50 Hz) only, to look at them together.
  await page.evaluate(() => {
    for (const [label, groups] of Object.entries(window.viewer.state().visible)) {
      for (const q of Object.keys(groups)) window.viewer.setVisible(label, q, label === 'FP1 Fz' || (label === 'Pelvis cluster' && q === 'position'));
    }
  });
  assert.equal(await page.evaluate(() => window.viewer.state().plots), 2);
  const markers = table(ctx, 'walk_01.tsv');
  const bodies = table(ctx, 'walk_01_6D.tsv');
  const analog = table(ctx, 'walk_01_a.tsv');
  const mx = markers.header.indexOf('LToeTip X');
  const bx = bodies.header.indexOf('Pelvis cluster X');
  const fz = analog.header.indexOf('FP1 Fz');
  const mapping = expected(ctx).mapping;
  for (const probe of [0.2, 0.5]) {
    const m = mapping.find((x) => x.time === probe);
    await page.evaluate((t) => window.viewer.seek(t), probe + 0.004); // within the camera frame at `probe`
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    const st = await page.evaluate(() => window.viewer.state());
    assert.equal(st.index, m.camera.index, `t=${probe}: camera index`);
    const row = markers.rows[m.camera.index];
    const ids = await page.evaluate(() => window.viewer.summary().files[0].items.findIndex((it) => it.name === 'LToeTip'));
    near(await page.evaluate((id) => window.viewer.screenPoint(id), `m${ids}`), await projected(page, row.slice(mx, mx + 3)), `t=${probe}: LToeTip (3D file)`);
    const brow = bodies.rows[m.camera.index];
    near(await page.evaluate(() => window.viewer.screenPoint('f1.b0')), await projected(page, brow.slice(bx, bx + 3)), `t=${probe}: Pelvis cluster (6D file)`);
    // The analog card's legend: the 500 Hz file's sample nearest the frame's time.
    const shown = await page.textContent('.plot-card[data-group="f3.c0:values"] .legend-value');
    assert.equal(Number(shown), Number(analog.rows[m.analog.index][fz].toFixed(3)), `t=${probe}: FP1 Fz reading`);
  }
  // The events (in the 3D file) are drawn on every file's plots, one timeline: on the 6D body's
  // and the analog channel's too, as lines in their side's colour (LHS Left, RHS Right). The
  // series may share those colours, so the pixels are counted with the events and without them.
  const sided = (group) =>
    page.evaluate((g) => {
      const c = document.querySelector(`.plot-card[data-group="${g}"] .plot-body canvas`);
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      const near = (i, [r, gr, b]) => Math.abs(d[i] - r) + Math.abs(d[i + 1] - gr) + Math.abs(d[i + 2] - b) < 60;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) n += near(i, [255, 107, 107]) || near(i, [77, 171, 247]) ? 1 : 0;
      return n;
    }, group);
  const groups = ['f1.b0:position', 'f3.c0:values'];
  const drawn = [];
  for (const g of groups) drawn.push(await sided(g));
  const own = (await page.evaluate(() => window.viewer.events())).events;
  assert.deepEqual(own.map((e) => [e.name, e.context]), [['LHS', 'Left'], ['RHS', 'Right']]);
  for (const e of own) await page.evaluate((id) => window.viewer.removeEvent(id), e.id);
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  for (const [k, g] of groups.entries()) {
    const without = await sided(g);
    assert.ok(drawn[k] - without > 20, `no event lines on ${g}: ${drawn[k]} pixels of the sides' colours with the events, ${without} without`);
  }
  for (const _ of own) await page.evaluate(() => window.viewer.undoEvent());
  assert.equal((await page.evaluate(() => window.viewer.events())).events.length, 2);
  // A plot shown after the seek reads its own file's sample at the time too (it read the 500 Hz
  // file's sample numbered as the camera frame: 0.04 s at frame 21 of 50 Hz, near 0 N).
  const m = mapping.find((x) => x.time === 0.5);
  await page.evaluate(() => window.viewer.setVisible('FP1 Fz', 'values', false));
  await page.evaluate(() => window.viewer.setVisible('FP1 Fz', 'values', true));
  await page.waitForSelector('.plot-card[data-group="f3.c0:values"] canvas');
  const fresh = await page.textContent('.plot-card[data-group="f3.c0:values"] .legend-value');
  assert.equal(Number(fresh), Number(analog.rows[m.analog.index][fz].toFixed(3)), 'a newly shown FP1 Fz plot reads another sample');
  await page.screenshot({ path: join(ctx.artifacts, 'measurement-1280x720.png') });
  assert.deepEqual(page.problems, []);
});

test("measurement: gaps of every file's items are listed in Info, marked on the timeline and reached with G", async (ctx) => {
  // README: LWristOut (the 3D time base) hidden at frames 20-23; Headband (the 6D file) untracked
  // at frames 33-34. Only the time base's gaps were found.
  const page = await openPage(ctx);
  await drop(page, ctx, SET);
  const time = (path, frame) => {
    const t = table(ctx, path);
    return t.rows.find((r) => r[0] === frame)[t.header.indexOf('Time')];
  };
  await page.click('#tab-info');
  const rows = await page.$$eval('.info-table.gaps tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  const seconds = (v) => `${v.toFixed(3)} s`;
  assert.deepEqual(rows.sort(), [
    ['Headband', seconds(time('walk_01_6D.tsv', 33)), '33', '2', seconds(time('walk_01_6D.tsv', 35) - time('walk_01_6D.tsv', 33))],
    ['LWristOut', seconds(time('walk_01.tsv', 20)), '20', '4', seconds(time('walk_01.tsv', 24) - time('walk_01.tsv', 20))],
  ]);
  await page.click('#tab-plots');
  // Following the 6D file's body: its gap alone on the timeline, and G seeks to it.
  await page.selectOption('#follow', { label: 'Headband' });
  assert.equal(await page.locator('.timeline-gap').count(), 1);
  assert.match(await page.locator('.timeline-gap').getAttribute('title'), /^Gap \(Headband\): .* frame 33, 2 frames$/);
  await page.evaluate(() => window.viewer.seek(0));
  await page.locator('#viewport').click({ position: { x: 5, y: 5 } }).catch(() => null);
  await page.keyboard.press('g');
  assert.equal(await page.evaluate(() => window.viewer.state().frame), 33);
  assert.deepEqual(page.problems, []);
});

test('measurement: a failing member is named while the rest open; none opening keeps what was open', async (ctx) => {
  const page = await openPage(ctx);
  const broken = expected(ctx).broken;
  await drop(page, ctx, ['walk_01.tsv', 'walk_01_6D.tsv', broken.file]);
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'ready');
  const s = await summary(page);
  assert.deepEqual(s.files.map((f) => f.name), ['walk_01.tsv', 'walk_01_6D.tsv']);
  const text = await noticeText(page);
  assert.match(text, /walk_01_f_2\.tsv/);
  assert.match(text, new RegExp(`Line ${broken.line}, column ${broken.column}`));
  assert.match(text, /Opened 2 of 3 files/);
  await page.screenshot({ path: join(ctx.artifacts, 'measurement-failed-member-1280x720.png') });
  // Neither file opens: the message names both, the set above stays open.
  await drop(page, ctx, [broken.file, expected(ctx).broken_first_row.file]);
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'error');
  const text2 = await noticeText(page);
  assert.match(text2, /None of the 2 files could be opened/);
  assert.match(text2, new RegExp(`Line ${broken.line}, column ${broken.column}`));
  assert.match(text2, /Line 28, column 5/);
  assert.deepEqual(await summary(page), s);
  // A file of another trial opens beside the set, with a notice; through the file chooser.
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#open-button')]);
  await page.evaluate(() => (document.body.dataset.state = 'waiting-for-drop'));
  await chooser.setFiles([join(ctx.root, DIR, 'walk_01.tsv'), join(ctx.root, DIR, expected(ctx).stray.file)]);
  await page.waitForFunction(() => document.body.dataset.state !== 'waiting-for-drop');
  await waitOpened(page);
  const s3 = await summary(page);
  assert.deepEqual(s3.files.map((f) => [f.name, f.frequency, f.frames]), [['walk_01.tsv', 50, 50], ['run_07.tsv', 100, 40]]);
  assert.match(await noticeText(page), /'run_07\.tsv' does not belong to the measurement 'walk_01'/);
  assert.deepEqual(page.problems, []);
});

test('measurement: a member cut short is said in the notice, the Info badge and its warnings, named by its file', async (ctx) => {
  // Only the time base's warnings were shown: a 6D file cut short opened in silence.
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-e2e-cut-'));
  for (const name of SET) {
    let bytes = readFileSync(join(ctx.root, DIR, name));
    if (name === 'walk_01_6D.tsv') {
      const rows = bytes.toString('latin1').replace(/\r\n$/, '').split('\r\n');
      rows[rows.length - 1] = rows[rows.length - 1].slice(0, rows[rows.length - 1].length >> 1); // its last row cut in half
      bytes = Buffer.from(rows.join('\r\n'), 'latin1');
    }
    writeFileSync(join(dir, name), bytes);
  }
  const page = await openPage(ctx);
  const close = ctx.cleanup;
  ctx.cleanup = async () => {
    await close();
    rmSync(dir, { recursive: true, force: true });
  };
  await page.setInputFiles('#file-input', SET.map((n) => join(dir, n)));
  await page.waitForFunction((n) => document.body.dataset.state === 'ready' && window.viewer.summary()?.files?.length === n, SET.length, { timeout: 60_000 });
  assert.match(await noticeText(page), /cut short.*walk_01_6D\.tsv: Line 66: the file ends inside this row/s);
  assert.equal(await page.textContent('#tab-info .tab-badge'), '1');
  await page.click('#tab-info');
  const rows = await page.$$eval('.info-table.warnings tbody tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  assert.deepEqual(rows.map((r) => r.slice(0, 3)), [['walk_01_6D.tsv', 'TRUNCATED_ROW', '66']]);
  await page.screenshot({ path: join(ctx.artifacts, 'measurement-cut-member-1280x720.png') });
  assert.deepEqual(page.problems, []);
});

test('measurement: ?url=A&url=B opens a hosted set, and its Copy link reopens all of it', async (ctx) => {
  const names = ['walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_a.tsv'];
  const page = await openPage(ctx, `?${names.map((n) => `url=hosted/${n}`).join('&')}`);
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'ready', await noticeText(page));
  const s = await summary(page);
  assert.deepEqual(s.files.map((f) => f.name), names);
  await page.evaluate(() => window.viewer.seek(0.5));
  assert.ok(await page.evaluate(() => window.viewer.setVisible('FP1 Fz', 'values', true)));
  const link = await page.evaluate(() => window.viewer.link());
  const srcs = new URLSearchParams(new URL(link).hash.slice(1)).getAll('src');
  assert.deepEqual(srcs.map((u) => u.split('/').pop()), names);
  // Reopened from the hash alone (no ?url=): the same files and view.
  const page2 = await openPage(ctx, `#${new URL(link).hash.slice(1)}`);
  assert.deepEqual(await summary(page2), s);
  await page2.waitForFunction(() => window.viewer.state().time === 0.5);
  assert.equal(await page2.evaluate(() => window.viewer.state().visible['FP1 Fz'].values), true);
  // window.viewer.load(array): one measurement, resolving to summary() (two force files: no
  // camera-rate file, the first is the time base).
  const loaded = await page2.evaluate(() => window.viewer.load(['hosted/walk_01_f_1.tsv', 'hosted/walk_01_f_2.tsv']));
  assert.deepEqual(loaded.files.map((f) => [f.name, f.kind, f.frames, f.frequency]), [['walk_01_f_1.tsv', 'force', 500, 500], ['walk_01_f_2.tsv', 'force', 500, 500]]);
  assert.deepEqual(loaded, await summary(page2));
  assert.equal(await page2.evaluate(() => window.viewer.state().frame), 1);
  assert.deepEqual(page.problems, []);
  assert.deepEqual(page2.problems, []);
});

test('measurement: the link of a dropped set names every file, and waits for all of them before it restores', async (ctx) => {
  const page = await openPage(ctx);
  await drop(page, ctx, SET);
  await page.evaluate(() => window.viewer.derive('angles:LeftLeg')); // a skeleton segment's
  await page.evaluate(() => window.viewer.seek(0.5));
  await page.waitForFunction(() => /file=walk_01\.tsv.*hash=/.test(window.viewer.link()) && /t=0\.5/.test(window.viewer.link()), null, { timeout: 10_000 });
  const hash = new URL(await page.evaluate(() => window.viewer.link())).hash;
  assert.deepEqual(new URLSearchParams(hash.slice(1)).getAll('with'), SET.slice(1));
  // The link alone: it names the six files. One of them dropped: the rest are named, and the view
  // waits (restored on the 3D file alone, the segment's SPEC failed and the view was lost).
  const page2 = await openPage(ctx, hash);
  assert.match(await noticeText(page2), /This link is for walk_01\.tsv \(\d+ kB\) and 5 more files.*Drop the 6 files together \(walk_01\.tsv, walk_01_6D\.tsv, /s);
  await drop(page2, ctx, ['walk_01.tsv']);
  await page2.waitForFunction(() => /Missing:/.test(document.querySelector('#notice').textContent));
  assert.match(await noticeText(page2), /Missing: walk_01_6D\.tsv, walk_01_s_Walker\.tsv, walk_01_a\.tsv, walk_01_f_1\.tsv, walk_01_f_2\.tsv\./);
  assert.deepEqual((await page2.evaluate(() => window.viewer.state())).derived, []);
  // All six: the view comes back, the segment's angles with it.
  await drop(page2, ctx, SET);
  await page2.waitForFunction(() => window.viewer.state().derived.includes('angles:LeftLeg'), null, { timeout: 20_000 });
  assert.equal(await page2.evaluate(() => window.viewer.state().time), 0.5);
  assert.equal(await noticeText(page2), '');
  assert.deepEqual(page.problems, []);
  assert.deepEqual(page2.problems, []);
});

// `sixdof derive FILE SPEC` (the native CLI): the SPEC's columns as numbers (NaN where empty).
function cliColumns(ctx, path, spec) {
  const lines = execFileSync(join(ctx.root, 'build/native/sixdof'), ['derive', join(ctx.root, DIR, path), spec], { encoding: 'utf8' }).trim().split('\n');
  const header = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(','));
  return Object.fromEntries(header.map((h, k) => [h, rows.map((r) => (r[k] === '' ? NaN : Number(r[k])))]));
}

test("measurement: a body of the 6D file (not the time base) switches its angles' convention, the file's own marked, and back", async (ctx) => {
  const page = await openPage(ctx);
  await drop(page, ctx, SET);
  assert.equal((await summary(page)).files.length, SET.length);
  await page.evaluate(() => window.viewer.setVisible('Pelvis cluster', 'angles', true));
  const group = 'f1.b0:angles'; // walk_01_6D.tsv is file 1
  const r = await switchConvention(page, { group, body: 'Pelvis cluster', own: 'XYZ', seq: 'ZYX' });
  const cli = cliColumns(ctx, 'walk_01_6D.tsv', r.spec);
  r.columns.forEach((c, k) => cli[c].forEach((want, i) => {
    if (Number.isNaN(want)) assert.equal(r.values[k][i], null, `${c}[${i}]`);
    else assert.ok(Math.abs(r.values[k][i] - want) <= 1e-9 * Math.max(1, Math.abs(want)), `${c}[${i}]: ${r.values[k][i]} vs ${want}`);
  }));
  await switchBack(page, { group, ...r });
  assert.deepEqual(page.problems, []);
});

test("measurement: a skeleton segment's angles card switches convention (its own: XYZ from the quaternions) to `sixdof derive`'s, and back", async (ctx) => {
  const page = await openPage(ctx);
  await drop(page, ctx, SET);
  // The skeleton is file 2; its first segment, Hips, is 'f2.s0'. Only 6D bodies had the select.
  await page.evaluate(() => window.viewer.setVisible('Hips', 'angles', true));
  const card = '.plot-card[data-group="f2.s0:angles"]';
  await page.waitForSelector(`${card} select.angle-convention`);
  assert.equal(await page.$eval(`${card} select.angle-convention`, (s) => s.selectedOptions[0].textContent), 'XYZ, from the quaternions');
  await page.selectOption(`${card} select.angle-convention`, 'ZYX');
  const spec = 'angles:Hips:ZYX';
  await page.waitForFunction(([s, c]) => window.viewer.state().derived.includes(s) && !document.querySelector(c), [spec, card]);
  const r = await page.evaluate(async (s) => {
    const x = await window.viewer.derive(s);
    return { columns: x.columns, values: x.values.map((a) => Array.from(a, (v) => (Number.isNaN(v) ? null : v))) };
  }, spec);
  const cli = cliColumns(ctx, 'walk_01_s_Walker.tsv', spec);
  assert.equal(r.columns.length, 3);
  r.columns.forEach((c, k) => cli[c].forEach((want, i) => {
    if (Number.isNaN(want)) assert.equal(r.values[k][i], null, `${c} frame ${i}`);
    else assert.ok(Math.abs(r.values[k][i] - want) < 1e-9, `${c} frame ${i}: ${r.values[k][i]} vs ${want}`);
  }));
  const derivedCard = `.plot-card[data-group="derived:${spec}"]`;
  await page.selectOption(`${derivedCard} select.angle-convention`, '');
  await page.waitForFunction(([s, c]) => !window.viewer.state().derived.includes(s) && !!document.querySelector(c), [spec, card]);
  assert.deepEqual(page.problems, []);
});

test('measurement: a derived series of a segment runs on the skeleton file; statistics of the 500 Hz analog file use its own time', async (ctx) => {
  const page = await openPage(ctx);
  await drop(page, ctx, SET);
  assert.equal((await summary(page)).files.length, SET.length);
  // LeftFoot is a segment of walk_01_s_Walker.tsv, not of the time base (walk_01.tsv).
  const r = await page.evaluate(async () => {
    const d = await window.viewer.derive('velocity:LeftFoot');
    return { columns: d.columns, values: d.values.map((a) => Array.from(a, (v) => (Number.isNaN(v) ? null : v))) };
  });
  const cli = cliColumns(ctx, 'walk_01_s_Walker.tsv', 'velocity:LeftFoot');
  r.columns.forEach((c, k) => {
    assert.equal(r.values[k].length, cli[c].length, `${c}: ${r.values[k].length} values, the CLI wrote ${cli[c].length}`);
    cli[c].forEach((want, i) => {
      if (Number.isNaN(want)) assert.equal(r.values[k][i], null, `${c}[${i}]`);
      else assert.ok(Math.abs(r.values[k][i] - want) <= 1e-9 * Math.max(1, Math.abs(want)), `${c}[${i}]: ${r.values[k][i]} vs ${want}`);
    });
  });
  assert.ok(await page.locator('.plot-card[data-group="derived:velocity:LeftFoot"]').count(), 'no plot card for the segment velocity');
  // Items of two files in one SPEC: refused with a sentence naming both files; the set stays open.
  const err = await page.evaluate(() => window.viewer.derive('distance:HeadFront:LeftFoot').then(() => '', (e) => e.message));
  assert.match(err, /HeadFront \(walk_01\.tsv\), LeftFoot \(walk_01_s_Walker\.tsv\)/);
  assert.equal((await summary(page)).files.length, SET.length);
  // The analog channel's statistics over 0.2-0.4 s: its own 500 Hz samples, from its rows.
  const { header, rows } = table(ctx, 'walk_01_a.tsv');
  const col = header.indexOf('FP1 Fz');
  const inRange = rows.filter((row) => row[1] >= 0.2 - 1e-9 && row[1] <= 0.4 + 1e-9).map((row) => row[col]);
  await page.evaluate(() => window.viewer.setRange(0.2, 0.4));
  const st = await page.evaluate(() => window.viewer.stats('FP1 Fz'));
  assert.equal(st.frames, inRange.length);
  const mean = inRange.reduce((a, b) => a + b, 0) / inRange.length;
  assert.ok(Math.abs(st.series[0].mean - mean) < 1e-9, `mean ${st.series[0].mean} vs ${mean}`);
  assert.equal(st.series[0].max, Math.max(...inRange));
  assert.deepEqual(page.problems, []);
});

test("measurement: a mesh dropped onto the row of another file's body is attached to it", async (ctx) => {
  const page = await openPage(ctx);
  await drop(page, ctx, SET);
  const id = await page.evaluate(() => window.viewer.summary().files[1].items[0].name);
  assert.equal(id, 'Pelvis cluster');
  await page.click('#tab-channels');
  // The 6D file's first body: f1.b0 (the time base, walk_01.tsv, has no bodies).
  const row = page.locator('#panel-channels [data-item-id="f1.b0"]').first();
  await row.waitFor({ timeout: 10_000 });
  const stl = readFileSync(join(ctx.root, 'tests/data/meshes/cube-600mm.stl')).toString('base64');
  const dt = await page.evaluateHandle((b64) => {
    const d = new DataTransfer();
    d.items.add(new File([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], 'cube-600mm.stl'));
    return d;
  }, stl);
  await row.dispatchEvent('dragover', { dataTransfer: dt });
  await row.dispatchEvent('drop', { dataTransfer: dt });
  await page.waitForFunction(() => window.viewer.sceneStats()?.glyphs?.['f1.b0']?.mesh === true, null, { timeout: 20_000 });
  // Not opened as a capture: the set is still open.
  assert.equal((await summary(page)).files.length, SET.length);
  assert.deepEqual(page.problems, []);
});

test('measurement: CSV export writes one CSV per file, each equal to `sixdof convert` of that file', async (ctx) => {
  const page = await openPage(ctx);
  await drop(page, ctx, SET);
  await page.click('#tab-channels');
  await page.click('#panel-channels .channel-tools button:text-is("All")');
  const downloads = [];
  page.on('download', (d) => downloads.push(d));
  await page.click('#export-button');
  await page.click('[data-export="csv"]');
  await page.waitForFunction(() => /CSV files/.test(document.querySelector('#toast')?.textContent ?? ''), null, { timeout: 30_000 });
  const deadline = Date.now() + 20_000;
  while (downloads.length < SET.length && Date.now() < deadline) await page.waitForTimeout(100);
  const names = downloads.map((d) => d.suggestedFilename()).sort();
  assert.deepEqual(names, SET.map((n) => n.replace(/\.tsv$/, '.csv')).sort());
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-set-csv-'));
  try {
    for (const d of downloads) {
      const path = join(dir, d.suggestedFilename());
      await d.saveAs(path);
      const ref = join(dir, `cli-${d.suggestedFilename()}`);
      execFileSync(join(ctx.root, 'build/native/sixdof'), ['convert', join(ctx.root, DIR, d.suggestedFilename().replace(/\.csv$/, '.tsv')), '-o', ref]);
      const a = readFileSync(path, 'utf8').trim().split('\n');
      const b = readFileSync(ref, 'utf8').trim().split('\n');
      assert.equal(a[0], b[0], `${d.suggestedFilename()}: headers differ`);
      assert.equal(a.length, b.length, `${d.suggestedFilename()}: ${a.length} lines, the CLI wrote ${b.length}`);
      for (let i = 1; i < a.length; i++) {
        if (a[i] === b[i]) continue;
        const fa = a[i].split(',');
        const fb = b[i].split(',');
        fa.forEach((x, k) => assert.ok(x === fb[k] || Object.is(Number(x), Number(fb[k])), `${d.suggestedFilename()} line ${i + 1}, field ${k + 1}: ${x} vs ${fb[k]}`));
      }
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  assert.deepEqual(page.problems, []);
});
