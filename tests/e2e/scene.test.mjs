// The 3D view in a real browser: marker trails and colours by name group, a mesh attached to a
// body by a mesh= link (tests/data/meshes/), follow + Top + wheel + step keeping the camera's up,
// and a second open compiling no shader. Screenshots in tests/artifacts/ for a human to look at.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { usePngDecoder } from './png.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const MESH = 'tests/data/meshes/cube-600mm.stl';

async function openPage(ctx, { width = 1280, height = 720, hash = '' } = {}) {
  // Service workers blocked: the page's worker would fetch the fixtures past page.route.
  const context = await ctx.browser.newContext({ viewport: { width, height }, serviceWorkers: 'block' });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  page.problems = problems;
  ctx.cleanup = () => context.close();
  // Fixtures outside the built site, served at /__fixtures/ (the page fetches them like any URL).
  await page.route('**/__fixtures/**', (r) => r.fulfill({ body: readFileSync(join(ctx.root, 'tests/data', r.request().url().split('/__fixtures/')[1])) }));
  await page.goto(ctx.baseUrl + hash);
  await ready(page);
  return page;
}

const ready = (page) => page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 60_000 });

// A 3D export: markers in groups by name (L_, R_, Head, and one alone) moving on circles.
function markerFile(dir) {
  const names = ['L_KNEE', 'L_ANKLE', 'R_KNEE', 'R_ANKLE', 'HeadFront', 'HeadBack', 'Wand'];
  const frames = 300;
  const rows = [
    `NO_OF_FRAMES\t${frames}`, 'NO_OF_CAMERAS\t7', `NO_OF_MARKERS\t${names.length}`, 'FREQUENCY\t100', 'NO_OF_ANALOG\t0',
    'ANALOG_FREQUENCY\t0', 'DESCRIPTION\t--', 'TIME_STAMP\t2016-09-06, 20:16:48\t13033.15494344', 'DATA_INCLUDED\t3D',
    `MARKER_NAMES\t${names.join('\t')}`, ['Frame', 'Time', ...names.flatMap((n) => [`${n} X`, `${n} Y`, `${n} Z`])].join('\t'),
  ];
  for (let f = 0; f < frames; f++) {
    const t = f / 100;
    const row = [f + 1, t.toFixed(5)];
    names.forEach((_, m) => {
      const a = t * 2 + m;
      row.push((Math.cos(a) * (400 + 60 * m)).toFixed(3), (Math.sin(a) * (400 + 60 * m)).toFixed(3), (300 + 120 * m).toFixed(3));
    });
    rows.push(row.join('\t'));
  }
  const file = join(dir, 'groups_3D.tsv');
  writeFileSync(file, rows.join('\r\n') + '\r\n');
  return file;
}

// Opens `file` through the file input; resolves once it is the open capture and ready.
async function openFile(page, file, frames) {
  await page.setInputFiles('#file-input', file);
  await page.waitForFunction((n) => document.body.dataset.state === 'ready' && window.viewer.summary()?.frames === n, frames, { timeout: 60_000 });
}

const setTrail = (page, s) =>
  page.evaluate((s) => {
    const t = document.querySelector('#trail');
    t.value = String(s);
    t.dispatchEvent(new Event('input'));
  }, s);

// The 3D canvas as a PNG screenshot (base64).
async function canvasPixels(page) {
  return (await page.locator('.scene-canvas').screenshot()).toString('base64');
}

// The share of pixels that differ (any channel by more than 24) between two screenshots in a
// square of half-side r around (cx, cy) (decoded by the browser); r null: the whole picture.
async function changed(page, a, b, cx, cy, r) {
  await usePngDecoder(page);
  return page.evaluate(
    async ({ a, b, cx, cy, r }) => {
      const [A, B] = [await window.decodePng(a), await window.decodePng(b)];
      if (r == null) [cx, cy, r] = [A.width >> 1, A.height >> 1, Math.max(A.width, A.height)];
      let n = 0;
      let diff = 0;
      for (let y = Math.max(0, cy - r); y < Math.min(A.height, cy + r); y++) {
        for (let x = Math.max(0, cx - r); x < Math.min(A.width, cx + r); x++) {
          const k = 4 * (y * A.width + x);
          n++;
          if ([0, 1, 2].some((q) => Math.abs(A.data[k + q] - B.data[k + q]) > 24)) diff++;
        }
      }
      return diff / n;
    },
    { a, b, cx, cy, r },
  );
}

