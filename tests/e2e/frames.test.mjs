// Issue 12's viewer parts: gap-filled series (filled:ITEM; the API, the Add form) equal to `sixdof
// derive`, their filled samples dashed (canvas pixels at the demo aircraft's gap); the 3D view from
// a body's frame against `sixdof derive relative:...` and from a skeleton segment's, and the trails
// in that frame, against the file's own rows; adding from the 3D view (distance, frame).
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { near as nearPx, projected } from './project.mjs';

export const tests = [];
const test = (name, fn, timeout) => tests.push({ name, fn, timeout });

const DEMO = 'public/demo/gimbal-aircraft_6D.tsv'; // 'gimbal', 'aircraft'; aircraft untracked 11.30 .. 11.597 s
const END = 15.99667; // the demo's last time

const waitState = (page, s, timeout = 30_000) => page.waitForFunction((x) => document.body.dataset.state === x, s, { timeout });
const state = (page) => page.evaluate(() => window.viewer.state());

async function openPage(ctx, { width = 1280, height = 800, url = ctx.baseUrl } = {}) {
  const context = await ctx.browser.newContext({ viewport: { width, height } });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && page.problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  page.on('console', (m) => m.type() === 'error' && page.problems.push(`console.error: ${m.text()}`));
  await page.goto(url);
  await waitState(page, 'ready');
  return page;
}
const noProblems = (page) => assert.deepEqual(page.problems, []);

// `sixdof derive FILE SPEC...` as { column name: [text per frame] }.
function cliDerive(ctx, file, specs) {
  const bin = join(ctx.root, 'build/native/sixdof');
  assert.ok(existsSync(bin), `${bin} is missing: build the CLI first (cmake --build build/native)`);
  const lines = execFileSync(bin, ['derive', join(ctx.root, file), ...specs], { encoding: 'utf8', maxBuffer: 1 << 28 }).trim().split('\n');
  const header = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(','));
  return Object.fromEntries(header.map((h, k) => [h, rows.map((r) => r[k])]));
}

// In the card of `spec`, with only the series labelled `keep` shown: per time in `times`, whether
// the plot's column at that time holds reddish pixels (the x series' colour, solid or filled).
const inkAt = (page, spec, keep, times) =>
  page.evaluate(
    async ({ spec, keep, times, end }) => {
      const card = document.querySelector(`.plot-card[data-group="derived:${CSS.escape(spec)}"]`);
      for (const b of card.querySelectorAll('.legend-item')) {
        const want = keep.includes(b.querySelector('.legend-label').textContent);
        if ((b.getAttribute('aria-pressed') === 'true') !== want) b.click();
      }
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const c = card.querySelector('canvas');
      const over = card.querySelector('.u-over').getBoundingClientRect();
      const cr = c.getBoundingClientRect();
      const k = c.width / cr.width;
      const g = c.getContext('2d');
      return times.map((t) => {
        const x = Math.round((over.left - cr.left + (t / end) * over.width) * k);
        const d = g.getImageData(x, Math.round((over.top - cr.top) * k), 1, Math.round(over.height * k)).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i] > 120 && d[i] > d[i + 1] + 45 && d[i] > d[i + 2] + 45) n++;
        return n > 0;
      });
    },
    { spec, keep, times, end: END },
  );

