// Finding things and small fixes (issue 31): the names laid out again when the 3D view comes
// back, the trail length from a link, the offline message, the phone's bars, the Info tables and
// the top bar's description at 1280 px; screenshots in tests/artifacts/finding-*.png.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterOpen } from './open.mjs';

export const tests = [];
// A page on software WebGL opens in about 10 s, but in over 60 s on a loaded machine.
const test = (name, fn) => tests.push({ name, fn, timeout: 240_000 });

const waitReady = (page) => page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 60_000 });
const frames = (page, n = 3) => page.evaluate((k) => new Promise((ok) => { const step = (i) => (i ? requestAnimationFrame(() => step(i - 1)) : ok()); step(k); }), n);

// A page of `context` at the viewer's address + hash, once it is ready; page.problems collects
// the page's errors.
async function visit(ctx, context, hash = '') {
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && problems.push(`console.error: ${m.text()}`));
  page.problems = problems;
  await page.goto(ctx.baseUrl + hash, { waitUntil: 'domcontentloaded', timeout: 60_000 });
  await waitReady(page);
  await frames(page, 2);
  return page;
}

async function open(ctx, viewport, hash = '', options = {}) {
  const context = await ctx.browser.newContext({ viewport, ...options });
  ctx.cleanup = () => context.close();
  return { page: await visit(ctx, context, hash), context };
}

const pick = (page, files) => afterOpen(page, () => page.setInputFiles('#file-input', files));

// The shown names and ticks of the 3D view: pairs that overlap, and those under a control.
const labelLayout = (page) =>
  page.evaluate(() => {
    const hit = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    const shown = [...document.querySelectorAll('.scene-label')].filter((e) => e.style.display !== 'none' && e.getClientRects().length);
    const boxes = shown.map((e) => [e.textContent, e.getBoundingClientRect()]);
    const overlapping = [];
    for (let i = 0; i < boxes.length; i++) for (let k = i + 1; k < boxes.length; k++) if (hit(boxes[i][1], boxes[k][1])) overlapping.push(`${boxes[i][0]} | ${boxes[k][0]}`);
    const controls = [...document.querySelectorAll('.view-tools > :not(.tool-more-menu), .tool-more-menu > *, .scale-badge, .axes-legend')].map((e) => e.getBoundingClientRect()).filter((r) => r.width > 0);
    const covered = boxes.filter(([, r]) => controls.some((c) => hit(r, c))).map(([t]) => t);
    return { shown: boxes.length, overlapping, covered };
  });

test('finding: names and ticks laid out again after a file without a 3D view (1280x720)', async (ctx) => {
  const { page } = await open(ctx, { width: 1280, height: 720 });
  const data = join(ctx.root, 'tests/data/fixtures');
  await pick(page, join(data, 'analog.tsv'));
  assert.equal(await page.evaluate(() => document.body.classList.contains('no-3d')), true);
  await pick(page, join(data, '3d-modern.tsv'));
  await frames(page, 4);
  const after = await labelLayout(page);
  await page.screenshot({ path: join(ctx.artifacts, 'finding-names-after-no-3d.png') });
  assert.ok(after.shown > 0, 'no name shown');
  assert.deepEqual(after.overlapping, [], 'names or ticks lie over each other');
  assert.deepEqual(after.covered, [], 'names or ticks under the toolbar or a legend');
  assert.deepEqual(page.problems, []);
});