test('scene: marker trails are drawn, and markers are coloured by name group', async (ctx) => {
  const log = (m) => process.env.SCENE_DEBUG && console.log('   ', m, new Date().toISOString());
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-scene-'));
  try {
    const page = await openPage(ctx);
    await openFile(page, markerFile(dir), 300);
    log('await openFile(page,');
    await page.evaluate(() => window.viewer.seek(2.5));
    await setTrail(page, 0);
    await page.waitForTimeout(200);
    const off = await page.evaluate(() => window.viewer.sceneStats());
    const before = await canvasPixels(page);
    log('const before = await');
    await setTrail(page, 2);
    await page.waitForTimeout(200);
    const on = await page.evaluate(() => window.viewer.sceneStats());
    const after = await canvasPixels(page);
    log('const after = await ');
    await page.screenshot({ path: join(ctx.artifacts, 'scene-marker-trails.png') });
    assert.equal(off.markers.trailSegments, 0, 'no trail with Trail off');
    // 7 markers, 2 s at 100 Hz each: every segment is within the per-marker budget.
    assert.ok(on.markers.trailSegments >= 7 * 100, `marker trail segments: ${on.markers.trailSegments}`);
    assert.equal(on.markers.trail.drawn, on.markers.trailSegments, 'segments in the buffers inside the window the shader draws');
    // Playing, a frame uploads the segments that came into the window and the partial ends, not
    // the whole buffer; after a jump back, nothing of the later window is drawn.
    await page.evaluate(() => window.viewer.play());
    await page.waitForTimeout(600);
    const playing = await page.evaluate(() => window.viewer.sceneStats());
    await page.evaluate(() => window.viewer.pause());
    assert.ok(playing.markers.trail.uploaded > 0 && playing.markers.trail.uploaded <= playing.markers.trail.slots / 4, `uploaded ${playing.markers.trail.uploaded} of ${playing.markers.trail.slots} segments in a frame`);
    await page.evaluate(() => window.viewer.seek(1.0));
    await page.waitForTimeout(200);
    const back = await page.evaluate(() => window.viewer.sceneStats());
    assert.ok(back.markers.trailSegments >= 7 * 90 && back.markers.trailSegments < on.markers.trailSegments, `after the jump back: ${back.markers.trailSegments} segments`);
    assert.equal(back.markers.trail.drawn, back.markers.trailSegments, 'after the jump back, segments drawn outside the trail');
    const share = await changed(page, before, after, 0, 0, null);
    log('const share = await ');
    assert.ok(share > 0.005, `the trails change the picture: ${(share * 100).toFixed(2)}%`);
    const c = on.markers.colors;
    const ids = await page.evaluate(() => Object.fromEntries(window.viewer.summary().items.map((it, j) => [it.name, `m${j}`])));
    assert.equal(c[ids.L_KNEE], c[ids.L_ANKLE], 'L_ markers share a colour');
    assert.equal(c[ids.HeadFront], c[ids.HeadBack], 'Head markers share a colour');
    assert.equal(new Set([c[ids.L_KNEE], c[ids.R_KNEE], c[ids.HeadFront], c[ids.Wand]]).size, 4, 'groups differ');
    // The followed marker is highlighted.
    await page.selectOption('#follow', ids.Wand);
    log('await page.selectOpt');
    await page.waitForTimeout(100);
    assert.equal((await page.evaluate(() => window.viewer.sceneStats())).markers.halos, 1, 'the followed marker has a halo');
    assert.deepEqual(page.problems, []);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('scene: a mesh=BODY:URL link draws the mesh at the body', async (ctx) => {
  let page = await openPage(ctx);
  const plain = await canvasPixels(page);
  const at = await page.evaluate(() => {
    const p = window.viewer.screenPoint('b0');
    const r = document.querySelector('.scene-canvas').getBoundingClientRect();
    return { x: Math.round(p.x - r.left), y: Math.round(p.y - r.top), name: window.viewer.summary().items[0].name };
  });
  await ctx.cleanup();
  page = await openPage(ctx, { hash: `#mesh=${encodeURIComponent(at.name)}:${ctx.baseUrl}__fixtures/meshes/cube-600mm.stl` });
  await page.waitForFunction(() => window.viewer.sceneStats()?.glyphs?.b0?.mesh === true, null, { timeout: 20_000 });
  await page.waitForTimeout(200);
  const meshed = await canvasPixels(page);
  await page.screenshot({ path: join(ctx.artifacts, 'scene-mesh.png') });
  const near = await changed(page, plain, meshed, at.x, at.y, 30);
  assert.ok(near > 0.3, `pixels changed near the body: ${(near * 100).toFixed(0)}%`);
  assert.ok(readFileSync(join(ctx.root, MESH)).length > 0);
  // An OBJ through the script surface, and a clear error for a file that is not a mesh.
  await page.evaluate((u) => window.viewer.attachMesh('b1', u), `${ctx.baseUrl}__fixtures/meshes/tetra-500mm.obj`);
  assert.equal((await page.evaluate(() => window.viewer.sceneStats())).glyphs.b1.mesh, true);
  const err = await page.evaluate((u) => window.viewer.attachMesh('b1', u).then(() => '', (e) => e.message), `${ctx.baseUrl}__fixtures/meshes/none.png`);
  assert.match(err, /none\.png.*not a mesh format/);
  assert.deepEqual(page.problems, []);
});

test('scene: follow + Top + wheel zoom + step keeps the camera up vector', async (ctx) => {
  const page = await openPage(ctx);
  await page.selectOption('#follow', 'b0');
  await page.click('[data-view="top"]');
  await page.waitForTimeout(100);
  const up0 = await page.evaluate(() => window.viewer.cameraUp());
  assert.ok(up0[0] > 0.99, `Top: X points up the screen (${up0})`);
  const box = await page.locator('.scene-canvas').boundingBox();
  // The wheel away from the followed body, then frames stepped: the view must not turn.
  await page.mouse.move(box.x + box.width * 0.15, box.y + box.height * 0.8);
  for (let k = 0; k < 6; k++) await page.mouse.wheel(0, -240);
  const ups = [];
  for (let k = 0; k < 20; k++) {
    await page.keyboard.press('ArrowRight');
    ups.push(await page.evaluate(() => window.viewer.cameraUp()));
  }
  await page.evaluate(() => window.viewer.seek(7.3));
  ups.push(await page.evaluate(() => window.viewer.cameraUp()));
  await page.screenshot({ path: join(ctx.artifacts, 'scene-follow-top.png') });
  for (const u of ups) {
    const dot = u[0] * up0[0] + u[1] * up0[1] + u[2] * up0[2];
    assert.ok(dot > 0.995, `up turned by ${((Math.acos(Math.min(1, dot)) * 180) / Math.PI).toFixed(1)} deg: ${u}`);
  }
  assert.deepEqual(page.problems, []);
});

// The demo's rows of `body` (X, Y, Z in mm) at the given frames, read from the file itself.
function demoPositions(root, body, frames) {
  const lines = readFileSync(join(root, 'public/demo/gimbal-aircraft_6D.tsv'), 'latin1').split('\r\n');
  const h = lines.findIndex((l) => l.startsWith('Frame\t'));
  const col = lines[h].split('\t').indexOf(`${body} X`);
  return frames.map((f) => lines[h + f].split('\t').slice(col, col + 3).map(Number));
}

test('scene: a body\'s trail is drawn through where the body was (wide lines, not instanced)', async (ctx) => {
  const page = await openPage(ctx);
  await page.evaluate(() => {
    const names = document.querySelector('#labels');
    if (names.checked) names.click();
    window.viewer.seek(9);
  });
  await setTrail(page, 0);
  await page.waitForTimeout(200);
  const before = await canvasPixels(page);
  await setTrail(page, 10);
  await page.waitForTimeout(200);
  const after = await canvasPixels(page);
  await page.screenshot({ path: join(ctx.artifacts, 'scene-body-trails.png') });
  const box = await page.locator('.scene-canvas').boundingBox();
  // Frames 1.0, 2.5 and 4.0 s before the playhead (frame 2701 at 9 s, 300 Hz), both bodies.
  for (const body of ['aircraft', 'gimbal']) {
    for (const [f, p] of [2401, 1951, 1501].map((f, k, all) => [f, demoPositions(ctx.root, body, all)[k]])) {
      const at = await page.evaluate((p) => window.viewer.projectPoint(p), p);
      assert.ok(at, `${body} at frame ${f} is in view`);
      const share = await changed(page, before, after, Math.round(at.x - box.x), Math.round(at.y - box.y), 3);
      assert.ok(share > 0.1, `${body}'s trail at frame ${f} (${at.x.toFixed(0)}, ${at.y.toFixed(0)}): ${(share * 100).toFixed(0)}% of the pixels changed`);
    }
  }
  const stats = await page.evaluate(() => window.viewer.sceneStats());
  assert.ok(stats.trailSegments > 0);
  // A column of slots for each of the two bodies, at most 240 segments and the two partial ends
  // each: no slots drawn for items that are not there.
  assert.ok(stats.trail.slots <= 2 * 242, `${stats.trail.slots} trail slots for 2 bodies`);
  assert.deepEqual(page.problems, []);
});

// Counts the shaders compiled from now on in window.__compiled.
const countCompiles = (page) =>
  page.evaluate(() => {
    window.__compiled = 0;
    const real = WebGL2RenderingContext.prototype.compileShader;
    WebGL2RenderingContext.prototype.compileShader = function (s) {
      window.__compiled++;
      return real.call(this, s);
    };
  });
const frames2 = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
const warmed = (page) => page.waitForFunction(() => window.viewer.sceneStats().warm, null, { timeout: 20_000 });

test("scene: a swarm's triads are lines in one draw call, the followed body's 3D arrows, and its first open compiles no shader", async (ctx) => {
  const page = await openPage(ctx);
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-e2e-swarm-'));
  const file = join(dir, 'swarm_6D.tsv');
  execFileSync(join(ctx.root, 'build/native/sixdof'), ['synth', '-o', file, '--bodies', '30', '--mb', '1']);
  const close = ctx.cleanup;
  ctx.cleanup = async () => {
    await close();
    rmSync(dir, { recursive: true, force: true });
  };
  await warmed(page);
  const ids = await page.evaluate(() => window.viewer.sceneStats().programIds);
  await countCompiles(page);
  await page.setInputFiles('#file-input', file);
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && window.viewer.summary()?.items.length === 30, null, { timeout: 30_000 });
  await page.evaluate(() => window.viewer.seek(0.5)); // the capture is 0.76 s long
  await frames2(page);
  const s = await page.evaluate(() => ({ compiled: window.__compiled, ...window.viewer.sceneStats() }));
  assert.equal(s.compiled, 0, `${s.compiled} shaders compiled by the swarm's open`);
  assert.deepEqual(s.programIds.filter((id) => !ids.includes(id)), [], 'new programs');
  assert.equal(s.triads.arrows, 0);
  assert.equal(s.triads.lines, 30);
  // A glyph a body, the lines and the rest of the scene: not a triad mesh a body besides.
  assert.ok(s.calls < 2 * 30, `${s.calls} draw calls for 30 bodies`);
  const name = (await page.evaluate(() => window.viewer.summary().items))[7].name;
  await page.selectOption('#follow', { label: name });
  await frames2(page);
  const f = await page.evaluate(() => window.viewer.sceneStats().triads);
  assert.deepEqual(f, { arrows: 1, lines: 29 }, `following ${name}`);
  await page.screenshot({ path: join(ctx.artifacts, 'swarm-triads-1280x720.png') });
  assert.deepEqual(page.problems, []);
});

// The names and grid ticks shown in the 3D view, and how many of them overlap a control or notice
// drawn over it (the toolbar's groups, the scale badge, the axes legend).
const namesUnderControls = (page) =>
  page.evaluate(() => {
    const box = (e) => e.getBoundingClientRect();
    const controls = [...document.querySelectorAll('.view-tools .seg, .view-tools .tool-field, .view-tools .tool-more, .scale-badge, .axes-legend')]
      .map(box)
      .filter((r) => r.width > 0 && r.height > 0);
    const view = box(document.querySelector('#viewport canvas'));
    const shown = [...document.querySelectorAll('.scene-label')].filter((e) => e.style.display !== 'none').map((e) => [e.textContent, box(e), e]);
    const hit = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    const ticks = shown.filter(([, , e]) => e.classList.contains('tick'));
    return {
      shown: shown.length,
      under: shown.filter(([, r]) => controls.some((c) => hit(r, c))).map(([t]) => t),
      // a grid tick over another name or letter, or cut by the view's edge
      crowded: ticks.filter(([, r, e]) => shown.some(([, q, f]) => f !== e && hit(r, q))).map(([t]) => t),
      cut: ticks.filter(([, r]) => r.left < view.left || r.top < view.top || r.right > view.right || r.bottom > view.bottom).map(([t]) => t),
    };
  });

test('scene: no name or grid tick shows half under the toolbar, the scale badge or the legend, and no tick over a name or cut by the edge, at any window size', async (ctx) => {
  const page = await openPage(ctx, { width: 1920, height: 1080 });
  await frames2(page);
  // Seen in screenshots of the demo: at 1920x1080 a "-500" tick under the scale badge; on a phone
  // the "500" tick under the axis letters Y and Z; on a tablet a "-500" cut by the bottom edge.
  for (const [width, height] of [[1920, 1080], [1280, 720], [390, 844], [1920, 1080]]) {
    await page.setViewportSize({ width, height });
    await page.waitForTimeout(200);
    await frames2(page);
    const r = await namesUnderControls(page);
    assert.ok(r.shown >= 4, `${width}x${height}: only ${r.shown} names and ticks shown`);
    assert.deepEqual(r.under, [], `${width}x${height}: shown under a control`);
    assert.deepEqual(r.crowded, [], `${width}x${height}: ticks over other names`);
    assert.deepEqual(r.cut, [], `${width}x${height}: ticks cut by the view's edge`);
  }
  assert.deepEqual(page.problems, []);
});

test("scene: two bodies side by side are both named, neither name over the other (the real two-body sample's gimbal and aircraft)", async (ctx) => {
  // Seen in a screenshot of the sample at 1024x768 and in presentation mode: the aircraft's name
  // lay over the gimbal's, which could not be read.
  const page = await openPage(ctx, { width: 1024, height: 768 });
  await openFile(page, join(ctx.root, 'tests/data/samples/synthetic-6d-two-bodies.tsv'), 3000);
  await page.evaluate(() => window.viewer.seek(1.5));
  const names = () =>
    page.evaluate(() =>
      [...document.querySelectorAll('.scene-label.body')]
        .filter((e) => e.style.display !== 'none')
        .map((e) => {
          const r = e.getBoundingClientRect();
          return { text: e.textContent, r: [r.left, r.top, r.right, r.bottom] };
        }),
    );
  const overlap = (a, b) => a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
  for (const present of [false, true]) {
    await page.evaluate((on) => window.viewer.setPresentation(on), present);
    await page.waitForTimeout(300);
    await frames2(page);
    const shown = await names();
    assert.deepEqual(shown.map((n) => n.text).sort(), ['rig0-gimbal 0', 'rig1-aircraft 1'], `presentation ${present}`);
    assert.ok(!overlap(shown[0].r, shown[1].r), `presentation ${present}: the names overlap: ${JSON.stringify(shown)}`);
    // Both still near their bodies: within four of their own heights above the body's point.
    for (const n of shown) {
      const at = await page.evaluate((id) => window.viewer.screenPoint(id), n.text.startsWith('rig0') ? 'b0' : 'b1');
      const h = n.r[3] - n.r[1];
      assert.ok(at && n.r[3] <= at.y + 1 && n.r[3] >= at.y - 4.5 * h - 30, `${n.text}: its name is ${at && at.y - n.r[3]} px above it`);
    }
  }
  await page.screenshot({ path: join(ctx.artifacts, 'two-bodies-names-1024x768.png') });
  assert.deepEqual(page.problems, []);
});

test('scene: no grid tick is drawn over a body (the walk_01 measurement at 1920x1080)', async (ctx) => {
  // Seen in a screenshot: the "Y mm" and "2000" ticks lay over the pelvis cluster's cube.
  const page = await openPage(ctx, { width: 1920, height: 1080 });
  const dir = join(ctx.root, 'tests/data/measurement');
  const set = ['walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_a.tsv', 'walk_01_f_1.tsv', 'walk_01_f_2.tsv', 'walk_01_s_Walker.tsv'];
  await page.setInputFiles('#file-input', set.map((f) => join(dir, f)));
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && window.viewer.summary()?.files?.length === 6, null, { timeout: 60_000 });
  await frames2(page);
  const r = await page.evaluate(() => {
    const ticks = [...document.querySelectorAll('.scene-label.tick')].filter((e) => e.style.display !== 'none').map((e) => [e.textContent, e.getBoundingClientRect()]);
    const bodies = ['f1.b0', 'f1.b1'].map((id) => window.viewer.screenPoint(id)).filter(Boolean); // the 6D file's (file 1)
    const near = (p, q) => p.x > q.left - 12 && p.x < q.right + 12 && p.y > q.top - 12 && p.y < q.bottom + 12;
    return { ticks: ticks.length, bodies: bodies.length, over: ticks.filter(([, q]) => bodies.some((p) => near(p, q))).map(([t]) => t) };
  });
  assert.equal(r.bodies, 2, 'both bodies on screen');
  assert.ok(r.ticks >= 3, `only ${r.ticks} ticks shown`);
  assert.deepEqual(r.over, [], 'ticks over a body');
  await page.screenshot({ path: join(ctx.artifacts, 'ticks-off-bodies-1920x1080.png') });
  assert.deepEqual(page.problems, []);
});

test("scene: a long body name is cut with an ellipsis, inside the view, on a phone and a laptop (names are text)", async (ctx) => {
  // Seen in a screenshot at 390x844: an 80-character name ran off both sides of the view.
  const long = '<img src=x onerror=alert(1)> gimbal with a very long name for the left-hand rig';
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-e2e-names-'));
  const file = join(dir, 'names_6D.tsv');
  const demo = readFileSync(join(ctx.root, 'public/demo/gimbal-aircraft_6D.tsv'), 'latin1');
  writeFileSync(file, demo.replace('BODY_NAMES\tgimbal\t', `BODY_NAMES\t${long}\t`).replace('\tgimbal X\t', `\t${long} X\t`), 'utf8');
  const page = await openPage(ctx, { width: 390, height: 844 });
  const close = ctx.cleanup;
  ctx.cleanup = async () => {
    await close();
    rmSync(dir, { recursive: true, force: true });
  };
  let dialogs = 0;
  page.on('dialog', (d) => {
    dialogs++;
    d.dismiss();
  });
  await openFile(page, file, 4800);
  await page.evaluate(() => window.viewer.seek(2));
  for (const [width, height] of [[390, 844], [1280, 800]]) {
    await page.setViewportSize({ width, height });
    await page.waitForTimeout(300);
    await frames2(page);
    const r = await page.evaluate((name) => {
      const e = [...document.querySelectorAll('.scene-label.body')].find((x) => x.textContent === name);
      const view = document.querySelector('#viewport canvas').getBoundingClientRect();
      const b = e.getBoundingClientRect();
      return { shown: e.style.display !== 'none', cut: e.scrollWidth > e.clientWidth, w: b.width, left: b.left - view.left, right: view.right - b.right, view: view.width };
    }, long);
    assert.ok(r.shown, `${width}x${height}: the name is not shown`);
    assert.ok(r.cut, `${width}x${height}: the name is not cut`);
    assert.ok(r.w <= 0.45 * r.view + 1, `${width}x${height}: ${r.w} px wide in a ${r.view} px view`);
    assert.ok(r.left >= 0 && r.right >= 0, `${width}x${height}: the name runs off the view (${r.left}, ${r.right})`);
    await page.screenshot({ path: join(ctx.artifacts, `long-name-${width}x${height}.png`) });
  }
  assert.equal(dialogs, 0, 'the name ran as HTML');
  assert.equal(await page.locator('img[src="x"]').count(), 0);
  assert.deepEqual(page.problems, []);
});

test('scene: on software WebGL (SwiftShader, as here) the view is drawn without multisampling', async (ctx) => {
  const page = await openPage(ctx);
  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    return gl.getParameter(gl.getExtension('WEBGL_debug_renderer_info').UNMASKED_RENDERER_WEBGL);
  });
  assert.match(renderer, /SwiftShader/, 'these tests run on software WebGL');
  const s = await page.evaluate(() => window.viewer.sceneStats());
  assert.equal(s.antialias, false);
  assert.ok(s.calls > 0, 'nothing drawn');
  assert.deepEqual(page.problems, []);
});

