// Segments from markers and joint angles in the viewer (issue 30). On the marker walker
// (tests/data/joints/walker.tsv, made with SciPy by make_joints.py): the Lower-body template in
// Channels matched to the file's names lists its segments, Build makes them bodies, the 3D view
// draws them as bones (the bone's colour on the canvas between a thigh's two ends), the Add form
// offers "Right knee" and its flexion in the page is what the JS API gives in Node, to the bit;
// the link (seg=) restores the segments and the knee in a new page. On the running trial (its
// force plates give the strides): the template's pelvis and hip centres, thighs, shanks and feet
// typed beside them (it has no medial knee markers), and each knee's flexion over % of its own
// side's strides (the right over Right, the left over Left), as normaliseCycles gives it in Node;
// there too the template's hip centres by Bell (1990) when chosen, and a thigh cluster fitted by
// least squares, drawn as a bone, its residual plotted. Screenshots (tests/artifacts/joints-*.png)
// at 1280x720 dark and light and 390x844.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { deriveSeries, lowerBodyTemplate, normaliseCycles, openCaptures, parseCapture, segmentsFromMarkers } from '../../web/lib/index.js';
import { frames2, until } from './open.mjs';
import { usePngDecoder } from './png.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn, timeout: 240_000 });

const WALKER = 'tests/data/joints/walker.tsv';
const BASE = 'qtm-running-JDX_S999_run_0021';
const RUNNING = [`${BASE}.tsv`, `${BASE}_f_1.tsv`, `${BASE}_f_2.tsv`];
const SEGMENTS = ['Pelvis', 'RThigh', 'RShank', 'RFoot', 'LThigh', 'LShank', 'LFoot'];
const KNEE = 'joint:RThigh:RShank';
const KNEE_LEFT = 'joint:LThigh:LShank';
const BONE = '#dfe6ee'; // web/app/theme.js SCENE_LINES.bone, the dark theme's ink

async function newPage(ctx, context, url) {
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && page.problems.push(`console.error: ${m.text()}`));
  await page.goto(url, { waitUntil: 'domcontentloaded', timeout: 60_000 });
  await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 60_000 });
  return page;
}

// Of points along the segment from client point a to b (a quarter to three quarters of the way,
// 11 of them), how many have a pixel within 2 px of them near colour `hex` (30 in each channel) in
// a screenshot of the page, decoded by the page.
async function alongLine(page, a, b, hex) {
  const png = await page.screenshot();
  await usePngDecoder(page);
  return page.evaluate(
    async ([b64, a, b, hex]) => {
      const img = await window.decodePng(b64);
      const want = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
      const k = devicePixelRatio;
      let hits = 0;
      for (let f = 0.25; f <= 0.7501; f += 0.05) {
        const x = Math.round((a.x + (b.x - a.x) * f) * k);
        const y = Math.round((a.y + (b.y - a.y) * f) * k);
        let hit = false;
        for (let dy = -2; dy <= 2; dy++) {
          for (let dx = -2; dx <= 2; dx++) {
            const o = 4 * ((y + dy) * img.width + (x + dx));
            if (want.every((w, c) => Math.abs(img.data[o + c] - w) <= 30)) hit = true;
          }
        }
        hits += hit ? 1 : 0;
      }
      return hits;
    },
    [png.toString('base64'), a, b, hex],
  );
}

async function openSegmentsForm(page) {
  await page.click('#tab-channels');
  const open = await page.evaluate(() => document.querySelector('[data-testid="segments-form"]').open);
  if (!open) await page.click('[data-testid="segments-form"] > summary');
}