test('finding: the trail length comes back from a link (slider, text, next link); 0 is off', async (ctx) => {
  const { page, context } = await open(ctx, { width: 1280, height: 720 }, '#t=2&trail=6.5');
  const read = () => page.evaluate(() => ({ value: document.querySelector('#trail').value, text: document.querySelector('#trail-value').textContent, link: window.viewer.link() }));
  let r = await read();
  assert.equal(r.value, '6.5');
  assert.equal(r.text, '6.5 s');
  assert.match(r.link, /[#&]trail=6\.5(&|$)/);
  await page.evaluate(() => {
    const s = document.querySelector('#trail');
    s.value = '0';
    s.dispatchEvent(new Event('input', { bubbles: true }));
  });
  r = await read();
  assert.equal(r.text, 'off');
  assert.match(r.link, /[#&]trail=0(&|$)/);
  const again = await visit(ctx, context, `#${r.link.split('#')[1]}`);
  assert.equal(await again.evaluate(() => document.querySelector('#trail-value').textContent), 'off');
  assert.deepEqual(page.problems, []);
});

test('finding: offline, a link to a file never fetched says the device is offline, not CORS', async (ctx) => {
  if (!ctx.distDir) return console.log('      skipped: needs the built site (not --dev)');
  const { page, context } = await open(ctx, { width: 1280, height: 720 }, '', { serviceWorkers: 'allow' });
  // The viewer cached (the service worker), then the network off.
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    for (let i = 0; i < 200 && !(await caches.keys()).some((k) => k.startsWith('sixdof-')); i++) await new Promise((ok) => setTimeout(ok, 100));
  });
  await context.setOffline(true);
  const url = 'http://127.0.0.1:9/trials/walk.tsv';
  for (const hash of [`?url=${encodeURIComponent(url)}`, `#src=${url}`]) {
    await page.goto(ctx.baseUrl + hash, { waitUntil: 'domcontentloaded', timeout: 60_000 });
    await page.waitForFunction(() => !document.querySelector('#notice').hidden && document.querySelector('#notice').dataset.kind === 'error', null, { timeout: 60_000 });
    const text = await page.evaluate(() => document.querySelector('#notice').textContent);
    assert.match(text, /this device is offline/, text);
    assert.doesNotMatch(text, /CORS|cross-origin/i, text);
  }
  await page.screenshot({ path: join(ctx.artifacts, 'finding-offline.png') });
  await context.setOffline(false);
});

// The phone's bars: what shows of Follow, Compare and the total time, and whether anything is
// off the screen or the page wider than it.
const phoneBars = (page) =>
  page.evaluate(() => {
    const q = (s) => document.querySelector(s);
    const onScreen = (e) => {
      const r = e.getBoundingClientRect();
      return e.getClientRects().length > 0 && r.width > 0 && r.left >= 0 && r.right <= innerWidth && r.top >= 0 && r.bottom <= innerHeight;
    };
    const top = [...document.querySelectorAll('.top-actions > .btn, .top-actions .menu-wrap > .btn')].filter((e) => e.getClientRects().length);
    return {
      scrollWidth: document.documentElement.scrollWidth,
      innerWidth,
      followLabel: onScreen(q('#follow').closest('label').querySelector('span')) ? q('#follow').closest('label').querySelector('span').textContent : null,
      compare: onScreen(q('#compare-button')),
      total: onScreen(q('#time-end')) ? q('#time-end').textContent : null,
      topOff: top.filter((e) => !onScreen(e)).map((e) => e.id),
      topRows: new Set(top.map((e) => Math.round(e.getBoundingClientRect().top))).size,
      toolsOff: [...document.querySelectorAll('.view-tools > *')].filter((e) => e.getClientRects().length && !onScreen(e)).map((e) => e.id || e.className),
      readoutBeside: ((a, b) => a.top < b.bottom && b.top < a.bottom)(q('.transport-buttons').getBoundingClientRect(), q('.readout').getBoundingClientRect()),
    };
  });

test('finding: the phone toolbar (390x844) labels Follow, offers Compare, shows the total time; the page is never wider than the screen', async (ctx) => {
  for (const [width, height] of [[390, 844], [360, 780]]) {
    const { page, context } = await open(ctx, { width, height }, '#t=2&range=1.2,4.5&loop=1', { hasTouch: true, isMobile: true });
    for (const t of [2, 15.9]) {
      await page.evaluate((s) => window.viewer.seek(s), t);
      await frames(page, 2);
      const b = await phoneBars(page);
      const at = `${width}x${height} at ${t} s`;
      // A phone widens its layout viewport (innerWidth) to a page wider than the screen.
      assert.ok(b.scrollWidth <= width && b.innerWidth === width, `${at}: the page is ${b.scrollWidth} px wide (layout ${b.innerWidth} px) on a ${width} px screen`);
      assert.equal(b.followLabel, 'Follow', at);
      assert.equal(b.compare, true, `${at}: no Compare button on screen`);
      assert.equal(b.total, '15.997', `${at}: the total time`);
      assert.deepEqual(b.topOff, [], `${at}: top bar buttons off the screen`);
      assert.equal(b.topRows, 1, `${at}: the top bar's buttons in one row`);
      assert.deepEqual(b.toolsOff, [], `${at}: 3D toolbar parts off the screen`);
      assert.equal(b.readoutBeside, true, `${at}: the readout beside the buttons`);
    }
    await page.screenshot({ path: join(ctx.artifacts, `finding-phone-${width}.png`) });
    assert.deepEqual(page.problems, []);
    await context.close();
  }
});

// The Info tab's tables wider than the panel (or scrolling sideways), and the words and values
// (a number with its unit, a time span) drawn over two lines; and the top bar's description:
// whether it or the file's name is cut, and its parts each on one line.
const layoutAt1280 = (page) =>
  page.evaluate(() => {
    const panel = document.querySelector('#panel-info');
    const right = panel.getBoundingClientRect().right;
    const wide = [...panel.querySelectorAll('table')]
      .filter((t) => t.getBoundingClientRect().right > right + 0.5 || (t.parentElement.scrollWidth > t.parentElement.clientWidth + 0.5))
      .map((t) => t.className);
    const range = document.createRange();
    const broken = [];
    for (const cell of panel.querySelectorAll('td, th')) {
      const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const re = /-?[\d.]+ – -?[\d.]+ s|-?[\d.]+ (?:Hz|s|mm|fr|N|%)(?![\w])|[^\s–]+/g;
        for (let m = re.exec(n.data); m; m = re.exec(n.data)) {
          range.setStart(n, m.index);
          range.setEnd(n, m.index + m[0].length);
          if (new Set([...range.getClientRects()].filter((r) => r.width > 0).map((r) => Math.round(r.top))).size > 1) broken.push(m[0]);
        }
      }
    }
    const meta = document.querySelector('#file-meta');
    const name = document.querySelector('#file-name');
    return {
      wide,
      broken: [...new Set(broken)],
      metaCut: meta.scrollWidth > meta.clientWidth + 0.5 || meta.getBoundingClientRect().right > document.querySelector('.top-actions').getBoundingClientRect().left,
      partsBroken: [...meta.querySelectorAll('.meta-part')].filter((p) => p.getClientRects().length > 1).map((p) => p.textContent),
      nameCut: name.scrollWidth > name.clientWidth + 0.5,
      meta: meta.textContent,
    };
  });

// The 3D view's badges (the scale, the force legend, the axes legend): the contrast of each one's
// text on its background (over the view's own colour), and whether that background is light.
const badgeInk = (page) =>
  page.evaluate(() => {
    const rgba = (c) => (c.match(/[\d.]+/g) ?? []).map(Number);
    const lum = ([r, g, b]) => {
      const f = (v) => ((v /= 255) <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
      return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
    };
    const under = rgba(getComputedStyle(document.querySelector('.viewport')).backgroundColor);
    return [...document.querySelectorAll('.scale-badge, .force-legend')].filter((e) => e.getClientRects().length && e.textContent).map((e) => {
      const s = getComputedStyle(e);
      const [r, g, b, a = 1] = rgba(s.backgroundColor);
      const bg = [r, g, b].map((v, i) => v * a + under[i] * (1 - a));
      const fg = lum(rgba(s.color));
      const back = lum(bg);
      return { what: e.className, contrast: (Math.max(fg, back) + 0.05) / (Math.min(fg, back) + 0.05), light: back > 0.5 };
    });
  });

test('finding: the Info tables fit the panel at 1280x720 without breaking words or values; the top bar says all of its description (and at 1024 px)', async (ctx) => {
  const { page } = await open(ctx, { width: 1280, height: 720 });
  const dir = join(ctx.root, 'tests/data/measurement');
  // The walk measurement under the long names of a real lab's export.
  const long = 'qtm-running-JDX_S999_run_0021';
  const files = ['walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_s_Walker.tsv', 'walk_01_a.tsv', 'walk_01_f_1.tsv', 'walk_01_f_2.tsv'].map((f) => ({
    name: f.replace('walk_01', long),
    mimeType: 'text/tab-separated-values',
    buffer: readFileSync(join(dir, f)),
  }));
  // At 1024 px the demo's description is whole too (the brand and two buttons give up their words).
  await page.setViewportSize({ width: 1024, height: 768 });
  await frames(page, 2);
  const narrow = await layoutAt1280(page);
  assert.equal(narrow.metaCut, false, `the demo at 1024 px: the description is cut: ${narrow.meta}`);
  assert.equal(narrow.nameCut, false, 'the demo at 1024 px: the name is cut');
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.click('#tab-info');
  for (const [what, open] of [['the demo', null], ['a measurement of six files', () => pick(page, files)]]) {
    if (open) await open();
    await page.waitForFunction(() => document.querySelector('[data-testid="info-stats"]')?.dataset.ready, null, { timeout: 30_000 });
    await frames(page, 2);
    for (const theme of ['dark', 'light']) {
      if (theme === 'light') await page.click('#theme-button');
      const r = await layoutAt1280(page);
      assert.deepEqual(r.wide, [], `${what}, ${theme}: tables wider than the panel`);
      assert.deepEqual(r.broken, [], `${what}, ${theme}: words or values broken over two lines`);
      assert.equal(r.metaCut, false, `${what}, ${theme}: the description is cut: ${r.meta}`);
      assert.deepEqual(r.partsBroken, [], `${what}, ${theme}`);
      assert.equal(r.nameCut, false, `${what}, ${theme}: the name is cut`);
      const badges = await badgeInk(page);
      for (const b of badges) {
        assert.ok(b.contrast >= 4.5, `${what}, ${theme}: ${b.what} reads at ${b.contrast.toFixed(2)}:1`);
        assert.equal(b.light, theme === 'light', `${what}, ${theme}: ${b.what} is ${b.light ? 'light' : 'dark'}`);
      }
      if (open) assert.ok(badges.some((b) => b.what.includes('force-legend')), `${what}: no force legend`);
      await page.screenshot({ path: join(ctx.artifacts, `finding-info-${open ? 'measurement' : 'demo'}-1280-${theme}.png`) });
      if (theme === 'light') await page.click('#theme-button');
    }
  }
  assert.deepEqual(page.problems, []);
});

test('finding: a mesh is attached with a body row\'s Mesh… button and a file chooser, on a phone (390x844, touch)', async (ctx) => {
  const { page } = await open(ctx, { width: 390, height: 844 }, '', { hasTouch: true, isMobile: true });
  await page.tap('#tab-channels');
  const button = page.locator('[data-item-id="b0"] .mesh-btn');
  assert.equal(await button.textContent(), 'Mesh…');
  assert.equal(await page.locator('[data-item-id^="m"] .mesh-btn').count(), 0, 'a Mesh… button on a marker');
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), button.tap()]);
  await chooser.setFiles(join(ctx.root, 'tests/data/meshes/cube-600mm.stl'));
  await page.waitForFunction(() => window.viewer.sceneStats()?.glyphs?.b0?.mesh === true, null, { timeout: 30_000 });
  await page.waitForFunction(() => document.querySelector('[data-item-id="b0"] .mesh-btn').textContent === 'Change mesh…');
  assert.equal(await page.evaluate(() => window.viewer.sceneStats().glyphs.b1?.mesh ?? false), false, 'the other body got it too');
  await page.screenshot({ path: join(ctx.artifacts, 'finding-mesh-button-390.png') });
  assert.deepEqual(page.problems, []);
});