test('scene: a second open compiles no shader', async (ctx) => {
  const page = await openPage(ctx);
  await warmed(page);
  const first = await page.evaluate(() => window.viewer.sceneStats().programs);
  await countCompiles(page);
  await page.evaluate(() => window.viewer.load('./demo/gimbal-aircraft_6D.tsv'));
  await page.waitForTimeout(300);
  const after = await page.evaluate(() => ({ compiled: window.__compiled, programs: window.viewer.sceneStats().programs }));
  assert.equal(after.compiled, 0, `shaders compiled by the second open: ${after.compiled}`);
  assert.equal(after.programs, first);
  assert.deepEqual(page.problems, []);
});

test('scene: once the page is idle after the demo, the first open of markers, a skeleton or force plates compiles no shader', async (ctx) => {
  const page = await openPage(ctx);
  await warmed(page);
  const ids = await page.evaluate(() => window.viewer.sceneStats().programIds);
  await countCompiles(page);
  for (const f of ['samples/qtm-3d-2014-two-markers.tsv', 'fixtures/skeleton.tsv', 'fixtures/force.tsv']) {
    const before = await page.evaluate(() => JSON.stringify(window.viewer.summary()));
    await page.setInputFiles('#file-input', join(ctx.root, 'tests/data', f));
    await page.waitForFunction((b) => document.body.dataset.state === 'ready' && JSON.stringify(window.viewer.summary()) !== b, before, { timeout: 30_000 });
    await frames2(page);
    const s = await page.evaluate(() => ({ compiled: window.__compiled, ids: window.viewer.sceneStats().programIds, calls: window.viewer.sceneStats().calls }));
    assert.ok(s.calls > 0, `${f}: nothing drawn`);
    assert.equal(s.compiled, 0, `${f}: ${s.compiled} shaders compiled`);
    assert.deepEqual(s.ids.filter((id) => !ids.includes(id)), [], `${f}: new programs`);
  }
  assert.deepEqual(page.problems, []);
});

