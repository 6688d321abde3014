// The viewer in a real browser: the demo, files through the file chooser and drag and drop,
// ?url=, seeking, plots, keyboard, the error funnel, untrusted names, progress and cancel, and
// screenshots for a human to look at (tests/artifacts/).
//
// Expected values come from the files themselves and from the native CLI
// (build/native/sixdof inspect FILE --json), never from the viewer's own code.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterOpen, cancelOnProgress } from './open.mjs';
import { usePngDecoder } from './png.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const DEMO = 'public/demo/gimbal-aircraft_6D.tsv';
const SAMPLES = ['tests/data/samples/qtm-3d-2016-dynamic.tsv', 'tests/data/samples/qtm-3d-2024-file-version-2.tsv'];

// --- helpers ---------------------------------------------------------------------------------

async function openPage(ctx, { width = 1280, height = 720, query = '', touch = false, wait = 'ready' } = {}) {
  const context = await ctx.browser.newContext({
    viewport: { width, height },
    deviceScaleFactor: touch ? 2 : 1,
    hasTouch: touch,
    isMobile: touch,
  });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console.error: ${m.text()}`);
  });
  page.problems = problems;
  ctx.cleanup = () => context.close();
  await page.goto(ctx.baseUrl + query);
  if (wait) await waitState(page, wait);
  return page;
}

async function waitState(page, state, timeout = 30_000) {
  await page.waitForFunction((s) => document.body.dataset.state === s, state, { timeout });
}

// Open a file the way a user does: the Open button, then the browser's file chooser.
async function chooseFile(page, file) {
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#open-button')]);
  await chooser.setFiles(file);
}


const noticeText = (page) => page.evaluate(() => (document.querySelector('#notice').hidden ? '' : document.querySelector('#notice').textContent.trim()));
// The first file's summary (its `files` list is checked by measurement.test.mjs, `comparison` by
// compare.test.mjs).
const summary = (page) => page.evaluate(() => {
  const s = window.viewer.summary();
  if (s) delete s.files;
  if (s) delete s.comparison;
  return s;
});
const state = (page) => page.evaluate(() => window.viewer.state());

// The 3D canvas, sampled every 4th pixel: [r+g+b, ...], plus how many differ from the clear colour.
async function sceneSample(page) {
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  return page.evaluate(() => {
    const c = document.querySelector('.scene-canvas');
    const o = document.createElement('canvas');
    o.width = c.width;
    o.height = c.height;
    const g = o.getContext('2d');
    g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, o.width, o.height).data;
    const px = [];
    let drawn = 0;
    for (let y = 0; y < o.height; y += 4) {
      for (let x = 0; x < o.width; x += 4) {
        const i = 4 * (y * o.width + x);
        const v = d[i] + d[i + 1] + d[i + 2];
        px.push(v);
        if (Math.abs(d[i] - 11) + Math.abs(d[i + 1] - 15) + Math.abs(d[i + 2] - 20) > 40) drawn++;
      }
    }
    return { px, drawn, width: o.width, height: o.height };
  });
}

function differing(a, b) {
  assert.equal(a.px.length, b.px.length);
  let n = 0;
  for (let i = 0; i < a.px.length; i++) if (Math.abs(a.px[i] - b.px[i]) > 30) n++;
  return n;
}

// Drawn (non-transparent) pixels of every uPlot canvas.
const plotInk = (page) =>
  page.evaluate(() =>
    [...document.querySelectorAll('.plot-card canvas')].map((c) => {
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 3; i < d.length; i += 16) if (d[i] > 0) n++;
      return n;
    }),
  );

function cli(ctx, file) {
  const bin = join(ctx.root, 'build/native/sixdof');
  assert.ok(existsSync(bin), `${bin} is missing: build the CLI first (cmake --build build/native)`);
  const out = JSON.parse(execFileSync(bin, ['inspect', resolve(ctx.root, file), '--json'], { encoding: 'utf8' }));
  return { kind: out.kind, frames: out.frames, frequency: out.frequency, items: out.items.map(({ name, tracked }) => ({ name, tracked })) };
}

const demoText = (ctx) => readFileSync(join(ctx.root, DEMO), 'latin1');

// The demo with only its first `rows` frames, optionally edited line by line.
function demoExcerpt(ctx, rows, edit = (l) => l) {
  const lines = demoText(ctx).split('\r\n');
  return lines.slice(0, 12 + rows).map((l, i) => edit(l, i + 1)).join('\r\n') + '\r\n';
}

async function shoot(page, ctx, name) {
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  await page.waitForTimeout(250);
  await page.screenshot({ path: join(ctx.artifacts, name) });
}

// A marker that is not plotted yet (the first few items are) with no other marker within 6 px
// on screen: a pointer on it is nearer to it than to any other. { i, x, y, name } or null.
function apartMarker(page) {
  return page.evaluate(() => {
    const n = window.viewer.summary().items.length;
    const pts = Array.from({ length: n }, (_, i) => window.viewer.screenPoint(`m${i}`));
    for (let i = 0; i < n; i++) {
      const p = pts[i];
      if (document.querySelector(`.plot-card[data-group="m${i}:position"]`)) continue;
      if (p && pts.every((q, j) => j === i || !q || Math.hypot(q.x - p.x, q.y - p.y) > 6)) {
        return { i, ...p, name: window.viewer.summary().items[i].name };
      }
    }
    return null;
  });
}

function noProblems(page) {
  assert.deepEqual(page.problems, [], 'the page reported errors');
}

// --- tests -----------------------------------------------------------------------------------

test('the demo opens on first visit: 6D, two bodies, drawn', async (ctx) => {
  const page = await openPage(ctx);
  const s = await summary(page);
  assert.equal(s.kind, '6D');
  assert.equal(s.items.length, 2);
  assert.deepEqual(s, cli(ctx, DEMO));
  const frame = await sceneSample(page);
  assert.ok(frame.drawn > 400, `the 3D view looks empty (${frame.drawn} drawn samples)`);
  assert.match(await page.textContent('#file-name'), /gimbal-aircraft_6D\.tsv/);
  assert.equal(await page.locator('.scene-label.body').count(), 2);
  noProblems(page);
  await page.evaluate(() => window.viewer.seek(11.0));
  await shoot(page, ctx, 'demo-1280x720.png');
});

// The top bar gives the file's name its room before the counts after it: whole at 1280 wide, and
// most of it on a tablet, where the buttons leave little (it was cut to "gi..." at 1024).
test("the open file's name is shown whole at 1280x800 and mostly at 1024x768", async (ctx) => {
  const page = await openPage(ctx, { width: 1280, height: 800 });
  for (const [width, height, share] of [[1280, 800, 1], [1024, 768, 0.6]]) {
    await page.setViewportSize({ width, height });
    await page.waitForTimeout(100);
    const { shown, whole } = await page.$eval('#file-name', (e) => ({ shown: e.clientWidth, whole: e.scrollWidth }));
    assert.ok(shown >= share * whole - 1, `${width}x${height}: ${shown} of the name's ${whole} px shown`);
  }
  noProblems(page);
});