test('finding: the help says where each task is (derived series, statistics, compare, export, force plates, meshes, presentation), naming the page\'s own controls', async (ctx) => {
  for (const [viewport, options] of [[{ width: 1280, height: 720 }, {}], [{ width: 390, height: 844 }, { hasTouch: true, isMobile: true }]]) {
    const { page, context } = await open(ctx, viewport, '', options);
    await page.click('#tab-channels'); // the Channels tab's controls, built on open
    const body = await page.evaluate(() => document.querySelector('[data-item-id="b0"]') !== null);
    assert.ok(body);
    await page.click('#help-button');
    const help = await page.evaluate(() => ({
      tasks: [...document.querySelectorAll('#help-tasks tr')].map((tr) => [tr.cells[0].textContent, tr.cells[1].textContent]),
      keys: document.querySelectorAll('#help-keys tr').length,
      box: document.querySelector('#help-dialog').getBoundingClientRect().toJSON(),
      page: [...document.querySelectorAll('button, summary, label, [role=tab]')].map((e) => `${e.textContent.trim()}|${e.getAttribute('aria-label') ?? ''}`).join('\n'),
    }));
    const names = help.tasks.map(([t]) => t);
    for (const t of ['Derived series', 'Statistics over a range', 'Compare two trials', 'Export', 'Force plates', 'Meshes', 'Present']) assert.ok(names.includes(t), `no help on ${t}: ${names.join(', ')}`);
    assert.ok(help.keys > 10, 'the keys and gestures are gone');
    // Each control the help names is on the page under that name.
    const text = help.tasks.map(([, how]) => how).join(' ');
    for (const control of ['New plot…', 'Add a derived series', 'Compare…', 'Export', 'Mesh…', 'Present', 'Copy link', 'Frame', 'Show', 'Info', 'Channels']) {
      assert.ok(text.includes(control), `the help does not name ${control}`);
      assert.ok(help.page.includes(control), `the help names ${control}, which the page does not have`);
    }
    assert.ok(help.box.top >= 0 && help.box.bottom <= viewport.height && help.box.right <= viewport.width, `the help off the screen: ${JSON.stringify(help.box)}`);
    for (const theme of ['dark', 'light']) {
      if (theme === 'light') await page.evaluate(() => document.querySelector('#theme-button').click());
      await frames(page, 2);
      await page.waitForTimeout(400); // the theme's colour transition
      await page.screenshot({ path: join(ctx.artifacts, `finding-help-${viewport.width}-${theme}.png`) });
    }
    assert.deepEqual(page.problems, []);
    await context.close();
  }
});