const DYNAMIC = 'tests/data/samples/qtm-3d-2016-dynamic.tsv'; // 53 markers, 229 frames at 100 Hz

// Item ids by name ({ SJN: 'm3', ... }) of the open file.
const idsByName = (page) => page.evaluate(() => Object.fromEntries(window.viewer.summary().items.map((it, j) => [it.name, `m${j}`])));

// The 3D canvas's colour at each client point ({ x, y }), from a screenshot the page decodes: [[r, g, b], ...].
async function canvasColours(page, points) {
  const b64 = await canvasPixels(page);
  const box = await page.locator('.scene-canvas').boundingBox();
  await usePngDecoder(page);
  return page.evaluate(
    async ({ b64, pts }) => {
      const d = await window.decodePng(b64);
      const at = (p) => 4 * (Math.round(p.y) * d.width + Math.round(p.x));
      return pts.map((p) => Array.from(d.data.slice(at(p), at(p) + 3)));
    },
    { b64, pts: points.map((p) => ({ x: p.x - box.x, y: p.y - box.y })) },
  );
}

test("scene: a marker's swatch in its plot and in Channels is the colour the 3D view draws it in (qtm-3d-2016-dynamic)", async (ctx) => {
  const page = await openPage(ctx);
  await openFile(page, join(ctx.root, DYNAMIC), 229);
  await page.evaluate(() => window.viewer.seek(2));
  await setTrail(page, 0); // nothing drawn over a marker's dot
  await frames2(page);
  const drawn = await page.evaluate(() => window.viewer.sceneStats().markers.colors);
  const swatch = await page.evaluate(() => {
    const of = (sel, key) => Object.fromEntries([...document.querySelectorAll(sel)].map((e) => [key(e), e.querySelector('.swatch').style.getPropertyValue('--c')]));
    return { plots: of('.plot-card', (c) => c.dataset.group.split(':')[0]), channels: of('.channel-item', (r) => r.dataset.itemId) };
  });
  const ids = await idsByName(page);
  assert.equal(Object.keys(drawn).length, 53);
  assert.equal(drawn[ids.L_HEAD], '#4dabf7', 'L_HEAD is the first group colour');
  assert.notEqual(drawn[ids.R_HEAD], drawn[ids.L_HEAD], 'L_ and R_ groups differ');
  assert.ok(Object.keys(swatch.plots).length >= 4, `plotted: ${Object.keys(swatch.plots)}`);
  for (const [id, c] of Object.entries(swatch.plots)) assert.equal(c, drawn[id], `the plot of ${id}: its swatch`);
  for (const id of Object.keys(drawn)) assert.equal(swatch.channels[id], drawn[id], `the Channels row of ${id}: its swatch`);
  // What is on the canvas: the centre of each marker whose dot (11 px) no other covers is in its
  // swatch's colour.
  const apart = await page.evaluate((all) => {
    const pts = all.map((id) => [id, window.viewer.screenPoint(id)]).filter(([, p]) => p);
    return pts.filter(([id, p]) => pts.every(([j, q]) => j === id || Math.hypot(q.x - p.x, q.y - p.y) > 8)).map(([id, p]) => ({ id, p }));
  }, Object.keys(drawn));
  assert.ok(apart.length >= 5, `markers apart on screen: ${apart.length}`);
  const px = await canvasColours(page, apart.map((a) => a.p));
  const rgb = (hex) => [0, 2, 4].map((k) => parseInt(hex.slice(1 + k, 3 + k), 16));
  apart.forEach(({ id }, k) => {
    const want = rgb(swatch.channels[id]);
    assert.ok(want.every((v, q) => Math.abs(v - px[k][q]) <= 24), `${id}: drawn ${px[k]}, its swatch ${want}`);
  });
  await page.screenshot({ path: join(ctx.artifacts, 'scene-marker-swatches.png') });
  assert.deepEqual(page.problems, []);
});