test('frames: a gap-filled series is the CLI\'s, and its filled samples are drawn dashed, labelled "filled"', async (ctx) => {
  const page = await openPage(ctx);
  const spec = 'filled:aircraft';
  const r = await page.evaluate(async (s) => {
    const d = await window.viewer.derive(s);
    return { label: d.label, columns: d.columns, values: d.values.map((a) => Array.from(a, (v) => (Number.isNaN(v) ? null : v))) };
  }, spec);
  assert.deepEqual(r.columns, ['x', 'y', 'z', 'X', 'Y', 'Z', 'filled'].map((c) => `${spec} ${c}`));
  const cli = cliDerive(ctx, DEMO, [spec]);
  // Empty where NaN, else within 1e-9 relative (angles go through libm: wasm and native may
  // differ in the last bits); the 0/1 flags exactly.
  r.columns.forEach((name, k) => {
    const bad = r.values[k].filter((v, i) => {
      const c = cli[name][i];
      if (v === null || c === '') return (v === null) !== (c === '');
      return Math.abs(v - Number(c)) > 1e-9 * Math.max(1, Math.abs(v));
    }).length;
    assert.equal(bad, 0, `${name}: ${bad} frames differ from sixdof derive`);
  });
  assert.ok(r.values[6].every((f, i) => String(f) === cli[`${spec} filled`][i]), 'the filled flags differ from sixdof derive');
  const flags = r.values[6];
  assert.equal(flags.filter((f) => f === 1).length, 90, 'the 0.3 s gap (90 frames) is flagged');
  // Its statistics take each column whole: the gap it filled is not one any more (the measured
  // half said "longest gap 0.303 s", the filled half "tracked 1.9%").
  const stats = await page.evaluate((s) => window.viewer.stats(s), spec);
  assert.deepEqual(stats.series.map((x) => [x.label, x.trackedShare, x.longestGap]), ['x', 'y', 'z', 'X', 'Y', 'Z'].map((l) => [l, 1, 0]));
  // Two cards, position in mm and angles in deg (on one axis the degrees were a flat line beside
  // the millimetres): each value column as measured and as filled, the flag column not plotted.
  await page.waitForSelector(`.plot-card[data-group="derived:${spec}#angles"] canvas`);
  const legends = (id) => page.$$eval(`.plot-card[data-group="${id}"] .legend-label`, (e) => e.map((x) => x.textContent));
  const legend = await legends(`derived:${spec}`);
  assert.deepEqual(legend, ['x', 'x filled', 'y', 'y filled', 'z', 'z filled']);
  assert.deepEqual(await legends(`derived:${spec}#angles`), ['X', 'X filled', 'Y', 'Y filled', 'Z', 'Z filled']);
  const titles = await page.$$eval(`.plot-card[data-group^="derived:${spec}"] .plot-title`, (e) => e.map((x) => x.textContent));
  assert.deepEqual(titles, ['Position (mm)', "Angles XYZ (the file's own) (deg)"]);
  await page.evaluate(() => window.viewer.seek(0)); // the playhead away from the columns read

  // 60 columns over a measured stretch and over the gap (11.30 .. 11.597 s) less its edges: the
  // plot keeps a min and a max per pixel's bucket of frames, placed at the bucket's ends.
  const cols = (t0, t1) => Array.from({ length: 60 }, (_, i) => t0 + ((t1 - t0) * i) / 59);
  const share = (a) => a.filter(Boolean).length / a.length;
  // Only the measured x: nothing in the gap, a line before it.
  const measured = await inkAt(page, spec, ['x'], [...cols(10.0, 10.28), ...cols(11.37, 11.53)]);
  assert.ok(share(measured.slice(0, 60)) > 0.95, 'the measured x line is not solid before the gap');
  assert.equal(share(measured.slice(60)), 0, `the measured x line crosses the gap ${measured.slice(60).map(Number).join('')}`);
  // Only the filled x: nothing where the file has measured samples.
  const alone = await inkAt(page, spec, ['x filled'], cols(10.0, 10.28));
  assert.equal(share(alone), 0, 'filled samples drawn where the file has measured ones');
  // Both x series (the y scale of the whole x, so the line is nearly level in the gap): in the
  // gap a dashed line, columns with ink and without.
  const both = await inkAt(page, spec, ['x', 'x filled'], cols(11.37, 11.53));
  const dashed = share(both);
  assert.ok(dashed > 0.2 && dashed < 0.9, `the filled x line is not dashed in the gap (ink in ${(dashed * 100).toFixed(0)} % of the columns)`);
  await inkAt(page, spec, legend, []); // every series back
  const card = page.locator(`.plot-card[data-group="derived:${spec}"]`);
  await card.screenshot({ path: join(ctx.artifacts, 'frames-filled-card.png') });
  await page.evaluate(() => window.viewer.setRange(10.8, 12.2));
  await page.waitForFunction(() => Math.abs((window.viewer.state().range?.[0] ?? 0) - 10.8) < 0.01);
  await card.screenshot({ path: join(ctx.artifacts, 'frames-filled-card-zoomed.png') });
  // The link keeps it.
  assert.ok(decodeURIComponent(await page.evaluate(() => window.viewer.link())).includes(`derived=${spec}`));
  noProblems(page);
});

// Seeks and waits until the view has drawn that frame (two animation frames after the playhead).
async function seekDrawn(page, t) {
  await page.evaluate(async (t) => {
    window.viewer.seek(t);
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  }, t);
  return state(page);
}

// The 3D canvas' colour at client point p (the WebGL buffer is preserved: read through a 2D copy).
const pixelAt = (page, p) =>
  page.evaluate(({ x, y }) => {
    const c = document.querySelector('.scene-canvas');
    const r = c.getBoundingClientRect();
    const k = c.width / r.width;
    const g = Object.assign(document.createElement('canvas'), { width: c.width, height: c.height }).getContext('2d');
    g.drawImage(c, 0, 0);
    return Array.from(g.getImageData(Math.round((x - r.left) * k), Math.round((y - r.top) * k), 1, 1).data.slice(0, 3));
  }, p);