for (const file of SAMPLES) {
  test(`${file.split('/').pop()} through the file chooser replaces the demo and matches the CLI`, async (ctx) => {
    const page = await openPage(ctx);
    await afterOpen(page, () => chooseFile(page, join(ctx.root, file)));
    const s = await summary(page);
    assert.deepEqual(s, cli(ctx, file));
    assert.equal(s.kind, '3D');
    assert.match(await page.textContent('#file-name'), new RegExp(file.split('/').pop().replace(/\./g, '\\.')));
    const frame = await sceneSample(page);
    assert.ok(frame.drawn > 500, `the 3D view looks empty (${frame.drawn} drawn samples)`);
    assert.ok((await plotInk(page)).every((n) => n > 200), 'a plot is blank');
    noProblems(page);
    if (file.includes('2016')) {
      await page.evaluate(() => window.viewer.seek(1.2));
      await shoot(page, ctx, 'markers-3d-1280x720.png');
    }
  });
}

// The boxes ({ left, right, top, bottom }) of the shown 3D-view names of a kind ('marker', 'body').
const shownNames = (page, kind) =>
  page.evaluate((k) => [...document.querySelectorAll(`.scene-label.${k}`)].filter((e) => e.style.display !== 'none').map((e) => e.getBoundingClientRect().toJSON()), kind);

// How many pairs of the boxes overlap.
function overlapping(r) {
  let n = 0;
  for (let i = 0; i < r.length; i++) for (let j = i + 1; j < r.length; j++) {
    if (r[i].left < r[j].right && r[j].left < r[i].right && r[i].top < r[j].bottom && r[j].top < r[i].bottom) n++;
  }
  return n;
}

test('Names says what is shown: many markers open without names; ticked, as many as fit without overlap', async (ctx) => {
  const page = await openPage(ctx);
  const shownMarkerNames = () =>
    page.evaluate(() => [...document.querySelectorAll('.scene-label.marker')].filter((e) => e.style.display !== 'none').length);
  await afterOpen(page, () => chooseFile(page, join(ctx.root, SAMPLES[0])));
  assert.equal(await page.locator('.scene-label.marker').count(), 53);
  assert.equal(await page.isChecked('#labels'), false, 'Names is ticked but 53 marker names are hidden');
  const why = () => page.evaluate(() => document.querySelector('#labels').closest('label').title);
  assert.equal(await why(), 'Off: 53 markers. Tick to show as many names as fit.'); // it was off without a word
  await page.evaluate(() => window.viewer.seek(1.2));
  await sceneSample(page);
  assert.equal(await shownMarkerNames(), 0);
  await page.click('#labels');
  assert.equal(await why(), 'Show names in the 3D view');
  await sceneSample(page);
  // As many names as fit without overlapping, the first in file order first.
  const shown = await shownMarkerNames();
  assert.ok(shown >= 6 && shown < 53, `ticking Names showed ${shown} of 53 marker names`);
  assert.ok(await page.locator('.scene-label.marker', { hasText: 'L_HEAD' }).isVisible());
  assert.equal(overlapping(await shownNames(page, 'marker')), 0, 'shown marker names overlap');
  // Closer in, more of them fit.
  const figure = await page.evaluate(() => window.viewer.screenPoint('m20'));
  await page.mouse.move(figure.x, figure.y);
  for (let k = 0; k < 6; k++) await page.mouse.wheel(0, -300);
  await sceneSample(page);
  const closer = await shownMarkerNames();
  assert.ok(closer > shown, `zoomed in: ${closer} names, ${shown} before`);
  await shoot(page, ctx, 'markers-names-1280x720.png');
  // The choice carries to the next capture; a capture with few items opens with names on anyway.
  await page.click('#labels');
  await sceneSample(page);
  assert.equal(await shownMarkerNames(), 0);
  await afterOpen(page, () => chooseFile(page, join(ctx.root, DEMO)));
  assert.equal(await page.isChecked('#labels'), false);
  assert.equal(await page.locator('.scene-label.body').first().isVisible(), false);
  await page.click('#labels');
  await afterOpen(page, () => chooseFile(page, join(ctx.root, DEMO)));
  assert.equal(await page.isChecked('#labels'), true);
  assert.ok(await page.locator('.scene-label.body').first().isVisible());
  noProblems(page);
});