test('scene: the click popup stays beside its marker as Follow moves the camera, and Esc closes it (qtm-3d-2016-dynamic, 1280x720)', async (ctx) => {
  const page = await openPage(ctx);
  await openFile(page, join(ctx.root, DYNAMIC), 229);
  await page.evaluate(() => window.viewer.seek(2));
  await frames2(page);
  const ids = await idsByName(page);
  // The popup's top left corner and where SJN is drawn, in client pixels.
  const at = () =>
    page.evaluate((id) => {
      const box = document.querySelector('.pick-actions');
      const r = box.getBoundingClientRect();
      return { hidden: box.hidden, x: r.left, y: r.top, p: window.viewer.screenPoint(id) };
    }, ids.SJN);
  const p = await page.evaluate((id) => window.viewer.screenPoint(id), ids.SJN);
  await page.mouse.move(p.x, p.y);
  await page.mouse.click(p.x, p.y);
  await page.waitForSelector('.pick-actions:not([hidden])');
  assert.equal(await page.textContent('.pick-title'), 'SJN');
  const before = await at();
  await page.selectOption('#follow', ids.SGL);
  await frames2(page);
  const after = await at();
  await page.screenshot({ path: join(ctx.artifacts, 'scene-pick-popup-follow.png') });
  assert.ok(Math.hypot(after.p.x - before.p.x, after.p.y - before.p.y) > 50, `Follow moved SJN on screen: ${JSON.stringify([before.p, after.p])}`);
  assert.equal(after.hidden, false, 'SJN is still in view: its popup stays open');
  const off = (s) => [s.x - s.p.x, s.y - s.p.y];
  assert.ok(off(after).every((v, k) => Math.abs(v - off(before)[k]) < 2), `the popup is at ${off(after)} from SJN, was at ${off(before)}`);
  await page.keyboard.press('Escape');
  assert.equal(await page.isHidden('.pick-actions'), true, 'Esc closes the popup');
  assert.deepEqual(page.problems, []);
});

