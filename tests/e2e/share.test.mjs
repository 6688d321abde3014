// Share links: the view in the URL hash, reproduced in a new page; local-file links.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const SAMPLE = 'tests/data/samples/qtm-3d-2016-dynamic.tsv';

async function newPage(ctx, context, url) {
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console.error: ${m.text()}`);
  });
  page.problems = problems;
  await page.goto(url);
  await waitState(page, 'ready');
  return page;
}

const waitState = (page, s, timeout = 30_000) => page.waitForFunction((x) => document.body.dataset.state === x, s, { timeout });
const state = (page) => page.evaluate(() => window.viewer.state());
const frames2 = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));

// The view as the link carries it: time and range to 4 decimals, camera to 0.1 mm.
function viewOf(s) {
  const r4 = (v) => Number(v.toFixed(4));
  return {
    time: r4(s.time),
    range: s.range && s.range.map(r4),
    speed: s.speed,
    loop: s.loop,
    visible: s.visible,
    camera: s.camera,
  };
}

async function orbit(page) {
  const box = await page.locator('.scene-canvas').boundingBox();
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 90, y + 25, { steps: 6 });
  await page.mouse.up();
}

test('share link: time, range, speed, loop, channels and camera survive a new page; Copy link', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 } });
  ctx.cleanup = () => context.close();
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(ctx.baseUrl).origin });
  const page = await newPage(ctx, context, ctx.baseUrl);
  const before = await state(page);
  await orbit(page);
  await page.selectOption('#speed', '2');
  await page.click('#loop');
  await page.evaluate(() => {
    window.viewer.setRange(1.2, 4.5);
    window.viewer.seek(3.21);
  });
  const label = Object.keys(before.visible)[0];
  assert.ok(await page.evaluate((l) => window.viewer.setVisible(l, 'angles', false), label));
  const s1 = await state(page);
  assert.equal(s1.visible[label].angles, false);
  assert.notDeepEqual(s1.camera, before.camera, 'the drag did not move the camera');
  await page.waitForFunction(() => /[#&]t=3\.21(&|$)/.test(location.hash) && /speed=2/.test(location.hash), null, { timeout: 5000 });
  await page.evaluate(() => {
    const t = document.querySelector('#toast');
    window.__toasts = [];
    new MutationObserver(() => !t.hidden && window.__toasts.push(t.textContent)).observe(t, { attributes: true, childList: true });
  });
  await page.click('#share-button');
  await page.waitForFunction(() => window.__toasts.length > 0, null, { timeout: 5000 });
  assert.equal(await page.evaluate(() => window.__toasts[0]), 'Link copied');
  await page.screenshot({ path: join(ctx.artifacts, 'share-link-toast-1280x720.png') });
  const link = await page.evaluate(() => navigator.clipboard.readText());
  assert.equal(link, await page.evaluate(() => location.href), 'the copied link is not the address bar');
  assert.match(link, /#t=3\.21&range=1\.2,4\.5&loop=1&speed=2&cam=[-0-9.,]+&show=/);

  const page2 = await newPage(ctx, context, link);
  await frames2(page2);
  const s2 = await state(page2);
  assert.deepEqual(viewOf(s2), viewOf(s1));
  assert.equal(s2.time, 3.21);
  await page2.waitForTimeout(300);
  await page2.screenshot({ path: join(ctx.artifacts, 'share-link-opened-1280x720.png') });
  assert.deepEqual(s2.range, [1.2, 4.5]);
  assert.deepEqual(page.problems, []);
  assert.deepEqual(page2.problems, []);
});

test('share link: playing never adds history entries, rewrites the address only every 2 s, and the hash follows the time on pause', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 } });
  ctx.cleanup = () => context.close();
  const page = await newPage(ctx, context, ctx.baseUrl);
  const h0 = await page.evaluate(() => history.length);
  await page.waitForTimeout(400); // the address written after the open
  // Each rewrite is a same-document navigation (the page's icon is fetched again): counted.
  await page.evaluate(() => {
    window.__writes = [];
    const replace = history.replaceState.bind(history);
    history.replaceState = (...a) => (window.__writes.push(performance.now()), replace(...a));
    window.viewer.play();
  });
  await page.waitForTimeout(2500);
  const writes = await page.evaluate(() => window.__writes.length);
  assert.ok(writes <= 2, `the address was rewritten ${writes} times in 2.5 s of playing`);
  await page.evaluate(() => window.viewer.pause());
  await page.waitForTimeout(400);
  assert.equal(await page.evaluate(() => history.length), h0);
  const { time, hash } = await page.evaluate(() => ({ time: window.viewer.state().time, hash: location.hash }));
  assert.ok(time > 0.5, `did not play (${time})`);
  assert.equal(Number(new URLSearchParams(hash.slice(1)).get('t')), Number(time.toFixed(4)));
});

test('share link: a local file link asks for its file; the same file restores the view, another warns', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 } });
  ctx.cleanup = () => context.close();
  const page = await newPage(ctx, context, ctx.baseUrl);
  const file = join(ctx.root, SAMPLE);
  const choose = async (p, f) => {
    const [chooser] = await Promise.all([p.waitForEvent('filechooser'), p.click('#open-button')]);
    await chooser.setFiles(f);
  };
  await choose(page, file);
  await page.waitForFunction(() => /file=qtm-3d-2016-dynamic\.tsv/.test(document.title + location.hash) && /hash=s256/.test(location.hash));
  await page.evaluate(() => window.viewer.seek(1.5));
  await page.waitForFunction(() => /t=1\.5(&|$)/.test(location.hash));
  const link = await page.evaluate(() => location.href);
  assert.match(link, /file=qtm-3d-2016-dynamic\.tsv&size=\d+&hash=s256:[0-9a-f]{32}/);

  const page2 = await newPage(ctx, context, link);
  assert.equal((await state(page2)).visible && (await page2.evaluate(() => window.viewer.summary().kind)), '6D', 'the demo did not open');
  const size = readFileSync(file).length;
  const notice = await page2.textContent('#notice');
  assert.match(notice, new RegExp(`This link is for qtm-3d-2016-dynamic\\.tsv \\(${Math.round(size / 1e3)} kB\\)`));
  assert.match(notice, /Drop that file to restore the view/);
  await page2.screenshot({ path: join(ctx.artifacts, 'share-local-notice-1280x720.png') });
  assert.equal(page2.url(), link, 'the link left the address bar before it was answered');
  await choose(page2, file);
  await page2.waitForFunction(() => window.viewer.state().time === 1.5);
  assert.equal(await page2.isVisible('#notice'), false);

  // A different file: opens, warns, keeps its own view.
  const page3 = await newPage(ctx, context, link);
  await choose(page3, join(ctx.root, 'tests/data/samples/qtm-3d-2024-file-version-2.tsv'));
  await page3.waitForFunction(() => /not the file of the link/.test(document.querySelector('#notice').textContent));
  assert.equal((await state(page3)).time !== 1.5, true);
});

test('share link and export: screenshots at phone size (390x844, touch)', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, hasTouch: true, isMobile: true });
  ctx.cleanup = () => context.close();
  const page = await newPage(ctx, context, ctx.baseUrl);
  // Every top-bar button is on screen and not covered.
  for (const id of ['#share-button', '#export-button', '#help-button', '#open-button']) {
    const b = await page.locator(id).boundingBox();
    assert.ok(b && b.x >= 0 && b.x + b.width <= 390 && b.height >= 32, `${id} is off screen or too small: ${JSON.stringify(b)}`);
  }
  await page.tap('#share-button');
  await page.waitForTimeout(300);
  await page.screenshot({ path: join(ctx.artifacts, 'share-toast-390x844.png') });
  await page.tap('#export-button');
  const m = await page.locator('#export-menu').boundingBox();
  assert.ok(m.x >= 0 && m.x + m.width <= 390, `the export menu is off screen: ${JSON.stringify(m)}`);
  await page.screenshot({ path: join(ctx.artifacts, 'export-menu-390x844.png') });
});