test("many bodies: as many names as fit without overlap, a followed one's first; the demo's two always named", async (ctx) => {
  const page = await openPage(ctx);
  const shownBodyNames = () => shownNames(page, 'body');
  // The demo: both names, wherever they fall.
  await sceneSample(page);
  assert.equal((await shownBodyNames()).length, 2);
  // 30 bodies side by side (sixdof synth): their names would pile up.
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-e2e-swarm-'));
  const file = join(dir, 'swarm_6D.tsv');
  execFileSync(join(ctx.root, 'build/native/sixdof'), ['synth', '-o', file, '--bodies', '30', '--mb', '1']);
  ctx.cleanup = async () => {
    await page.context().close();
    rmSync(dir, { recursive: true, force: true });
  };
  await afterOpen(page, () => chooseFile(page, file));
  assert.equal(await page.locator('.scene-label.body').count(), 30);
  assert.equal(await page.isChecked('#labels'), true);
  await sceneSample(page);
  const r = await shownBodyNames();
  assert.ok(r.length >= 3 && r.length < 30, `${r.length} of 30 body names shown`);
  assert.equal(overlapping(r), 0, 'shown body names overlap');
  // A followed body's name is placed first: one hidden by the others shows once followed.
  const hidden = await page.evaluate(() => [...document.querySelectorAll('.scene-label.body')].filter((e) => e.style.display === 'none').map((e) => e.textContent));
  const name = hidden[hidden.length - 1];
  await page.selectOption('#follow', { label: name });
  await sceneSample(page);
  assert.ok(await page.locator('.scene-label.body', { hasText: new RegExp(`^${name}$`) }).isVisible(), `followed ${name}, its name is hidden`);
  await shoot(page, ctx, 'swarm-names-1280x720.png');
  noProblems(page);
});

test('pointing at a marker names it; a click plots it and shows the Plots tab', async (ctx) => {
  const page = await openPage(ctx);
  await afterOpen(page, () => chooseFile(page, join(ctx.root, SAMPLES[0])));
  await page.evaluate(() => window.viewer.seek(1.2));
  await sceneSample(page);
  const target = await apartMarker(page);
  assert.ok(target, 'no marker stands apart on screen');
  const tip = page.locator('.scene-tip');
  assert.equal(await tip.isVisible(), false);
  await page.mouse.move(target.x + 1, target.y);
  await tip.waitFor({ state: 'visible', timeout: 5000 });
  const text = await tip.textContent();
  assert.ok(text.startsWith(target.name), `the tip says "${text}", not ${target.name}`);
  assert.match(text, /-?\d+\.\d, -?\d+\.\d, -?\d+\.\d mm/);
  assert.match(text, /click to plot/);
  const card = page.locator(`.plot-card[data-group="m${target.i}:position"]`);
  assert.equal(await card.count(), 0);
  await page.click('#tab-channels');
  await page.mouse.click(target.x + 1, target.y);
  await card.waitFor({ state: 'visible', timeout: 5000 });
  assert.equal(await page.getAttribute('#tab-plots', 'aria-selected'), 'true');
  await page.waitForFunction((sel) => {
    const c = document.querySelector(sel).getBoundingClientRect();
    const list = document.querySelector('#panel-plots').getBoundingClientRect();
    return c.top >= list.top - 1 && c.bottom <= list.bottom + 1;
  }, `.plot-card[data-group="m${target.i}:position"]`, { timeout: 5000 });
  assert.doesNotMatch(await tip.textContent(), /click to plot/);
  // The new plot's playhead line is at the same time as the others' (it was at the left edge
  // when a plot was mounted after its tab showed).
  const lines = await page.evaluate(() => [...document.querySelectorAll('.plot-card .plot-playhead')].map((l) => Math.round(l.getBoundingClientRect().left)));
  assert.ok(lines.length >= 2 && lines.every((x) => Math.abs(x - lines[0]) <= 1), `playhead lines at ${lines.join(', ')}`);
  await shoot(page, ctx, 'marker-tip-1280x720.png');
  // Away from every point: no tip.
  await page.mouse.move(5, 300);
  await tip.waitFor({ state: 'hidden', timeout: 5000 });
  noProblems(page);
});