test('joints: the lower-body template on walker.tsv builds its segments, drawn as bones; the knee is the JS API\'s; the link restores them', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  await context.route('**/hosted/**', (r) => r.fulfill({ status: 200, body: readFileSync(join(ctx.root, WALKER)), contentType: 'text/tab-separated-values' }));
  const page = await newPage(ctx, context, `${ctx.baseUrl}?url=hosted/walker.tsv`);
  await until(page, () => window.viewer.summary()?.files[0].name === 'walker.tsv', null, 'walker.tsv open');

  // The template: the file's names matched, the segments it builds listed, none left out.
  await openSegmentsForm(page);
  await page.click('[data-testid="segments-form"] button:text("Lower-body template")');
  await page.waitForFunction(() => document.querySelector('.segments-text').value.length > 0);
  const listed = await page.$$eval('.segments-builds li', (lis) => lis.map((li) => li.textContent));
  assert.deepEqual(listed, SEGMENTS);
  assert.equal(await page.isHidden('.segments-missing'), true, 'the template left a segment out');
  const capture = await parseCapture(new Uint8Array(readFileSync(join(ctx.root, WALKER))));
  const template = await lowerBodyTemplate(capture);
  assert.equal(await page.inputValue('.segments-text'), template.definitions.join('\n'));

  // The figure before: no bones.
  await page.evaluate(() => window.viewer.seek(0.5));
  await frames2(page);
  assert.equal((await page.evaluate(() => window.viewer.sceneStats())).bones ?? 0, 0);
  const knee = await page.evaluate(() => window.viewer.screenPoint('m5')); // RKNE, to RHJC (m4): where the bone will be
  const hip = await page.evaluate(() => window.viewer.screenPoint('m4'));
  const before = await alongLine(page, knee, hip, BONE);
  assert.ok(before <= 2, `the bone's colour at ${before} of 11 points before any bone`);
  await page.click('[data-testid="segments-form"] button:text("Build segments")');
  await until(page, () => window.viewer.segments()?.bodies.length === 7, null, 'the segments built');
  const s = await page.evaluate(() => window.viewer.segments());
  assert.deepEqual(s.bodies, SEGMENTS);
  assert.deepEqual(s.errors, []);
  assert.match(await page.textContent('.segments-status'), /^Built 7 segments \(Pelvis, RThigh/);
  const bodies = (await page.evaluate(() => window.viewer.summary())).items.slice(0, 7).map((it) => it.name);
  assert.deepEqual(bodies, SEGMENTS, 'the segments are the bodies of the model');

  // Bones in 3D: seven drawn, and the bone's colour between the right thigh's two ends (the knee's
  // centre, its origin, and RHJC) on the canvas.
  await page.evaluate(() => window.viewer.seek(0.5));
  await frames2(page);
  assert.equal((await page.evaluate(() => window.viewer.sceneStats())).bones, 7);
  const a = await page.evaluate(() => window.viewer.screenPoint('b1')); // RThigh's origin: the knee's centre
  const b = await page.evaluate(() => window.viewer.screenPoint('m4')); // RHJC
  assert.ok(a && b, `thigh ${JSON.stringify(a)}, RHJC ${JSON.stringify(b)}`);
  const hits = await alongLine(page, a, b, BONE);
  assert.ok(hits >= 8, `the bone's colour at ${hits} of 11 points along the right thigh`);
  await page.click('#tab-plots');
  await page.screenshot({ path: join(ctx.artifacts, 'joints-stick-figure-1280.png') });
  // Follow takes a segment as any body: the figure close up.
  await page.selectOption('#follow', 'b0');
  await page.waitForTimeout(500);
  await frames2(page);
  await page.screenshot({ path: join(ctx.artifacts, 'joints-stick-figure-follow-1280.png') });
  assert.ok((await page.evaluate(() => window.viewer.sceneStats())).bones === 7);

  // The Add form offers the knee by its name; its flexion in the page is the JS API's, to the bit.
  await page.click('#tab-channels');
  await page.click('.derive-add > summary');
  await page.selectOption('.derive-form select >> nth=0', 'joint');
  await page.waitForFunction(() => [...document.querySelectorAll('.derive-joint option')].some((o) => o.textContent === 'Right knee (RThigh → RShank)'));
  const offered = await page.$$eval('.derive-joint option', (os) => os.map((o) => o.textContent).slice(1));
  assert.deepEqual(offered.map((t) => t.split(' (')[0]), ['Right hip', 'Right knee', 'Right ankle', 'Left hip', 'Left knee', 'Left ankle']);
  const value = await page.$$eval('.derive-joint option', (os) => os.find((o) => o.textContent.startsWith('Right knee')).value);
  await page.selectOption('.derive-joint', value);
  assert.equal(await page.textContent('.derive-spec'), KNEE);
  await page.click('.derive-form button[type="submit"]');
  await until(page, (spec) => window.viewer.state().derived.includes(spec), KNEE, 'the knee added');
  const inPage = await page.evaluate((spec) => window.viewer.derive(spec).then((r) => ({ heading: r.heading, values: r.values.map((v) => [...v]) })), KNEE);
  const { bodies: built } = await segmentsFromMarkers(capture, template.definitions);
  const api = await deriveSeries({ ...capture, bodies: [...capture.bodies, ...built] }, KNEE);
  assert.equal(inPage.heading, 'Right knee flexion, adduction, rotation (ISB)');
  assert.deepEqual(inPage.values, api.values.map((v) => [...v]), 'the page\'s knee is not the JS API\'s');
  const want = JSON.parse(readFileSync(join(ctx.root, 'tests/data/joints/expected.json'), 'utf8')).joints[KNEE];
  assert.ok(want.every((row, i) => Math.abs(row[0] - inPage.values[0][i]) < 0.01), 'the knee is not the generator\'s (SciPy) within 0.01°');

  // The link keeps the segments; a new page restores them, the knee and its plot.
  const link = await page.evaluate(() => window.viewer.link());
  assert.ok(link.includes('seg=Pelvis%3D'), link);
  const page2 = await newPage(ctx, context, link);
  await until(page2, (spec) => window.viewer.segments()?.bodies.length === 7 && window.viewer.state().derived.includes(spec), KNEE, 'the link\'s segments and knee');
  assert.deepEqual((await page2.evaluate(() => window.viewer.segments())).definitions, template.definitions);
  const again = await page2.evaluate((spec) => window.viewer.derive(spec).then((r) => r.values.map((v) => [...v])), KNEE);
  assert.deepEqual(again, inPage.values);
  assert.equal(await page2.inputValue('.segments-text'), template.definitions.join('\n'));
  await frames2(page2);
  assert.equal((await page2.evaluate(() => window.viewer.sceneStats())).bones, 7);
  // Light theme and a phone: the figure still drawn, seen from the side, the notice out of the way.
  await page2.click('.event-pending button:text-is("Discard")'); // the contacts found, waiting: their bar over the view
  await page2.click('[data-view="side"]');
  await page2.waitForTimeout(800);
  await page2.click('#theme-button');
  await frames2(page2);
  await page2.screenshot({ path: join(ctx.artifacts, 'joints-stick-figure-1280-light.png') });
  await page2.setViewportSize({ width: 390, height: 844 });
  await page2.waitForTimeout(300);
  await frames2(page2);
  await page2.screenshot({ path: join(ctx.artifacts, 'joints-stick-figure-390.png') });
  await openSegmentsForm(page2);
  await page2.evaluate(() => document.querySelector('[data-testid="segments-form"]').scrollIntoView({ block: 'start' }));
  await page2.screenshot({ path: join(ctx.artifacts, 'joints-segments-form-390-light.png') });
  const wide = await page2.evaluate(() => document.querySelector('[data-testid="segments-form"]').scrollWidth - document.querySelector('[data-testid="segments-form"]').clientWidth);
  assert.ok(wide <= 1, `the segments form is ${wide} px wider than the panel on a phone`);
  assert.deepEqual([...page.problems, ...page2.problems], []);
});

