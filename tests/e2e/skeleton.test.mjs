// Skeletons and force plates in the 3D view, one file open at a time: a segment's and a centre of
// pressure's screen position at a known frame against the projection of the file's own values
// (read here from the TSV text, transformed as the fixtures' README says), and screenshots.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import * as THREE from 'three';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const SKELETON = 'tests/data/measurement/walk_01_s_Walker.tsv';
const FORCE = 'tests/data/measurement/walk_01_f_1.tsv';

async function openFile(ctx, file, kind, { width = 1280, height = 760 } = {}) {
  const context = await ctx.browser.newContext({ viewport: { width, height } });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && page.problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  page.on('console', (m) => m.type() === 'error' && page.problems.push(`console.error: ${m.text()}`));
  await page.goto(ctx.baseUrl);
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  await page.setInputFiles('#file-input', join(ctx.root, file));
  await page.waitForFunction((k) => document.body.dataset.state === 'ready' && window.viewer.summary()?.kind === k, kind, { timeout: 30_000 });
  return page;
}

// The TSV's key lines as { KEY: [values] } and its data rows as arrays of strings, with the header.
function readTsv(ctx, file) {
  const lines = readFileSync(join(ctx.root, file), 'latin1').split(/\r?\n/).filter((l) => l !== '');
  const start = lines.findIndex((l) => /^(Frame|SAMPLE)\t/.test(l));
  const keys = Object.fromEntries(lines.slice(0, start).map((l) => l.split('\t')).map(([k, ...v]) => [k, v]));
  return { keys, header: lines[start].split('\t'), rows: lines.slice(start + 1).map((l) => l.split('\t')) };
}

// Seeks to `seconds` and waits for the frame to be drawn; the state after.
async function seek(page, seconds) {
  await page.evaluate((t) => window.viewer.seek(t), seconds);
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  return page.evaluate(() => window.viewer.state());
}

// Where the page's camera (state().camera, the view's 40° perspective with Z up, shifted below
// its toolbar) draws lab point p, in client pixels.
async function project(page, p) {
  const { camera: pose } = await page.evaluate(() => window.viewer.state());
  const rect = await page.evaluate(() => {
    const r = document.querySelector('.scene-canvas').getBoundingClientRect();
    const bar = document.querySelector('#viewport .view-tools');
    const pad = bar ? Math.min(r.height * 0.25, bar.offsetTop + bar.offsetHeight) : 0;
    return { left: r.left, top: r.top, width: r.width, height: r.height, pad };
  });
  // The view's frame: a view offset into a frame taller by the toolbar's height (scene/view.js).
  const { width: w, height: h, pad } = rect;
  const camera = new THREE.PerspectiveCamera(40, w / (h + pad), 1, 1e7);
  camera.setViewOffset(w, h + pad, 0, 0, w, h);
  camera.up.set(0, 0, 1);
  camera.position.fromArray(pose.position);
  camera.lookAt(new THREE.Vector3().fromArray(pose.target));
  camera.updateMatrixWorld();
  const v = new THREE.Vector3(...p).project(camera);
  return { x: rect.left + ((v.x + 1) / 2) * rect.width, y: rect.top + ((1 - v.y) / 2) * rect.height };
}

function assertNear(got, want, what, px = 1.5) {
  assert.ok(got, `${what}: not drawn`);
  const d = Math.hypot(got.x - want.x, got.y - want.y);
  const xy = (p) => `${p.x.toFixed(1)}, ${p.y.toFixed(1)}`;
  assert.ok(d <= px, `${what}: drawn at ${xy(got)}, the file's value projects to ${xy(want)} (${d.toFixed(2)} px)`);
}

// The rows of the Info tab's section titled `title`, as cell texts.
async function infoRows(page, title) {
  await page.click('#tab-info');
  return page.$$eval('#panel-info .info-section', (sections, t) => {
    const s = sections.find((x) => x.querySelector('h3')?.textContent === t);
    return s ? [...s.querySelectorAll('tbody tr')].map((tr) => [...tr.children].map((td) => td.textContent)) : [];
  }, title);
}