test('a file dropped on the page opens', async (ctx) => {
  const page = await openPage(ctx);
  const text = readFileSync(join(ctx.root, SAMPLES[0]), 'latin1');
  await afterOpen(page, async () => {
    const dt = await page.evaluateHandle((t) => {
      const d = new DataTransfer();
      d.items.add(new File([t], 'dropped.tsv', { type: 'text/tab-separated-values' }));
      return d;
    }, text);
    await page.dispatchEvent('body', 'dragenter', { dataTransfer: dt });
    assert.equal(await page.isVisible('#drop-overlay'), true, 'no drop overlay while dragging');
    await page.dispatchEvent('body', 'drop', { dataTransfer: dt });
  });
  assert.deepEqual(await summary(page), cli(ctx, SAMPLES[0]));
  assert.equal(await page.isVisible('#drop-overlay'), false);
});

test('?url= opens a hosted file instead of the demo', async (ctx) => {
  const sample = readFileSync(join(ctx.root, SAMPLES[1]));
  // page.route does not see fetches that the offline service worker answers (it takes over the
  // page once installed, racing this open), so this test runs without it.
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  // Host a sample at a URL the preview server does not have (the network, not the parser).
  await page.route('**/hosted/capture.tsv', (r) => r.fulfill({ status: 200, body: sample, contentType: 'text/tab-separated-values' }));
  await page.goto(`${ctx.baseUrl}?url=hosted/capture.tsv`);
  await waitState(page, 'ready');
  assert.deepEqual(await summary(page), cli(ctx, SAMPLES[1]));
  assert.equal(await page.textContent('#file-name'), 'capture.tsv');
});

test('seeking moves a body: the 3D view differs between two times', async (ctx) => {
  const page = await openPage(ctx);
  await page.evaluate(() => window.viewer.seek(2.0));
  const a = await sceneSample(page);
  const sa = await state(page);
  await page.evaluate(() => window.viewer.seek(6.5));
  const b = await sceneSample(page);
  const sb = await state(page);
  assert.equal(sa.frame, 601);
  assert.equal(sb.frame, 1951);
  assert.ok(Math.abs(sb.time - 6.5) < 1e-9);
  const n = differing(a, b);
  assert.ok(n > 300, `only ${n} samples changed between t=2 s and t=6.5 s`);
  // And back: the same time draws the same picture (poses come from the data, not the history).
  await page.evaluate(() => window.viewer.seek(2.0));
  const c = await sceneSample(page);
  assert.ok(differing(a, c) < 20, 'seeking back did not restore the picture');
});

test('an untracked body is drawn stale at its last pose, never at the origin', async (ctx) => {
  const page = await openPage(ctx);
  // The demo's aircraft is untracked in frames 3391..3480 (11.300 s .. 11.597 s).
  await page.evaluate(() => window.viewer.seek(11.45));
  const label = page.locator('.scene-label.body', { hasText: 'aircraft' });
  await page.waitForFunction(() => [...document.querySelectorAll('.scene-label.body')].some((e) => e.classList.contains('stale')));
  assert.equal(await label.evaluate((e) => e.classList.contains('stale')), true);
  assert.equal(await label.isVisible(), true);
  await page.evaluate(() => window.viewer.seek(12.0));
  await page.waitForFunction(() => ![...document.querySelectorAll('.scene-label.body')].some((e) => e.classList.contains('stale')));
});

test('plots are drawn, follow the playhead and zoom', async (ctx) => {
  const page = await openPage(ctx);
  const ink = await plotInk(page);
  assert.equal(ink.length, 6, 'expected 6 plots (position, angles, residual for 2 bodies)');
  assert.ok(ink.every((n) => n > 300), `a plot is blank: ${ink}`);
  // Header values follow the playhead.
  await page.evaluate(() => window.viewer.seek(4.0));
  const x = await page.textContent('.plot-card[data-group="b0:position"] .legend-value');
  const line = readFileSync(join(ctx.root, DEMO), 'latin1').split('\r\n')[12 + 1200].split('\t');
  assert.equal(line[1], '4.00000');
  assert.ok(Math.abs(Number(x) - Number(line[2])) < 0.01, `header shows X ${x}, file has ${line[2]}`);
  // The playhead line sits where 4 s is.
  const pos = await page.evaluate(() => {
    const card = document.querySelector('.plot-card');
    const over = card.querySelector('.u-over').getBoundingClientRect();
    const ph = card.querySelector('.plot-playhead').getBoundingClientRect();
    return (ph.left + ph.width / 2 - over.left) / over.width;
  });
  assert.ok(Math.abs(pos - 4.0 / 15.99667) < 0.01, `playhead at ${pos}`);
  // Click seeks.
  const box = await page.locator('.plot-card .u-over').first().boundingBox();
  await page.mouse.click(box.x + box.width * 0.75, box.y + box.height / 2);
  const t = (await state(page)).time;
  assert.ok(Math.abs(t - 0.75 * 15.99667) < 0.1, `click seeked to ${t}`);
  // Drag zooms every plot and sets the loop range; double-click resets.
  await page.mouse.move(box.x + box.width * 0.25, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.4, box.y + box.height / 2, { steps: 5 });
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2, { steps: 5 });
  await page.mouse.up();
  const r = (await state(page)).range;
  assert.ok(r && Math.abs(r[0] - 4.0) < 0.15 && Math.abs(r[1] - 8.0) < 0.15, `zoom range ${JSON.stringify(r)}`);
  assert.ok((await plotInk(page)).every((n) => n > 300), 'a zoomed plot is blank');
  await page.mouse.dblclick(box.x + box.width * 0.5, box.y + box.height / 2);
  assert.equal((await state(page)).range, null);
  // Hiding a group removes its plot.
  await page.click('#tab-channels');
  await page.locator('.channel-item', { hasText: 'aircraft' }).locator('.chip', { hasText: 'Residual' }).click();
  assert.equal((await state(page)).plots, 5);
  assert.equal((await state(page)).visible.aircraft.residual, false);
  noProblems(page);
});