test('scene: a click on the marker whose popup was closed (× or Esc) opens it again, and a click on another moves it there (qtm-3d-2016-dynamic)', async (ctx) => {
  const page = await openPage(ctx);
  await openFile(page, join(ctx.root, DYNAMIC), 229);
  await page.evaluate(() => window.viewer.seek(2));
  await frames2(page);
  const ids = await idsByName(page);
  const click = async (id) => {
    const p = await page.evaluate((i) => window.viewer.screenPoint(i), id);
    await page.mouse.move(p.x, p.y);
    await page.mouse.click(p.x, p.y);
  };
  const shown = () => page.evaluate(() => (document.querySelector('.pick-actions').hidden ? null : document.querySelector('.pick-title').textContent));
  await click(ids.SJN);
  assert.equal(await shown(), 'SJN', 'the first click opens the popup');
  await page.click('.pick-close');
  assert.equal(await shown(), null, '× closes the popup');
  await click(ids.SJN);
  assert.equal(await shown(), 'SJN', 'a click on the same marker after × opens its popup again');
  await page.screenshot({ path: join(ctx.artifacts, 'scene-pick-popup-reopened.png') });
  await page.keyboard.press('Escape');
  assert.equal(await shown(), null, 'Esc closes the popup');
  await click(ids.SJN);
  assert.equal(await shown(), 'SJN', 'a click on the same marker after Esc opens its popup again');
  assert.equal(await page.locator('.pick-actions [data-action=distance]').count(), 0, 'no distance from a marker to itself');
  await click(ids.SGL);
  assert.equal(await shown(), 'SGL', 'a click on another marker moves the popup there');
  assert.equal(await page.locator('.pick-actions [data-action=distance]').count(), 1, 'with the distance to the one before');
  assert.deepEqual(page.problems, []);
});