async function shoot(page, ctx, name) {
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  await page.waitForTimeout(250);
  await page.screenshot({ path: join(ctx.artifacts, name) });
}

test('skeleton: segments drawn at the file position of each frame, listed, followed; screenshot', async (ctx) => {
  const page = await openFile(ctx, SKELETON, 'skeleton');
  const { header, rows } = readTsv(ctx, SKELETON);
  const s = await page.evaluate(() => window.viewer.summary());
  const names = header.filter((h, k) => k > 1 && h !== '' && !['X', 'Y', 'Z', 'QX', 'QY', 'QZ', 'QW'].includes(h));
  assert.deepEqual(s.items.map((it) => it.name), names, 'one item per segment, no channel items');
  assert.equal(await page.evaluate(() => document.body.classList.contains('no-3d')), false, 'no 3D view for a skeleton');
  const foot = names.indexOf('LeftFoot');
  const col = header.indexOf('LeftFoot') + 1; // the name's own column is empty in data rows
  for (const t of [0.2, 0.56]) {
    const st = await seek(page, t);
    const row = rows[st.index];
    assert.equal(Number(row[1]), t, `seeking ${t} s reached row time ${row[1]}`);
    const want = await project(page, [row[col], row[col + 1], row[col + 2]].map(Number));
    assertNear(await page.evaluate((id) => window.viewer.screenPoint(id), `s${foot}`), want, `LeftFoot at ${t} s`);
  }
  // Pointing at a segment names it; a click plots it (LeftFoot is not among the first plotted).
  assert.equal((await page.evaluate(() => window.viewer.state().visible.LeftFoot)).position, false);
  const at = await page.evaluate((id) => window.viewer.screenPoint(id), `s${foot}`);
  await page.mouse.move(at.x, at.y);
  await page.locator('.scene-tip').waitFor({ state: 'visible', timeout: 5000 });
  assert.equal(await page.textContent('.scene-tip strong'), 'LeftFoot');
  await page.mouse.click(at.x, at.y);
  await page.waitForFunction(() => window.viewer.state().visible.LeftFoot.position === true, null, { timeout: 5000 });
  // Follow lists the segments; following one keeps it where it was on screen as it moves.
  const options = await page.$$eval('#follow option', (os) => os.map((o) => o.textContent));
  assert.ok(options.includes('LeftFoot') && options.includes('Head'), `Follow lists ${options.join(', ')}`);
  await page.selectOption('#follow', { label: 'Hips' });
  const hips = header.indexOf('Hips') + 1;
  const seen = [];
  for (const t of [0.1, 0.8]) {
    const st = await seek(page, t);
    const want = rows[st.index].slice(hips, hips + 3).map(Number);
    st.camera.target.forEach((v, k) => assert.ok(Math.abs(v - want[k]) < 0.1, `the camera follows Hips at ${t} s: ${st.camera.target} for ${want}`));
    seen.push(await page.evaluate(() => window.viewer.screenPoint('s0')));
  }
  assertNear(seen[1], seen[0], 'followed Hips stays put on screen');
  await page.selectOption('#follow', { label: '—' });
  // The Info tab lists the segments with their parents.
  const info = await infoRows(page, 'Skeleton segments');
  assert.deepEqual(info.find((r) => r[0] === 'LeftFoot').slice(0, 2), ['LeftFoot', 'LeftLeg']);
  assert.deepEqual(info.find((r) => r[0] === 'Hips').slice(0, 2), ['Hips', '—']);
  assert.equal(info.length, names.length);
  await page.click('#tab-plots');
  await page.dblclick('.scene-canvas'); // the home view again
  await seek(page, 0.4);
  await shoot(page, ctx, 'skeleton-walker.png');
  assert.deepEqual(page.problems, []);
});