// Series k of plot `group`: its colour against its background, in the page and in the plots PNG
// (decoded by the page): { header, line, png, pngLine }: the contrast of the legend label's colour
// with the card's background, the plot canvas's pixels in that colour, the contrast with the
// PNG's background, and the PNG's pixels in that colour.
async function seriesContrast(page, png, group, k) {
  await usePngDecoder(page);
  return page.evaluate(async ([b64, group, k]) => {
    const rgb = (css) => css.match(/[\d.]+/g).slice(0, 3).map(Number);
    const lum = (c) => c.map((v) => v / 255).map((v) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4)).reduce((s, v, k) => s + v * [0.2126, 0.7152, 0.0722][k], 0);
    const contrast = (a, b) => (Math.max(lum(a), lum(b)) + 0.05) / (Math.min(lum(a), lum(b)) + 0.05);
    const inColour = (d, c) => {
      let n = 0;
      for (let i = 0; i < d.length; i += 4) n += d[i + 3] > 250 && [0, 1, 2].every((k) => Math.abs(d[i + k] - c[k]) <= 8) ? 1 : 0;
      return n;
    };
    const card = document.querySelector(`.plot-card[data-group="${group}"]`);
    const colour = rgb(getComputedStyle(card.querySelectorAll('.legend-label')[k]).color);
    let e = card;
    while (getComputedStyle(e).backgroundColor.replace(/\s/g, '').match(/^(rgba\(.*,0\)|transparent)$/)) e = e.parentElement;
    const canvas = card.querySelector('.plot-body canvas');
    const line = inColour(canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data, colour);
    const { data: d } = await window.decodePng(b64);
    return { header: contrast(colour, rgb(getComputedStyle(e).backgroundColor)), line, png: contrast(colour, [d[0], d[1], d[2]]), pngLine: inColour(d, colour) };
  }, [png, group, k]);
}

// The light theme darkens each series' colour to 4.5:1 (theme.js ink): Roll (orange) and Y (green)
// were at 1.9:1 on it; the dark theme keeps the colours.
test('light theme: Residual, Roll and Y read at 4.5:1 in their header, line and the plots PNG (Residual 4.5:1 on dark too)', async (ctx) => {
  const page = await openPage(ctx);
  for (const [theme, least] of [['light', 4.5], ['dark', 4.5]]) {
    await page.evaluate((t) => window.viewer.setTheme(t), theme);
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    const [dl] = await Promise.all([page.waitForEvent('download'), page.evaluate(() => window.viewer.exportAs('plots-png'))]);
    const png = readFileSync(await dl.path());
    writeFileSync(join(ctx.artifacts, `residual-plots-${theme}.png`), png);
    const series = theme === 'light' ? [['b0:residual', 0, 'Residual'], ['b1:angles', 0, 'Roll'], ['b1:position', 1, 'Y']] : [['b0:residual', 0, 'Residual']];
    for (const [group, k, name] of series) {
      const r = await seriesContrast(page, png.toString('base64'), group, k);
      assert.ok(r.header >= least, `${theme}: the ${name} label's contrast is ${r.header.toFixed(2)}:1`);
      assert.ok(r.line > 100, `${theme}: the ${name} line is not drawn in the label's colour (${r.line} pixels)`);
      assert.ok(r.png >= least, `${theme}: the ${name} colour's contrast in the plots PNG is ${r.png.toFixed(2)}:1`);
      assert.ok(r.pngLine > 100, `${theme}: the plots PNG has ${r.pngLine} pixels in the ${name} colour`);
    }
    await shoot(page, ctx, `residual-${theme}-1280x720.png`);
  }
  noProblems(page);
});