// The bounding box (px) of the pixels that differ between two canvas screenshots.
async function changedBox(page, a, b) {
  await usePngDecoder(page);
  return page.evaluate(
    async ({ a, b }) => {
      const [A, B] = [await window.decodePng(a), await window.decodePng(b)];
      let [x0, y0, x1, y1] = [Infinity, Infinity, -1, -1];
      for (let y = 0; y < A.height; y++) {
        for (let x = 0; x < A.width; x++) {
          const k = 4 * (y * A.width + x);
          if (![0, 1, 2].some((q) => Math.abs(A.data[k + q] - B.data[k + q]) > 24)) continue;
          [x0, y0, x1, y1] = [Math.min(x0, x), Math.min(y0, y), Math.max(x1, x), Math.max(y1, y)];
        }
      }
      return { width: x1 - x0 + 1, height: y1 - y0 + 1 };
    },
    { a, b },
  );
}

const quiet = (page) =>
  page.evaluate(() => {
    const names = document.querySelector('#labels');
    if (names.checked) names.click();
    const t = document.querySelector('#trail');
    t.value = '0';
    t.dispatchEvent(new Event('input'));
    window.viewer.seek(9);
  });

test("scene: Fit frames what moves, not the floor and origin: the demo aircraft's cube is larger, the lab's axes in a corner while the origin is out of sight (1920x1080)", async (ctx) => {
  // Seen at 1920x1080: the aircraft's cube 71 px tall (its orange pixels), the view framing the
  // floor under the bodies and the lab origin.
  const page = await openPage(ctx, { width: 1920, height: 1080 });
  await quiet(page);
  await frames2(page);
  const cube = await canvasPixels(page);
  assert.equal(await page.evaluate(() => window.viewer.setGlyph('b1', 'axes')), true);
  await frames2(page);
  const axes = await canvasPixels(page);
  const box = await changedBox(page, cube, axes);
  console.log(`aircraft cube: ${box.width} x ${box.height} px`);
  assert.ok(box.height >= 85, `the aircraft's cube is ${box.height} px tall`);
  // Every body on screen, inside the view.
  const view = await page.locator('.scene-canvas').boundingBox();
  for (const id of ['b0', 'b1']) {
    const p = await page.evaluate((i) => window.viewer.screenPoint(i), id);
    assert.ok(p && p.x > view.x && p.x < view.x + view.width && p.y > view.y && p.y < view.y + view.height, `${id} in view: ${JSON.stringify(p)}`);
  }
  // The lab's origin: the corner triad shows exactly while the origin is out of sight.
  const origin = async () => {
    const p = await page.evaluate(() => window.viewer.projectPoint([0, 0, 0]));
    return !!p && p.x > view.x + 0.03 * view.width && p.x < view.x + 0.97 * view.width && p.y > view.y + 0.03 * view.height && p.y < view.y + 0.97 * view.height;
  };
  const seen = await origin();
  assert.equal((await page.evaluate(() => window.viewer.sceneStats())).originInset, !seen, `origin in sight: ${seen}`);
  await page.click('[data-view="top"]');
  await frames2(page);
  assert.equal((await page.evaluate(() => window.viewer.sceneStats())).originInset, !(await origin()), 'after Top');
  await page.screenshot({ path: join(ctx.artifacts, 'scene-fit-top-1920x1080.png') });
  assert.deepEqual(page.problems, []);
});