test('force plate: the arrow starts at the centre of pressure in the lab, none while unloaded; screenshot', async (ctx) => {
  const page = await openFile(ctx, FORCE, 'force');
  const { keys, header, rows } = readTsv(ctx, FORCE);
  const corner = (n) => ['X', 'Y', 'Z'].map((a) => Number(keys[`FORCE_PLATE_CORNER_${n}_${a}`][0]));
  const [c0, c1, c2, c3] = ['POSX_POSY', 'NEGX_POSY', 'NEGX_NEGY', 'POSX_NEGY'].map(corner).map((c) => new THREE.Vector3(...c));
  const centre = c0.clone().add(c1).add(c2).add(c3).multiplyScalar(0.25);
  const x = c0.clone().add(c3).sub(c1).sub(c2).normalize();
  const y = c0.clone().add(c1).sub(c2).sub(c3).normalize();
  assert.match(keys.DESCRIPTION[0], /local/, 'the fixture is in plate coordinates');
  const [cx, cy, fz] = ['COP_X', 'COP_Y', 'Force_Z'].map((n) => header.indexOf(n));
  const s = await page.evaluate(() => window.viewer.summary());
  assert.deepEqual(s.items.map((it) => it.name), ['Force-plate 1']);
  const legend = await page.$eval('.force-legend', (e) => e.textContent);
  assert.match(legend, /^Force arrows: [\d.]+ N per mm$/);
  for (const t of [0.3, 0.5]) {
    const st = await seek(page, t);
    const row = rows[st.index];
    assert.ok(Math.abs(Number(row[1]) - t) < 1e-9, `seeking ${t} s reached sample time ${row[1]}`);
    assert.ok(Number(row[fz]) > 100, `the foot is on the plate at ${t} s`);
    const cop = centre.clone().addScaledVector(x, Number(row[cx])).addScaledVector(y, Number(row[cy]));
    assertNear(await page.evaluate(() => window.viewer.screenPoint('p0')), await project(page, cop.toArray()), `COP at ${t} s`);
  }
  const info = await infoRows(page, 'Force plates');
  assert.deepEqual(info.map((r) => r.slice(0, 4)), [['Force-plate 1', 'Kistler 9281E', '600 × 400 mm', 'plate (local)']]);
  // Unloaded at 0 N (noise of a few tenths); loaded from 0.10 s to 0.72 s of 1 s: 62 %.
  assert.match(info[0][4], /^6[12]\.\d%unloaded -?0\.\d\u00a0N$/);
  await page.click('#tab-plots');
  // A click on the arrow's foot plots the plate's force.
  await page.evaluate(() => window.viewer.setVisible('Force-plate 1', 'force', false));
  const at = await page.evaluate(() => window.viewer.screenPoint('p0'));
  await page.mouse.click(at.x, at.y);
  await page.waitForFunction(() => window.viewer.state().visible['Force-plate 1'].force === true, null, { timeout: 5000 });
  await seek(page, 0.02); // before heel strike: noise only
  assert.equal(await page.evaluate(() => window.viewer.screenPoint('p0')), null, 'an arrow while the plate is unloaded');
  await seek(page, 0.4);
  // The centre of pressure's path since heel strike (0.10 s), placed in the lab from plate axes:
  // on the plate, on the floor.
  const path = await page.evaluate(() => window.viewer.trailPath('p0'));
  assert.ok(path.segments.length > 5 && path.segments.every((g) => g.t0 >= 0.1), `path ${path.segments.length} segments`);
  for (const p of path.segments.flatMap((g) => [g.from, g.to])) {
    assert.ok(p[0] >= 0 && p[0] <= 600 && Math.abs(p[1]) <= 200 && Math.abs(p[2]) < 1e-6, `a path point ${p} off the plate`);
  }
  await shoot(page, ctx, 'force-plate-1.png');
  assert.deepEqual(page.problems, []);
});