test('gaps are drawn as gaps: untracked frames are null in the plot data', async (ctx) => {
  const page = await openPage(ctx);
  const ink = async () =>
    page.evaluate(() => {
      const card = document.querySelector('.plot-card[data-group="b1:residual"]');
      const c = card.querySelector('canvas');
      const over = card.querySelector('.u-over').getBoundingClientRect();
      const cr = c.getBoundingClientRect();
      const k = c.width / cr.width;
      const g = c.getContext('2d');
      // A column in the middle of the gap (11.30 .. 11.597 s) and one just before it.
      const col = (t) => {
        const x = Math.round((over.left - cr.left + (t / 15.99667) * over.width) * k);
        const d = g.getImageData(x, Math.round((over.top - cr.top) * k), 1, Math.round(over.height * k)).data;
        let n = 0;
        // The residual's colour (#b07d00, theme.js RESIDUAL_COLOR), anti-aliased.
        for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 176) <= 30 && Math.abs(d[i + 1] - 125) <= 30 && d[i + 2] <= 50) n++;
        return n;
      };
      return { gap: col(11.45), before: col(10.0) };
    });
  await page.evaluate(() => window.viewer.seek(0));
  const r = await ink();
  assert.ok(r.before > 0, 'no residual line before the gap');
  assert.equal(r.gap, 0, 'the residual line crosses the tracking gap');
});

test('keyboard: space, arrows, shift+arrows, Home/End, [ ]', async (ctx) => {
  const page = await openPage(ctx);
  await page.click('.readout'); // focus the page, not a control
  assert.equal((await state(page)).playing, false);
  await page.keyboard.press('Space');
  assert.equal((await state(page)).playing, true);
  // On the playhead, not on a fixed wait: the first frames after an open can take a second on
  // software WebGL (the GPU process warming up).
  await page.waitForFunction(() => window.viewer.state().frame > 1, null, { timeout: 15_000 });
  await page.keyboard.press('Space');
  const s0 = await state(page);
  assert.equal(s0.playing, false);
  assert.ok(s0.frame > 1, 'playing did not advance');
  await page.keyboard.press('ArrowRight');
  assert.equal((await state(page)).frame, s0.frame + 1);
  await page.keyboard.press('Shift+ArrowRight');
  assert.equal((await state(page)).frame, s0.frame + 11);
  await page.keyboard.press('ArrowLeft');
  assert.equal((await state(page)).frame, s0.frame + 10);
  await page.keyboard.press('End');
  assert.equal((await state(page)).frame, 4800);
  await page.keyboard.press('Home');
  assert.equal((await state(page)).frame, 1);
  const speed = (await state(page)).speed;
  await page.keyboard.press(']');
  assert.ok((await state(page)).speed > speed, '] did not raise the speed');
  await page.keyboard.press('[');
  await page.keyboard.press('[');
  assert.ok((await state(page)).speed < speed, '[ did not lower the speed');
  // Space on a focused button plays/pauses once, not twice.
  await page.focus('#step-forward');
  await page.keyboard.press('Space');
  assert.equal((await state(page)).playing, true);
  await page.keyboard.press('Space');
  assert.equal((await state(page)).playing, false);
  // Typing in the channel filter is typing, not playback.
  await page.click('#tab-channels');
  await page.fill('.channel-filter', '');
  await page.focus('.channel-filter');
  await page.keyboard.press('Space');
  assert.equal((await state(page)).playing, false);
  noProblems(page);
});

test('playback runs in real time at the chosen speed and loops', async (ctx) => {
  const page = await openPage(ctx);
  // Time comes from the wall clock: slow frames (software WebGL on a busy machine, the GPU
  // process warming up after an open) skip ahead, they do not slow the capture down. Each frame
  // is checked: the time it shows is the wall time since play() times the speed, to within one
  // 60 Hz frame, however long the frames themselves took.
  for (const speed of [1, 2]) {
    const t = await page.evaluate(async (speed) => {
      window.viewer.pause();
      window.viewer.seek(1);
      document.querySelector('#speed').value = String(speed);
      document.querySelector('#speed').dispatchEvent(new Event('change'));
      const t0 = performance.now();
      window.viewer.play();
      // Registered after play(): in each frame this runs after the playhead's own callback.
      const seen = [];
      await new Promise((ok) => {
        const f = (now) => {
          // A frame's timestamp is when the frame began, which can be before play() was called
          // when the frame was already under way: the playhead then shows the start, as here.
          seen.push({ wall: Math.max(0, now - t0) / 1000, time: window.viewer.state().time - 1 });
          if (now - t0 < 1500 || seen.length < 4) requestAnimationFrame(f);
          else ok();
        };
        requestAnimationFrame(f);
      });
      const s = window.viewer.state();
      window.viewer.pause();
      return { seen, speed: s.speed };
    }, speed);
    assert.equal(t.speed, speed);
    const worst = t.seen.reduce((w, x) => (Math.abs(x.time - x.wall * speed) > Math.abs(w.time - w.wall * speed) ? x : w));
    const end = t.seen[t.seen.length - 1];
    assert.ok(end.time > 1.4 * speed, `played only ${end.time} s in ${end.wall} s at ${speed}x`);
    assert.ok(Math.abs(worst.time - worst.wall * speed) < 0.02 * speed + 0.02, `showed ${worst.time} s at ${worst.wall} s of wall time at ${speed}x`);
  }
  // Loop: the end wraps to the start.
  await page.click('#loop');
  const wrapped = await page.evaluate(async () => {
    window.viewer.seek(15.9);
    window.viewer.play();
    const t0 = performance.now();
    // Until the wrap, or 10 s: a slow first frame must not fail the test.
    while (window.viewer.state().time >= 15.9 && performance.now() - t0 < 10_000) await new Promise((ok) => setTimeout(ok, 50));
    await new Promise((ok) => requestAnimationFrame(ok));
    const s = window.viewer.state();
    window.viewer.pause();
    return s;
  });
  assert.equal(wrapped.playing, true);
  // At the start again, give or take what played while the machine was busy (1.19 s at load 26).
  assert.ok(wrapped.time < 3, `did not wrap: ${wrapped.time}`);
});