test('scene: Follow zooms to the followed body, from its size and how far it moves', async (ctx) => {
  const page = await openPage(ctx);
  const dist = () => page.evaluate(() => {
    const c = window.viewer.state().camera;
    return Math.hypot(...c.position.map((v, k) => v - c.target[k]));
  });
  const fitted = await dist();
  await page.selectOption('#follow', 'b1');
  await frames2(page);
  const following = await dist();
  const size = (await page.evaluate(() => window.viewer.sceneStats())).glyphs.b1.size;
  assert.ok(following < 0.8 * fitted, `following from ${following.toFixed(0)} mm, Fit from ${fitted.toFixed(0)}`);
  assert.ok(following > 2 * size, `following from ${following.toFixed(0)} mm, a glyph of ${size.toFixed(0)} mm`);
  await page.screenshot({ path: join(ctx.artifacts, 'scene-follow-zoom.png') });
  assert.deepEqual(page.problems, []);
});

// WCAG contrast of two [r, g, b] (bytes, sRGB).
function contrastOf(a, b) {
  const lum = (c) => c.map((v) => v / 255).map((v) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4)).reduce((s, v, k) => s + v * [0.2126, 0.7152, 0.0722][k], 0);
  const [la, lb] = [lum(a), lum(b)];
  return (Math.max(la, lb) + 0.05) / (Math.min(la, lb) + 0.05);
}

test('scene: trails stand 3:1 against the background in the light theme, at their oldest end too (the demo)', async (ctx) => {
  // Seen in a screenshot of the light theme: the aircraft's orange trail at 1.1:1, gone.
  const page = await openPage(ctx);
  await page.evaluate(() => window.viewer.setTheme('light'));
  await quiet(page);
  await setTrail(page, 3);
  await frames2(page);
  const box = await page.locator('.scene-canvas').boundingBox();
  // The trail's samples 0.5, 1.5 and 2.8 s before the playhead (frame 2701 at 9 s, 300 Hz); the
  // pixel of most contrast within 2 px of each, against the view's corner (the background).
  const frames = [2551, 2251, 1861];
  const points = [];
  for (const body of ['aircraft', 'gimbal']) {
    for (const p of demoPositions(ctx.root, body, frames)) points.push(await page.evaluate((q) => window.viewer.projectPoint(q), p));
  }
  const near = points.flatMap((p) => [-2, -1, 0, 1, 2].flatMap((dx) => [-2, -1, 0, 1, 2].map((dy) => ({ x: p.x + dx, y: p.y + dy }))));
  const px = await canvasColours(page, [{ x: box.x + 3, y: box.y + box.height - 3 }, ...near]);
  const bg = px[0];
  assert.ok(contrastOf(bg, [244, 246, 249]) < 1.1, `the background is the light theme's: ${bg}`);
  points.forEach((p, k) => {
    const best = Math.max(...px.slice(1 + 25 * k, 26 + 25 * k).map((c) => contrastOf(c, bg)));
    assert.ok(best >= 2.9, `trail point ${k} (${frames[k % 3]}) at ${p.x.toFixed(0)}, ${p.y.toFixed(0)}: ${best.toFixed(2)}:1`);
  });
  await page.screenshot({ path: join(ctx.artifacts, 'scene-trails-light.png') });
  assert.deepEqual(page.problems, []);
});