// The running trial's lower body: the template's pelvis and hip joint centres, then thighs from
// the lateral knee marker and the thigh cluster's plane, shanks likewise, feet from heel to toe.
const typed = ['R', 'L'].flatMap((S) => [
  `${S}Thigh=${S}_kneejoint_LA;y:${S}_kneejoint_LA>${S}HJC;x:${S}_thigh_BP>${S}_thigh_BA`,
  `${S}Shank=${S}_ankle_LA;y:${S}_ankle_LA>${S}_kneejoint_LA;x:${S}_shank_BP>${S}_shank_BA`,
  `${S}Foot=${S}_ankle_LA;x:${S}_heel_B>${S}_toe;y:${S}_heel_B>${S}_heel_T`,
]);
// The right thigh's cluster (four markers on a plate and the lateral knee), fitted.
const CLUSTER = 'RThighFit=fit:R_kneejoint_LA,R_thigh_TA,R_thigh_TP,R_thigh_BA,R_thigh_BP;R_kneejoint_LA;y:R_kneejoint_LA>R_thigh_TA+R_thigh_TP;x:R_thigh_BP>R_thigh_BA';

test('joints: the running trial\'s knees over % of cycle, the right over Right strides and the left over Left, as normaliseCycles gives them', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  const page = await newPage(ctx, context, ctx.baseUrl);
  const paths = RUNNING.map((n) => join(ctx.root, 'tests/data/samples', n));
  await page.setInputFiles('#file-input', paths);
  await until(page, () => window.viewer.summary()?.files.length === 3, null, 'the running trial open');
  await until(page, async () => (await window.viewer.cycles())?.cycles.length > 0, null, 'the cycles');

  // The template fits the pelvis; it says which knee markers it did not find.
  await openSegmentsForm(page);
  await page.click('[data-testid="segments-form"] button:text("Lower-body template")');
  await page.waitForFunction(() => document.querySelector('.segments-text').value.length > 0);
  assert.deepEqual(await page.$$eval('.segments-builds li', (lis) => lis.map((li) => li.textContent.split(' ')[0])), ['Pelvis', 'RHJC', 'LHJC']);
  const missing = await page.$$eval('.segments-missing li', (lis) => lis.map((li) => li.textContent));
  assert.ok(missing.some((m) => m.startsWith('RThigh, RShank: medial knee marker')), missing.join(' | '));
  const harrington = await page.inputValue('.segments-text');
  // Bell's hip joint centres when chosen, named, as the JS API gives them; then Harrington's again.
  await page.selectOption('.segments-hip', 'bell');
  await page.click('[data-testid="segments-form"] button:text("Lower-body template")');
  await page.waitForFunction((h) => document.querySelector('.segments-text').value !== h, harrington);
  const bellCapture = (await openCaptures(RUNNING.map((n) => new File([readFileSync(join(ctx.root, 'tests/data/samples', n))], n)))).files[0].capture;
  assert.equal(await page.inputValue('.segments-text'), (await lowerBodyTemplate(bellCapture, { hip: 'bell' })).definitions.join('\n'));
  assert.match(await page.textContent('.segments-builds li:nth-child(2)'), /^RHJC \(a point: the hip joint centre by Bell et al\. 1990\)$/);
  await page.screenshot({ path: join(ctx.artifacts, 'joints-segments-form-bell-1280.png') });
  await page.selectOption('.segments-hip', 'harrington');
  await page.click('[data-testid="segments-form"] button:text("Lower-body template")');
  await page.waitForFunction((h) => document.querySelector('.segments-text').value === h, harrington);
  const text = `${harrington}\n${typed.join('\n')}\n${CLUSTER}`;
  await page.fill('.segments-text', text);
  await page.click('[data-testid="segments-form"] button:text("Build segments")');
  await until(page, () => window.viewer.segments()?.bodies.length === 8, null, 'the segments built');
  // The cluster: a bone among the others, and its fit's residual a plot of its own (a few mm on skin).
  await frames2(page);
  assert.equal((await page.evaluate(() => window.viewer.sceneStats())).bones, 8);
  await page.click('#tab-info');
  const row = await page.$$eval('table tr', (rows) => rows.map((r) => [...r.cells].map((c) => c.textContent)).find((c) => c[0] === 'RThighFit'));
  const residual = parseFloat(row?.[2]);
  assert.ok(residual > 0.05 && residual < 10, `the cluster's mean residual: ${JSON.stringify(row)}`);
  await until(page, async () => (await window.viewer.cycles())?.cycles.length > 0, null, 'the cycles again');

  // The right knee's flexion over % of cycle, by its card's toggle.
  await page.evaluate((spec) => window.viewer.derive(spec), KNEE);
  const group = `derived:${KNEE}`;
  await page.click('#tab-plots');
  const card = `.plot-card[data-group="${group}"]`;
  await page.waitForSelector(card);
  await page.locator(card).scrollIntoViewIfNeeded();
  await page.click(`${card} .cycle-toggle`);
  await page.waitForFunction((sel) => document.querySelector(`${sel} .cycle-area canvas`), card, { timeout: 30_000 });
  await frames2(page);
  const c = await page.evaluate(() => window.viewer.cycles());
  const drawn = c.drawn.find((d) => d.group === group);
  assert.ok(drawn, `no % plot of the knee: ${JSON.stringify(c.drawn.map((d) => d.group))}`);
  assert.equal(drawn.series, 'flexion');
  // The right knee over the Right strides alone: a joint's result names its side (context).
  assert.deepEqual(drawn.sides.map((x) => x.context), ['Right']);

  // The same in Node: the file's arrays, the typed segments, the knee, normalised over the cycles.
  const set = await openCaptures(paths.map((p, i) => new File([readFileSync(p)], RUNNING[i])));
  const capture = set.files[0].capture;
  const template = await lowerBodyTemplate(capture);
  const r = await segmentsFromMarkers(capture, [...template.definitions, ...typed]);
  const knee = await deriveSeries({ ...capture, bodies: [...capture.bodies, ...r.bodies], markers: [...capture.markers, ...r.points] }, KNEE);
  let peak = 0;
  assert.equal(knee.context, 'Right');
  assert.deepEqual(drawn.sides[0].cycles.map((x) => [x.start, x.end]), c.cycles.filter((x) => x.context === 'Right').map((x) => [x.start, x.end]));
  for (const side of drawn.sides) {
    const want = await normaliseCycles(knee.values[0], capture.time, side.cycles);
    assert.deepEqual(side.mean, [...want.mean], `${side.context}: the mean`);
    assert.deepEqual(side.sd, [...want.sd], `${side.context}: the SD`);
    peak = Math.max(peak, ...side.mean);
  }
  // The left knee's card: the Left strides alone.
  await page.evaluate((spec) => window.viewer.derive(spec), KNEE_LEFT);
  const leftCard = `.plot-card[data-group="derived:${KNEE_LEFT}"]`;
  await page.waitForSelector(leftCard);
  await page.locator(leftCard).scrollIntoViewIfNeeded();
  await page.click(`${leftCard} .cycle-toggle`);
  await page.waitForFunction((sel) => document.querySelector(`${sel} .cycle-area canvas`), leftCard, { timeout: 30_000 });
  const left = (await page.evaluate(() => window.viewer.cycles())).drawn.find((d) => d.group === `derived:${KNEE_LEFT}`);
  assert.deepEqual(left?.sides.map((x) => x.context), ['Left']);
  // Left vs Right on the right knee's card: the left knee over the Left strides, the right over the Right.
  await page.locator(card).scrollIntoViewIfNeeded();
  assert.equal(await page.textContent(`${card} .cycle-pair`), 'Left vs Right');
  assert.match(await page.getAttribute(`${card} .cycle-pair`, 'title'), /^With Left knee /);
  await page.check(`${card} .cycle-pair input`);
  await until(page, async (g) => (await window.viewer.cycles()).drawn.find((d) => d.group === g)?.pair, group, 'the Left-vs-Right figure');
  const both = (await page.evaluate(() => window.viewer.cycles())).drawn.find((d) => d.group === group);
  assert.deepEqual(both.pair, [`derived:${KNEE_LEFT}`, group]);
  assert.deepEqual(both.sides.map((x) => x.context), ['Left', 'Right']);
  const kneeLeft = await deriveSeries({ ...capture, bodies: [...capture.bodies, ...r.bodies], markers: [...capture.markers, ...r.points] }, KNEE_LEFT);
  for (const [side, values] of [[both.sides[0], kneeLeft.values[0]], [both.sides[1], knee.values[0]]]) {
    assert.deepEqual(side.cycles.map((x) => [x.start, x.end]), c.cycles.filter((x) => x.context === side.context).map((x) => [x.start, x.end]));
    const want = await normaliseCycles(values, capture.time, side.cycles);
    assert.deepEqual(side.mean, [...want.mean], `Left vs Right, ${side.context}: the mean`);
    assert.deepEqual(side.sd, [...want.sd], `Left vs Right, ${side.context}: the SD`);
  }
  assert.deepEqual(await page.$$eval(`${card} .cycle-side`, (es) => es.map((e) => e.title.split(' ').slice(0, 2).join(' '))), ['Left knee', 'Right knee']);
  await frames2(page);
  await page.locator(card).screenshot({ path: join(ctx.artifacts, 'joints-knees-left-right-1280.png') });
  await page.click('#theme-button');
  await frames2(page);
  await page.locator(card).screenshot({ path: join(ctx.artifacts, 'joints-knees-left-right-1280-light.png') });
  await page.click('#theme-button');
  await page.uncheck(`${card} .cycle-pair input`);
  await until(page, async (g) => { const d = (await window.viewer.cycles()).drawn.find((x) => x.group === g); return d && !d.pair; }, group, 'the right knee alone again');
  await page.locator(card).scrollIntoViewIfNeeded();
  assert.ok(peak > 70 && peak < 130, `a running knee's peak flexion of ${peak}°`);
  assert.match(await page.textContent(`${card}`), /Right knee/);
  await page.locator(card).screenshot({ path: join(ctx.artifacts, 'joints-knee-cycle-card-1280.png') });
  await page.screenshot({ path: join(ctx.artifacts, 'joints-knee-cycle-1280.png') });
  await page.click('#theme-button');
  await frames2(page);
  await page.locator(card).screenshot({ path: join(ctx.artifacts, 'joints-knee-cycle-card-1280-light.png') });
  await page.click('#theme-button');
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(300);
  await frames2(page);
  await page.evaluate((sel) => document.querySelector(sel).scrollIntoView({ block: 'start' }), card);
  await page.waitForTimeout(500);
  await frames2(page);
  // The Right strides drawn on the phone's canvas, in their colour (web/app/theme.js CYCLE_COLORS).
  const inks = await page.evaluate((sel) => {
    const c = document.querySelector(`${sel} .cycle-area canvas`);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const want = [[0xff, 0x6b, 0x6b], [0x4d, 0xab, 0xf7]];
    const n = [0, 0];
    for (let i = 0; i < d.length; i += 4) want.forEach((w, k) => d[i + 3] && w.every((v, j) => Math.abs(d[i + j] - v) < 40) && n[k]++);
    return { n, width: c.getBoundingClientRect().width };
  }, card);
  assert.ok(inks.n[1] > 300 && inks.width > 250 && inks.width <= 390, `the % plot on a phone: ${JSON.stringify(inks)}`);
  // The page's plots scroll under the 3D view and transport on a phone: the plot itself in sight.
  await page.evaluate((sel) => document.querySelector(`${sel} .cycle-area canvas`).scrollIntoView({ block: 'end' }), card);
  await frames2(page);
  await page.screenshot({ path: join(ctx.artifacts, 'joints-knee-cycle-390.png') });
  assert.deepEqual(page.problems, []);
});