test('timeline: dragging scrubs', async (ctx) => {
  const page = await openPage(ctx);
  const box = await page.locator('#timeline').boundingBox();
  await page.mouse.move(box.x + box.width * 0.1, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2, { steps: 4 });
  const mid = (await state(page)).time;
  await page.mouse.move(box.x + box.width * 0.9, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  const end = (await state(page)).time;
  assert.ok(Math.abs(mid - 0.5 * 15.99667) < 0.2, `mid ${mid}`);
  assert.ok(Math.abs(end - 0.9 * 15.99667) < 0.2, `end ${end}`);
  assert.match(await page.textContent('#frame-now'), /^\d+$/);
});

test('a malformed file shows its error with line and column and keeps the open capture', async (ctx) => {
  const page = await openPage(ctx);
  await page.evaluate(() => window.viewer.seek(5));
  const before = await summary(page);
  const sceneBefore = await sceneSample(page);
  // Line 20 is frame 8; its 5th field is gimbal Z.
  const bad = demoExcerpt(ctx, 40, (l, n) => (n === 20 ? l.split('\t').map((f, i) => (i === 4 ? 'abc' : f)).join('\t') : l));
  await afterOpen(page, () => page.setInputFiles('#file-input', { name: 'broken_6D.tsv', mimeType: 'text/tab-separated-values', buffer: Buffer.from(bad) }), 'error');
  const text = await noticeText(page);
  assert.match(text, /broken_6D\.tsv/);
  assert.match(text, /Line 20, column 5/);
  assert.match(text, /'abc'/);
  assert.deepEqual(await summary(page), before, 'the previous capture was replaced');
  const sceneAfter = await sceneSample(page);
  assert.ok(sceneAfter.drawn > 400, 'the 3D view is blank after the failed open');
  assert.ok(differing(sceneBefore, sceneAfter) < 20, 'the 3D view changed after the failed open');
  assert.equal((await state(page)).time, 5);
  await shoot(page, ctx, 'error-1280x720.png');
  // The same funnel for window.viewer.load, and the next good open clears the error.
  const err = await page.evaluate(() => window.viewer.load('./no-such-file.tsv').then(() => null, (e) => e.message));
  assert.match(err, /404/);
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'error');
  assert.match(await noticeText(page), /no-such-file\.tsv/);
  await afterOpen(page, () => chooseFile(page, join(ctx.root, SAMPLES[0])));
  assert.equal(await noticeText(page), '');
});

test('names are text: <img onerror> in a body name and a file name runs nothing', async (ctx) => {
  const page = await openPage(ctx);
  let dialogs = 0;
  page.on('dialog', (d) => {
    dialogs++;
    d.dismiss().catch(() => {});
  });
  const evil = '<img src=x onerror=alert(1)>';
  const text = demoExcerpt(ctx, 300, (l, n) => {
    if (n === 10) return `BODY_NAMES\t${evil}\taircraft`;
    if (n === 12) return l.replace('gimbal X', `${evil} X`);
    return l;
  });
  await afterOpen(page, () =>
    page.setInputFiles('#file-input', { name: '<svg onload=alert(2)>.tsv', mimeType: 'text/plain', buffer: Buffer.from(text) }),
  );
  const s = await summary(page);
  assert.equal(s.items[0].name, evil);
  await page.waitForTimeout(300);
  assert.equal(dialogs, 0, 'a dialog opened: markup in a name ran');
  assert.equal(await page.locator('img[src="x"]').count(), 0, 'an <img> from a name is in the DOM');
  assert.equal(await page.locator('svg[onload]').count(), 0);
  assert.equal(await page.locator('.scene-label.body', { hasText: evil }).count(), 1);
  assert.equal(await page.locator('.plot-item', { hasText: evil }).count(), 3);
  // The 3D view's tip for that body, too (the excerpt's frame-count notice dismissed: Fit now
  // frames what moves, and the gimbal lies at the view's foot, under the notice).
  await page.click('#notice .notice-close');
  const at = await page.evaluate(() => window.viewer.screenPoint('b0'));
  assert.ok(at, 'the body is not drawn');
  await page.mouse.move(at.x, at.y);
  await page.locator('.scene-tip').waitFor({ state: 'visible', timeout: 5000 });
  assert.equal(await page.textContent('.scene-tip strong'), evil);
  assert.equal(await page.locator('img[src="x"]').count(), 0);
  assert.equal(await page.textContent('#file-name'), '<svg onload=alert(2)>.tsv');
  await page.click('#tab-info');
  assert.ok((await page.locator('#panel-info').textContent()).includes(evil));
});