const near = (a, b, px) => a && b && Math.hypot(a.x - b.x, a.y - b.y) <= px;

test('frames: the 3D view from the gimbal: the gimbal stays put, the aircraft is drawn at its pose relative to the gimbal (sixdof derive)', async (ctx) => {
  const page = await openPage(ctx);
  const times = [2, 6, 9.5, 14];
  // The lab: the gimbal rides its motion base across the screen.
  const lab = [];
  for (const t of times) {
    await seekDrawn(page, t);
    lab.push(await page.evaluate(() => window.viewer.screenPoint('b0')));
  }
  const moved = Math.max(...lab.map((p) => Math.hypot(p.x - lab[0].x, p.y - lab[0].y)));
  assert.ok(moved > 20, `the gimbal moves only ${moved.toFixed(1)} px in the lab: the test would prove nothing`);
  assert.ok((await page.evaluate(() => window.viewer.sceneStats().trailSegments)) > 0, 'no trails in the lab');

  assert.equal(await page.evaluate(() => window.viewer.setReferenceFrame('nobody')), false);
  assert.equal(await page.evaluate(() => window.viewer.setReferenceFrame('gimbal')), true);
  assert.equal((await state(page)).referenceFrame, 'gimbal');
  assert.equal(await page.$eval('#reference-frame', (s) => s.selectedOptions[0].textContent), 'gimbal');

  // The aircraft in the gimbal's frame, from the CLI: x, y, z of B in A's frame.
  const rel = cliDerive(ctx, DEMO, ['relative:gimbal:aircraft']);
  const spec = 'relative:gimbal:aircraft';
  let first = null;
  let colour = null;
  for (const t of times) {
    const s = await seekDrawn(page, t);
    const p = await page.evaluate(() => ({ gimbal: window.viewer.screenPoint('b0'), aircraft: window.viewer.screenPoint('b1'), origin: window.viewer.projectPoint([0, 0, 0]) }));
    const want = ['x', 'y', 'z'].map((c) => Number(rel[`${spec} ${c}`][s.index]));
    const projected = await page.evaluate((w) => window.viewer.projectPoint(w), want);
    first ??= p.gimbal;
    assert.ok(near(p.gimbal, first, 0.5), `t = ${t}: the gimbal moved on screen, ${JSON.stringify(p.gimbal)} vs ${JSON.stringify(first)}`);
    assert.ok(near(p.gimbal, p.origin, 0.5), `t = ${t}: the gimbal is not at the view's origin`);
    assert.ok(near(p.aircraft, projected, 1), `t = ${t}: aircraft drawn at ${JSON.stringify(p.aircraft)}, its relative pose projects to ${JSON.stringify(projected)}`);
    // What is drawn, not only where the API says: the gimbal's glyph stays under its point.
    const c = await pixelAt(page, p.gimbal);
    colour ??= c;
    assert.ok(c.every((v, k) => Math.abs(v - colour[k]) <= 24), `t = ${t}: the pixel at the gimbal is ${c}, was ${colour}`);
  }
  const bg = await pixelAt(page, { x: first.x, y: first.y - 300 });
  assert.ok(colour.some((v, k) => Math.abs(v - bg[k]) > 30), `the gimbal's pixel ${colour} is the background's ${bg}`);
  assert.ok((await page.evaluate(() => window.viewer.sceneStats().trailSegments)) > 0, 'no trails in a body frame');
  assert.equal(await page.isHidden('.reference-note'), true, 'a notice while the gimbal is tracked');
  await page.screenshot({ path: join(ctx.artifacts, 'frames-from-gimbal-1280x800.png') });

  // From the aircraft, in its gap (11.30 .. 11.597 s): its last pose is kept, and the view says so.
  assert.equal(await page.evaluate(() => window.viewer.setReferenceFrame('aircraft')), true);
  await seekDrawn(page, 11.45);
  const note = await page.textContent('.reference-note');
  assert.equal(await page.isVisible('.reference-note'), true, 'no notice with the reference untracked');
  assert.match(note, /aircraft, not tracked now: its last pose \(at 11\.297 s\) is kept/);
  const inGap = await page.evaluate(() => ({ aircraft: window.viewer.screenPoint('b1'), origin: window.viewer.projectPoint([0, 0, 0]) }));
  assert.ok(near(inGap.aircraft, inGap.origin, 0.5), 'the untracked reference is not at the origin of its last pose');
  await page.screenshot({ path: join(ctx.artifacts, 'frames-from-aircraft-in-gap-1280x800.png') });
  await seekDrawn(page, 12);
  assert.equal(await page.isHidden('.reference-note'), true, 'the notice stays once the aircraft is tracked');

  // The link keeps the frame; opening it shows the same view.
  const link = await page.evaluate(() => window.viewer.link());
  assert.match(link, /[#&]ref=aircraft(&|$)/);
  const here = await page.evaluate(() => window.viewer.screenPoint('b0'));
  const again = await ctx.browser.newContext({ viewport: { width: 1280, height: 800 } });
  try {
    const p2 = await again.newPage();
    await p2.goto(link);
    await waitState(p2, 'ready');
    await p2.waitForFunction(() => window.viewer.state().referenceFrame === 'aircraft' && Math.abs(window.viewer.state().time - 12) < 0.01);
    await p2.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const there = await p2.evaluate(() => window.viewer.screenPoint('b0'));
    assert.ok(near(here, there, 1.5), `the link shows the gimbal at ${JSON.stringify(there)}, the page at ${JSON.stringify(here)}`);
  } finally {
    await again.close();
  }

  // Back to the lab from the select.
  await page.selectOption('#reference-frame', '');
  assert.equal((await state(page)).referenceFrame, null);
  noProblems(page);
});

test('frames: from the 3D view, a click on two bodies adds their distance, and a body becomes the reference frame', async (ctx) => {
  const page = await openPage(ctx);
  await seekDrawn(page, 2);
  const clickItem = async (id) => {
    const p = await page.evaluate((i) => window.viewer.screenPoint(i), id);
    await page.mouse.move(p.x, p.y);
    await page.mouse.click(p.x, p.y);
    await page.waitForSelector('.pick-actions:not([hidden])');
    return page.evaluate(() => ({
      title: document.querySelector('.pick-title').textContent,
      actions: [...document.querySelectorAll('.pick-buttons button')].map((b) => [b.dataset.action, b.textContent]),
    }));
  };
  const first = await clickItem('b0');
  assert.deepEqual(first, { title: 'gimbal', actions: [['reference', 'Use as reference frame']] });
  const second = await clickItem('b1');
  assert.deepEqual(second, { title: 'aircraft', actions: [['distance', 'Distance gimbal – aircraft'], ['reference', 'Use as reference frame']] });
  await page.screenshot({ path: join(ctx.artifacts, 'frames-pick-popup-1280x800.png') });
  await page.click('.pick-buttons [data-action="distance"]');
  await page.waitForFunction(() => window.viewer.state().derived.includes('distance:gimbal:aircraft'));
  assert.equal(await page.isHidden('.pick-actions'), true);
  // The same numbers as the Add form's path: the CLI's distance.
  const d = await page.evaluate(async () => Array.from((await window.viewer.derive('distance:gimbal:aircraft')).values[0].slice(0, 600)));
  const cli = cliDerive(ctx, DEMO, ['distance:gimbal:aircraft'])['distance:gimbal:aircraft'].slice(0, 600).map(Number);
  assert.ok(d.every((v, i) => v === cli[i]), 'the distance added from the 3D view is not sixdof derive\'s');

  await clickItem('b0');
  await page.click('.pick-buttons [data-action="reference"]');
  assert.equal((await state(page)).referenceFrame, 'gimbal');
  const again = await clickItem('b1');
  assert.deepEqual(again.actions.map((a) => a[0]), ['distance', 'reference']);
  await page.click('.pick-close');
  assert.equal(await page.isHidden('.pick-actions'), true);
  noProblems(page);
});

test('frames: the Add form builds a gap-filled SPEC (method, longest gap) and plots it', async (ctx) => {
  const page = await openPage(ctx);
  await page.click('#tab-channels');
  await page.click('.derive-summary');
  await page.selectOption('.derive-form select >> nth=0', 'filled');
  const shown = page.locator('.derive-field:not([hidden])');
  assert.deepEqual(await shown.locator('.derive-label').allTextContents(), ['Kind', 'Of', 'Fill', 'Longest gap (s)']);
  await shown.nth(1).locator('select').selectOption({ label: 'aircraft' });
  await shown.nth(2).locator('select').selectOption('cubic');
  await shown.nth(3).locator('input').fill('0.3');
  assert.equal(await page.textContent('.derive-spec'), 'filled:aircraft:cubic:0.3');
  await page.click('.derive-actions button[type=submit]');
  await page.waitForFunction(() => window.viewer.state().derived.includes('filled:aircraft:cubic:0.3'), null, { timeout: 20_000 });
  const legends = (id) => page.$$eval(`.plot-card[data-group="${id}"] .legend-label`, (e) => e.map((x) => x.textContent));
  const cubic = [...(await legends('derived:filled:aircraft:cubic:0.3')), ...(await legends('derived:filled:aircraft:cubic:0.3#angles'))];
  assert.equal(cubic.filter((l) => l.endsWith(' filled')).length, 6);
  noProblems(page);
});

// ---- The view and the trails in a reference frame, against the files' own rows ----

const SKELETON = 'tests/data/measurement/walk_01_s_Walker.tsv';

// A TSV's header row (the one starting Frame) and its data rows as numbers (empty fields NaN).
function rowsOf(ctx, file) {
  const lines = readFileSync(join(ctx.root, file), 'latin1').split(/\r?\n/);
  const at = lines.findIndex((l) => l.startsWith('Frame\t'));
  const header = lines[at].split('\t');
  const rows = lines.slice(at + 1).filter(Boolean).map((l) => l.split('\t').map((v) => (v.trim() === '' ? NaN : Number(v))));
  return { header, rows };
}

// Pose readers from a file's row: { R (row-major 3x3), p } or null where a field is empty.
// 6D body: `<name> X` Y Z, then Rot[0..8] (column-major) after it. Segment: `<name> X` Y Z QX QY
// QZ QW (scalar last; normalised here), the columns after its name's (a skeleton export's header).
function bodyPoseOf(header, name) {
  const x = header.indexOf(`${name} X`);
  const rot = header.indexOf('Rot[0]', x);
  return (row) => {
    const r = row.slice(rot, rot + 9);
    const p = row.slice(x, x + 3);
    if (![...r, ...p].every(Number.isFinite)) return null;
    return { R: [[r[0], r[3], r[6]], [r[1], r[4], r[7]], [r[2], r[5], r[8]]], p };
  };
}
function segmentPoseOf(header, name) {
  const x = header.indexOf(name) + 1;
  assert.ok(x > 0 && header[x] === 'X' && header[x + 6] === 'QW', `${name}: not X Y Z QX QY QZ QW`);
  return (row) => {
    const p = row.slice(x, x + 3);
    const [a, b, c, w] = row.slice(x + 3, x + 7);
    const n = Math.hypot(a, b, c, w);
    if (![...p, a, b, c, w].every(Number.isFinite) || !(n > 0)) return null;
    const [qx, qy, qz, qw] = [a / n, b / n, c / n, w / n];
    const R = [
      [1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
      [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
      [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)],
    ];
    return { R, p };
  };
}
// R_A^T (p - p_A).
const inFrame = (A, p) => [0, 1, 2].map((c) => A.R[0][c] * (p[0] - A.p[0]) + A.R[1][c] * (p[1] - A.p[1]) + A.R[2][c] * (p[2] - A.p[2]));

async function openSkeleton(ctx, path = join(ctx.root, SKELETON)) {
  const page = await openPage(ctx);
  await page.setInputFiles('#file-input', path);
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && window.viewer.summary()?.kind === 'skeleton', null, { timeout: 30_000 });
  return page;
}

test('frames: a skeleton segment as the reference frame: it stays put, another segment lands at its pose relative to it (the file\'s rows), the link keeps it', async (ctx) => {
  const page = await openSkeleton(ctx);
  const { header, rows } = rowsOf(ctx, SKELETON);
  const names = header.filter((h, k) => header[k + 1] === 'X' && header[k + 7] === 'QW');
  assert.equal(names.length, 21);
  // The Frame select lists the segments, by name, in file order.
  const options = await page.$$eval('#reference-frame option', (o) => o.map((x) => x.textContent));
  assert.deepEqual(options, ['lab', ...names]);
  const id = (name) => `s${names.indexOf(name)}`;
  const hips = segmentPoseOf(header, 'Hips');
  const hand = segmentPoseOf(header, 'LeftHand');
  const times = [0.1, 0.36, 0.62, 0.9];
  const lab = [];
  for (const t of times) {
    await seekDrawn(page, t);
    lab.push(await page.evaluate((i) => window.viewer.screenPoint(i), id('Hips')));
  }
  const moved = Math.max(...lab.map((p) => Math.hypot(p.x - lab[0].x, p.y - lab[0].y)));
  assert.ok(moved > 20, `Hips move only ${moved.toFixed(1)} px in the lab: the test would prove nothing`);

  await page.selectOption('#reference-frame', { label: 'Hips' });
  assert.equal((await state(page)).referenceFrame, 'Hips');
  assert.equal(await page.evaluate(() => window.viewer.setReferenceFrame('LeftFoot')), true);
  assert.equal(await page.$eval('#reference-frame', (s) => s.selectedOptions[0].textContent), 'LeftFoot');
  assert.equal(await page.evaluate(() => window.viewer.setReferenceFrame('Hips')), true);
  let first = null;
  for (const t of times) {
    const s = await seekDrawn(page, t);
    const row = rows[s.index];
    assert.ok(Math.abs(row[1] - s.time) < 1e-9, `row ${s.index} is not at ${s.time} s`);
    const p = await page.evaluate((ids) => ids.map((i) => window.viewer.screenPoint(i)), [id('Hips'), id('LeftHand')]);
    first ??= p[0];
    assert.ok(near(p[0], first, 0.5), `t = ${t}: Hips moved on screen, ${JSON.stringify(p[0])} vs ${JSON.stringify(first)}`);
    nearPx(p[0], await projected(page, [0, 0, 0]), `t = ${t}: Hips at the view's origin`, 1);
    const want = inFrame(hips(row), hand(row).p);
    nearPx(p[1], await projected(page, want), `t = ${t}: LeftHand at R_Hips^T (p_LeftHand - p_Hips) = ${want.map((v) => v.toFixed(1))}`, 1);
  }
  assert.equal(await page.isHidden('.reference-note'), true, 'a notice while Hips are tracked');
  await page.screenshot({ path: join(ctx.artifacts, 'frames-skeleton-from-hips-1280x800.png') });
  const link = await page.evaluate(() => window.viewer.link());
  assert.match(link, /[#&]ref=Hips(&|$)/);
  noProblems(page);
});

test('frames: an untracked reference segment keeps its last pose, with the notice; nothing is drawn before its first', async (ctx) => {
  // The skeleton file with Hips' quaternion emptied at frames 1-3 and 20-24 (rows 0-2, 19-23).
  const text = readFileSync(join(ctx.root, SKELETON), 'latin1').split('\r\n');
  const at = text.findIndex((l) => l.startsWith('Frame\t'));
  const q = text[at].split('\t').indexOf('Hips') + 4; // QX
  for (const r of [0, 1, 2, 19, 20, 21, 22, 23]) {
    const f = text[at + 1 + r].split('\t');
    f.fill('', q, q + 4);
    text[at + 1 + r] = f.join('\t');
  }
  const dir = mkdtempSync(join(tmpdir(), 'frames-'));
  const file = join(dir, 'walk_01_s_Walker.tsv');
  writeFileSync(file, text.join('\r\n'), 'latin1');
  let page;
  try {
    page = await openSkeleton(ctx, file);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  const { header, rows } = rowsOf(ctx, SKELETON);
  const names = header.filter((h, k) => header[k + 1] === 'X' && header[k + 7] === 'QW');
  const hips = segmentPoseOf(header, 'Hips');
  const hand = segmentPoseOf(header, 'LeftHand');
  assert.equal(await page.evaluate(() => window.viewer.setReferenceFrame('Hips')), true);
  await seekDrawn(page, 0.02);
  assert.match(await page.textContent('.reference-note'), /Hips, which is not tracked yet at this time: nothing is drawn/);
  assert.equal(await page.evaluate((i) => window.viewer.screenPoint(i), `s${names.indexOf('LeftHand')}`), null, 'LeftHand drawn before Hips were tracked');
  const s = await seekDrawn(page, 0.42); // frame 22: Hips last tracked at frame 19 (0.36 s)
  assert.equal(s.index, 21);
  assert.match(await page.textContent('.reference-note'), /Seen from Hips, not tracked now: its last pose \(at 0\.360 s\) is kept/);
  const want = inFrame(hips(rows[18]), hand(rows[21]).p);
  nearPx(await page.evaluate((i) => window.viewer.screenPoint(i), `s${names.indexOf('LeftHand')}`), await projected(page, want), 'LeftHand against the last pose of Hips', 1);
  await seekDrawn(page, 0.6);
  assert.equal(await page.isHidden('.reference-note'), true, 'the notice stays once Hips are tracked');
  noProblems(page);
});

test('frames: trails in a body\'s frame: each sample in the reference pose at its own time (the file\'s rows), gaps where the reference is untracked', async (ctx) => {
  const page = await openPage(ctx);
  await page.$eval('#trail', (el) => {
    el.value = '10';
    el.dispatchEvent(new Event('input'));
  });
  const { header, rows } = rowsOf(ctx, DEMO);
  const gimbal = bodyPoseOf(header, 'gimbal');
  const aircraft = bodyPoseOf(header, 'aircraft');
  const paths = () => page.evaluate(() => ({ b0: window.viewer.trailPath('b0'), b1: window.viewer.trailPath('b1') }));

  // The lab: the lab path, and the file's positions.
  await seekDrawn(page, 9.5);
  let p = await paths();
  assert.equal(p.b1.relative, false);
  const x = header.indexOf('aircraft X');
  for (const s of p.b1.segments.slice(0, 20)) assert.deepEqual(s.from, rows[s.j0].slice(x, x + 3));

  // From the gimbal: the aircraft's path relative to the gimbal, sample by sample.
  assert.equal(await page.evaluate(() => window.viewer.setReferenceFrame('gimbal')), true);
  const check = async (t, refPose, itemPose, item) => {
    await seekDrawn(page, t);
    const path = (await paths())[item];
    assert.equal(path.relative, true);
    assert.ok(path.segments.length > 200, `${item} at ${t} s: ${path.segments.length} segments`);
    assert.ok(path.segments.at(-1).t1 > t - 0.05 && path.segments[0].t0 < t - 9.9 + 0.05, `${item} at ${t} s: the trail spans ${path.segments[0].t0} .. ${path.segments.at(-1).t1}`);
    let worst = 0;
    for (const s of path.segments) {
      for (const [j, got, drawn] of [[s.j0, s.from, s.drawnFrom], [s.j1, s.to, s.drawnTo]]) {
        const A = refPose(rows[j]);
        assert.ok(A, `${item}: a trail sample at ${rows[j][1]} s where the reference is untracked`);
        const want = inFrame(A, itemPose(rows[j]).p);
        worst = Math.max(worst, ...want.map((v, c) => Math.abs(v - got[c])));
        assert.deepEqual(drawn, got.map(Math.fround), 'the buffer is not the computed point in Float32');
      }
    }
    assert.ok(worst <= 1e-6, `${item} at ${t} s: a trail vertex ${worst} mm from R_A(t_i)^T (p_B(t_i) - p_A(t_i))`);
    return path;
  };
  await check(13, gimbal, aircraft, 'b1');
  p = await paths();
  assert.equal(p.b0?.segments.length ?? 0, 0, 'the reference\'s own trail is drawn in its frame');
  await page.screenshot({ path: join(ctx.artifacts, 'frames-trails-from-gimbal-1280x800.png') });
  // The relative path is some 40 mm across, inside the aircraft's glyph: closer, without the glyph.
  assert.equal(await page.evaluate(() => window.viewer.setGlyph('aircraft', 'none')), true);
  await page.selectOption('#follow', 'b1');
  const box = await page.locator('.scene-canvas').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let k = 0; k < 12; k++) await page.mouse.wheel(0, -300);
  await seekDrawn(page, 13);
  await page.screenshot({ path: join(ctx.artifacts, 'frames-trails-from-gimbal-close-1280x800.png') });
  // What is drawn: the aircraft's colour under the newest trail vertices, as projected here.
  const recent = (await paths()).b1.segments.slice(-40, -1);
  let inked = 0;
  for (const s of recent) {
    const [r, g, b] = await pixelAt(page, await projected(page, s.to));
    if (r > 90 && r > b + 40) inked++;
  }
  assert.ok(inked >= 0.8 * recent.length, `the aircraft's trail colour under ${inked} of ${recent.length} of its newest vertices`);
  await page.selectOption('#follow', '');

  // From the aircraft, over its gap (11.30 .. 11.597 s): the gimbal's trail has a gap there.
  assert.equal(await page.evaluate(() => window.viewer.setReferenceFrame('aircraft')), true);
  const path = await check(12.5, aircraft, gimbal, 'b0');
  const inGap = path.segments.filter((s) => s.t1 > 11.3 && s.t0 < 11.597);
  assert.deepEqual(inGap, [], 'trail segments drawn where the reference is untracked');
  const around = path.segments.filter((s) => (s.t1 > 11.0 && s.t1 < 11.3) || (s.t0 > 11.597 && s.t0 < 11.9));
  assert.ok(around.length > 10, 'no trail either side of the gap');
  await page.screenshot({ path: join(ctx.artifacts, 'frames-trails-from-aircraft-gap-1280x800.png') });

  noProblems(page);
});

test('frames: in a measurement, the Frame select lists the bodies then the skeleton\'s segments; from Hips, a marker of another file and its trail are where the files\' rows put them', async (ctx) => {
  const page = await openPage(ctx);
  const dir = join(ctx.root, 'tests/data/measurement');
  await page.setInputFiles('#file-input', ['walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_s_Walker.tsv'].map((f) => join(dir, f)));
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && window.viewer.summary()?.files?.length === 3, null, { timeout: 30_000 });
  const skel = rowsOf(ctx, SKELETON);
  const markers = rowsOf(ctx, 'tests/data/measurement/walk_01.tsv');
  const segNames = skel.header.filter((h, k) => skel.header[k + 1] === 'X' && skel.header[k + 7] === 'QW');
  const options = await page.$$eval('#reference-frame option', (o) => o.map((x) => x.textContent));
  assert.deepEqual(options, ['lab', 'Pelvis cluster', 'Headband', ...segNames]);
  assert.equal(await page.evaluate(() => window.viewer.setReferenceFrame('Hips')), true);
  assert.equal((await state(page)).referenceFrame, 'Hips');
  // The walk's many markers open with 0.5 s trails; a 3 s trail holds every sample so far.
  await page.evaluate(() => {
    const t = document.querySelector('#trail');
    t.value = '3';
    t.dispatchEvent(new Event('input'));
  });
  const hips = segmentPoseOf(skel.header, 'Hips');
  const x = markers.header.indexOf('HeadFront X');
  const byTime = new Map(skel.rows.map((r) => [r[1], r]));
  for (const t of [0.3, 0.8]) {
    const s = await seekDrawn(page, t);
    const row = markers.rows[s.index];
    const want = inFrame(hips(byTime.get(row[1])), row.slice(x, x + 3));
    nearPx(await page.evaluate(() => window.viewer.screenPoint('m0')), await projected(page, want), `t = ${t}: HeadFront in Hips' frame`, 1);
    const path = await page.evaluate(() => window.viewer.trailPath('m0'));
    assert.equal(path.relative, true);
    assert.ok(path.segments.length >= Math.round(t * 50) - 2, `t = ${t}: ${path.segments.length} trail segments`);
    let worst = 0;
    for (const seg of path.segments) {
      for (const [j, got] of [[seg.j0, seg.from], [seg.j1, seg.to]]) {
        const m = markers.rows[j];
        const w = inFrame(hips(byTime.get(m[1])), m.slice(x, x + 3));
        worst = Math.max(worst, ...w.map((v, c) => Math.abs(v - got[c])));
      }
    }
    assert.ok(worst <= 1e-6, `t = ${t}: a trail vertex ${worst} mm from R_Hips(t_i)^T (p(t_i) - p_Hips(t_i))`);
  }
  await page.screenshot({ path: join(ctx.artifacts, 'frames-measurement-from-hips-1280x800.png') });
  assert.match(await page.evaluate(() => window.viewer.link()), /[#&]ref=Hips(&|$)/);
  noProblems(page);
});

test('frames: a link with a segment as the reference frame (ref=Hips) reopens the view from it', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  await context.route('**/hosted/**', (r) => r.fulfill({ status: 200, body: readFileSync(join(ctx.root, SKELETON)), contentType: 'text/tab-separated-values' }));
  const open = async (url) => {
    const page = await context.newPage();
    page.problems = [];
    page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
    page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && page.problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
    await page.goto(url);
    await page.waitForFunction(() => document.body.dataset.state === 'ready' && window.viewer.summary()?.kind === 'skeleton', null, { timeout: 30_000 });
    return page;
  };
  const page = await open(`${ctx.baseUrl}?url=hosted/walk_01_s_Walker.tsv`);
  assert.equal(await page.evaluate(() => window.viewer.setReferenceFrame('Hips')), true);
  const s = await seekDrawn(page, 0.5);
  const here = await page.evaluate(() => window.viewer.screenPoint('s8'));
  const link = await page.evaluate(() => window.viewer.link());
  assert.match(link, /[#&]ref=Hips(&|$)/);
  const again = await open(link);
  await again.waitForFunction((t) => window.viewer.state().referenceFrame === 'Hips' && Math.abs(window.viewer.state().time - t) < 1e-6, s.time);
  await again.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  assert.equal(await again.$eval('#reference-frame', (e) => e.selectedOptions[0].textContent), 'Hips');
  const there = await again.evaluate(() => window.viewer.screenPoint('s8'));
  assert.ok(near(here, there, 1.5), `the link draws LeftHand at ${JSON.stringify(there)}, the page at ${JSON.stringify(here)}`);
  noProblems(page);
  noProblems(again);
});