test('events from the file are marked on the timeline and listed', async (ctx) => {
  const page = await openPage(ctx);
  const text = demoExcerpt(ctx, 600, (l, n) => (n === 11 ? `${l}\r\nEVENT\tRelease\t300\t0.99667` : l));
  await afterOpen(page, () => page.setInputFiles('#file-input', { name: 'events_6D.tsv', mimeType: 'text/plain', buffer: Buffer.from(text) }));
  assert.equal(await page.locator('.timeline-event').count(), 1);
  assert.match(await page.getAttribute('.timeline-event', 'title'), /Release/);
  await page.click('#tab-info');
  const info = await page.locator('#panel-info').textContent();
  assert.ok(info.includes('Release'));
  // The excerpt keeps NO_OF_FRAMES 4800 for 600 rows: the parser's warning is listed.
  assert.ok(info.includes('FRAME_COUNT_MISMATCH'), 'the parser warning is not in the Info panel');
  assert.ok(info.includes('NO_OF_FRAMES'), 'the metadata keys are not in the Info panel');
});

test('a channels-only export (analog) opens as plots and matches the CLI', async (ctx) => {
  const page = await openPage(ctx);
  const rows = ['NO_OF_SAMPLES\t2000', 'NO_OF_CHANNELS\t2', 'FREQUENCY\t1000', 'DATA_INCLUDED\tAnalog', 'CHANNEL_NAMES\tForce X\tTrigger', 'Sample\tTime\tForce X\tTrigger'];
  for (let i = 0; i < 2000; i++) rows.push(`${i + 1}\t${(i / 1000).toFixed(3)}\t${(20 * Math.sin(i / 80)).toFixed(6)}\t${(i >> 9) & 1 ? 5 : 0}`);
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-e2e-analog-'));
  const file = join(dir, 'force_a.tsv');
  writeFileSync(file, rows.join('\r\n') + '\r\n');
  ctx.cleanup = async () => {
    await page.context().close();
    rmSync(dir, { recursive: true, force: true });
  };
  await afterOpen(page, () => chooseFile(page, file));
  const s = await summary(page);
  assert.equal(s.kind, 'analog');
  assert.deepEqual(s, cli(ctx, file));
  assert.equal(await page.evaluate(() => document.body.classList.contains('no-3d')), true);
  const ink = await plotInk(page);
  assert.equal(ink.length, 2);
  assert.ok(ink.every((n) => n > 200), 'a plot is blank');
  // Back to a 3D capture: the 3D view returns.
  await afterOpen(page, () => chooseFile(page, join(ctx.root, DEMO)));
  assert.equal(await page.evaluate(() => document.body.classList.contains('no-3d')), false);
  assert.ok((await sceneSample(page)).drawn > 400);
});

test('a long open shows progress and can be cancelled; the open capture stays', async (ctx) => {
  const page = await openPage(ctx);
  const before = await summary(page);
  // ~80 MB: the demo's rows repeated with new frame numbers.
  const lines = demoText(ctx).split('\r\n');
  const head = lines.slice(0, 12);
  const rows = lines.slice(12).filter(Boolean);
  const out = [...head];
  let frame = 0;
  while (out.length * 300 < 80e6) for (const r of rows) out.push(`${++frame}${r.slice(r.indexOf('\t'))}`);
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-e2e-big-'));
  const big = join(dir, 'big_6D.tsv');
  writeFileSync(big, out.join('\r\n') + '\r\n');
  ctx.cleanup = async () => {
    await page.context().close();
    rmSync(dir, { recursive: true, force: true });
  };
  const cancelled = await cancelOnProgress(page);
  await page.setInputFiles('#file-input', big);
  const bar = await cancelled();
  assert.match(bar.text, /big_6D\.tsv/);
  assert.deepEqual([bar.onScreen, bar.uncovered], [true, true], 'the Cancel button could not be clicked');
  await waitState(page, 'ready');
  assert.deepEqual(await summary(page), before);
  assert.match(await noticeText(page), /cancelled/);
  assert.equal(await page.isVisible('#progress'), false);
});

test('screenshots at phone size (390x844, touch): demo and 3D markers', async (ctx) => {
  const page = await openPage(ctx, { width: 390, height: 844, touch: true });
  await page.evaluate(() => window.viewer.seek(11.0));
  // Touch on the timeline scrubs.
  const box = await page.locator('#timeline').boundingBox();
  await page.touchscreen.tap(box.x + box.width * 0.25, box.y + box.height / 2);
  const t = (await state(page)).time;
  assert.ok(Math.abs(t - 0.25 * 15.99667) < 0.3, `tap seeked to ${t}`);
  await shoot(page, ctx, 'demo-390x844.png');
  await afterOpen(page, () => page.setInputFiles('#file-input', join(ctx.root, SAMPLES[0])));
  await page.evaluate(() => window.viewer.seek(1.2));
  await shoot(page, ctx, 'markers-3d-390x844.png');
  // A tap on a marker plots it.
  await sceneSample(page);
  const target = await apartMarker(page);
  assert.ok(target, 'no marker stands apart on screen');
  await page.touchscreen.tap(target.x, target.y);
  const card = page.locator(`.plot-card[data-group="m${target.i}:position"]`);
  await card.waitFor({ state: 'visible', timeout: 5000 });
  assert.match(await card.textContent(), new RegExp(target.name));
  noProblems(page);
});
