// Presentation mode, the light theme and small screens: larger type at a projector's size, the
// #present=1 link, the scene's clear colour per theme, the phone toolbar, the help at 720 px; and
// screenshots at projector, laptop, tablet and phone sizes in tests/artifacts/present-*.png.
import assert from 'node:assert/strict';
import { join } from 'node:path';

export const tests = [];
// A 1920x1080 page on software WebGL opens in about 10 s, but in over 60 s on a loaded machine.
const test = (name, fn) => tests.push({ name, fn, timeout: 240_000 });

const waitReady = (page) => page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 60_000 });
const frames2 = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
const state = (page) => page.evaluate(() => window.viewer.state());

async function open(ctx, viewport, hash = '') {
  const context = await ctx.browser.newContext({ viewport });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  page.on('console', (m) => m.type() === 'error' && problems.push(`console.error: ${m.text()}`));
  page.problems = problems;
  await page.goto(ctx.baseUrl + hash, { waitUntil: 'domcontentloaded', timeout: 60_000 });
  await waitReady(page);
  await frames2(page);
  return page;
}

// Computed font sizes (px) of a 3D toolbar button and the play button.
const fontSizes = (page) =>
  page.evaluate(() => {
    const px = (el) => parseFloat(getComputedStyle(el).fontSize);
    return { toolbar: px(document.querySelector('.view-tools .btn')), play: px(document.querySelector('#play')) };
  });

// A plot's tick font in CSS px: uPlot draws the axis values on the canvas, and the axes' font
// (the y axis is drawn last) stays on its 2D context.
const plotTickFont = (page) =>
  page.evaluate(() => {
    const ctx = document.querySelector('.plot-card .uplot canvas').getContext('2d');
    return parseFloat(/([0-9.]+)px/.exec(ctx.font)[1]) / (window.devicePixelRatio || 1);
  });

// The brightest of a few pixels of the 3D canvas near its corners (the clear colour shows there).
const sceneCorner = (page) =>
  page.evaluate(() => {
    const src = document.querySelector('.scene-canvas');
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const at = (x, y) => [...g.getImageData(x, y, 1, 1).data.slice(0, 3)];
    return [at(3, 3), at(c.width - 4, 3), at(3, c.height - 4), at(c.width - 4, c.height - 4)];
  });

const shot = (ctx, page, name) => page.screenshot({ path: join(ctx.artifacts, `present-${name}.png`) });

test('present: larger type at 1920x1080 than off, restored by setPresentation(false); the link keeps it', async (ctx) => {
  const page = await open(ctx, { width: 1920, height: 1080 });
  const off = { ...(await fontSizes(page)), tick: await plotTickFont(page) };
  await shot(ctx, page, '1920-dark-off');
  assert.equal((await state(page)).presentation, false);
  await page.evaluate(() => window.viewer.setPresentation(true));
  await frames2(page);
  await frames2(page);
  const on = { ...(await fontSizes(page)), tick: await plotTickFont(page) };
  const s = await state(page);
  assert.equal(s.presentation, true);
  assert.ok(on.toolbar >= off.toolbar * 1.3, `toolbar font ${off.toolbar} -> ${on.toolbar}`);
  assert.ok(on.play >= off.play * 1.3, `transport font ${off.play} -> ${on.play}`);
  assert.ok(on.tick >= off.tick * 1.3, `plot tick font ${off.tick} -> ${on.tick}`);
  assert.equal(await page.locator('#share-button').isVisible(), false, 'non-essential controls hide');
  assert.equal(await page.locator('#play').isVisible(), true);
  assert.equal(await page.locator('.view-tools [data-view="top"]').isVisible(), true);
  await page.waitForFunction(() => location.hash.includes('present=1'));
  assert.match(await page.evaluate(() => window.viewer.link()), /present=1/);
  await shot(ctx, page, '1920-dark-on');
  await page.evaluate(() => window.viewer.setPresentation(false));
  await frames2(page);
  await frames2(page);
  const back = { ...(await fontSizes(page)), tick: await plotTickFont(page) };
  assert.deepEqual(back, off, 'setPresentation(false) restores the sizes');
  assert.equal((await state(page)).presentation, false);
  await page.waitForFunction(() => !location.hash.includes('present=1'));
  assert.equal(await page.locator('#share-button').isVisible(), true);
  assert.deepEqual(page.problems, []);
});

test('present: a chosen plot large at 1920x1080; P turns it on, Esc leaves', async (ctx) => {
  const page = await open(ctx, { width: 1920, height: 1080 });
  await page.keyboard.press('p');
  await frames2(page);
  assert.equal((await state(page)).presentation, true, 'P turns it on');
  const id = await page.evaluate(() => document.querySelector('.plot-card').dataset.group);
  await page.selectOption('#present-focus', id);
  await frames2(page);
  await frames2(page);
  const big = await page.evaluate(() => document.querySelector('.plot-card.present-chosen canvas').getBoundingClientRect().height);
  assert.ok(big > 600, `the chosen plot is large: ${big} px`);
  assert.equal(await page.locator('#viewport').isVisible(), false);
  await shot(ctx, page, '1920-dark-on-plot');
  await page.selectOption('#present-focus', 'scene');
  await frames2(page);
  assert.equal(await page.locator('#viewport').isVisible(), true);
  await page.keyboard.press('Escape');
  await frames2(page);
  assert.equal((await state(page)).presentation, false, 'Esc leaves');
  assert.deepEqual(page.problems, []);
});

const SAMPLE_53 = 'tests/data/samples/qtm-3d-2016-dynamic.tsv'; // 53 markers, 4 of them plotted on open

// The picker's entries as { value, group }: group is the label of its <optgroup>, or ''.
const pickerEntries = (page) =>
  page.evaluate(() => [...document.querySelectorAll('#present-focus option')].map((o) => ({ value: o.value, group: o.parentElement.tagName === 'OPTGROUP' ? o.parentElement.label : '' })));

test('present: Show offers every plot of the capture, and one not shown is shown large (1920x1080)', async (ctx) => {
  const page = await open(ctx, { width: 1920, height: 1080 });
  await page.setInputFiles('#file-input', join(ctx.root, SAMPLE_53));
  await page.waitForFunction(() => document.querySelector('.file-name')?.textContent.includes('qtm-3d-2016') && document.body.dataset.state === 'ready', null, { timeout: 60_000 });
  await frames2(page);
  const shownBefore = await page.evaluate(() => [...document.querySelectorAll('.plot-card')].map((c) => c.dataset.group));
  assert.ok(shownBefore.length < 53 && !shownBefore.includes('m30:position'), `plotted on open: ${shownBefore}`);
  await page.evaluate(() => window.viewer.setPresentation(true));
  await frames2(page);
  const entries = await pickerEntries(page);
  assert.equal(entries.length, 2 + 53, 'the 3D view, both, and each of the 53 markers\' plots');
  assert.deepEqual(entries.filter((e) => !e.group).map((e) => e.value), ['scene', 'both', ...shownBefore], 'the shown plots first, as before');
  assert.ok(entries.some((e) => e.value === 'm30:position' && e.group === 'Not shown'), 'a plot not shown is under "Not shown"');

  await page.selectOption('#present-focus', 'm30:position');
  await frames2(page);
  await frames2(page);
  await page.waitForFunction(() => document.querySelector('.plot-card.present-chosen canvas')?.getBoundingClientRect().height > 600, null, { timeout: 10_000 });
  const chosen = await page.evaluate(() => {
    const card = document.querySelector('.plot-card.present-chosen');
    return { group: card.dataset.group, name: card.querySelector('.plot-item').textContent, shown: [...document.querySelectorAll('.plot-card')].filter((c) => c.offsetParent).length };
  });
  assert.deepEqual(chosen, { group: 'm30:position', name: 'L_TTC', shown: 1 }, 'the chosen plot alone, large');
  assert.equal(await page.locator('#viewport').isVisible(), false);
  assert.equal(await page.inputValue('#present-focus'), 'm30:position');
  assert.ok((await pickerEntries(page)).some((e) => e.value === 'm30:position' && !e.group), 'now listed with the shown plots');
  await shot(ctx, page, '1920-dark-on-not-shown');
  // Leaving presentation keeps it plotted (what the user asked to see).
  await page.evaluate(() => window.viewer.setPresentation(false));
  await frames2(page);
  assert.equal((await state(page)).visible.L_TTC.position, true);
  assert.deepEqual(page.problems, []);
});

// The plots cut off by the Plots panel's bottom edge now: the header above it, the plot past it.
const cutCards = (page) =>
  page.evaluate(() => {
    const bottom = document.querySelector('#panel-plots').getBoundingClientRect().bottom;
    return [...document.querySelectorAll('#panel-plots .plot-card')]
      .map((c) => [c.dataset.group, c.querySelector('.plot-head').getBoundingClientRect().top, c.querySelector('canvas').getBoundingClientRect().bottom])
      .filter(([, top, end]) => top < bottom && end > bottom + 0.5)
      .map(([id, top, end]) => `${id}: ${Math.round(top)}..${Math.round(end)} past ${Math.round(bottom)}`);
  });

test('present: with the 3D view beside them, the plots fit the panel whole, none cut off at its bottom (1920x1080)', async (ctx) => {
  const page = await open(ctx, { width: 1920, height: 1080 });
  // One body's three plots: whole outside presentation; their type grows 1.6 times in it.
  await page.evaluate(() => ['position', 'angles', 'residual'].forEach((q) => window.viewer.setVisible('aircraft', q, false)));
  await frames2(page);
  assert.deepEqual(await cutCards(page), [], 'outside presentation');
  await page.evaluate(() => window.viewer.setPresentation(true));
  await page.selectOption('#present-focus', 'both');
  await frames2(page);
  await frames2(page);
  await page.waitForTimeout(200); // plots drawn when the panel shows
  assert.deepEqual(await cutCards(page), [], 'three plots in presentation');
  const heights = await page.evaluate(() => [...document.querySelectorAll('.plot-card canvas')].map((c) => c.getBoundingClientRect().height));
  assert.ok(heights.length === 3 && heights.every((h) => h >= 150), `no smaller than outside presentation: ${heights}`);
  await shot(ctx, page, '1920-dark-on-both-fit');
  // Six plots: those at the top fill the panel whole; the rest scroll in, the last one whole.
  await page.evaluate(() => ['position', 'angles', 'residual'].forEach((q) => window.viewer.setVisible('aircraft', q, true)));
  await frames2(page);
  await frames2(page);
  await page.waitForTimeout(200);
  assert.deepEqual(await cutCards(page), [], 'six plots, the panel at its top');
  await page.evaluate(() => (document.querySelector('#panel-plots').scrollTop = 1e6));
  await frames2(page);
  const last = await page.evaluate(() => {
    const panel = document.querySelector('#panel-plots').getBoundingClientRect();
    const r = [...document.querySelectorAll('#panel-plots .plot-card')].at(-1).getBoundingClientRect();
    return { top: r.top - panel.top, over: r.bottom - panel.bottom };
  });
  assert.ok(last.top >= 0 && last.over <= 0.5, `the last plot scrolled to: ${JSON.stringify(last)}`);
  assert.deepEqual(page.problems, []);
});

test('present: #present=1 opens in presentation mode (1920x1080)', async (ctx) => {
  const page = await open(ctx, { width: 1920, height: 1080 }, '#present=1');
  const s = await state(page);
  assert.equal(s.presentation, true);
  assert.equal(await page.locator('.side').isVisible(), false, 'the 3D view has the room');
  assert.deepEqual(page.problems, []);
});

test('present: the light theme changes the scene clear colour and the plots (1920x1080); screenshots', async (ctx) => {
  const page = await open(ctx, { width: 1920, height: 1080 });
  const lum = (px) => Math.max(...px.map(([r, g, b]) => r + g + b));
  const dark = await sceneCorner(page);
  assert.ok(lum(dark) < 200, `dark corners: ${JSON.stringify(dark)}`);
  await page.click('#theme-button');
  await frames2(page);
  await frames2(page);
  const light = await sceneCorner(page);
  assert.ok(lum(light) > 600, `light corners: ${JSON.stringify(light)}`);
  assert.equal((await state(page)).theme, 'light');
  const bg = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  assert.notEqual(bg, 'rgb(11, 15, 20)');
  await shot(ctx, page, '1920-light-off');
  await page.evaluate(() => window.viewer.setPresentation(true));
  await frames2(page);
  await frames2(page);
  await shot(ctx, page, '1920-light-on');
  await page.evaluate(() => window.viewer.setTheme('dark'));
  await frames2(page);
  assert.ok(lum(await sceneCorner(page)) < 200, 'back to dark');
  assert.deepEqual(page.problems, []);
});

// Every button and field of the 3D toolbar and the top bar inside the viewport.
const outside = (page) =>
  page.evaluate(() => {
    const w = innerWidth;
    const h = innerHeight;
    return [...document.querySelectorAll('.view-tools .btn, .view-tools .tool-field, .top-actions .btn, .transport .btn, .transport select')]
      .filter((e) => e.offsetParent !== null)
      .map((e) => [e.textContent.trim() || e.id || e.className, e.getBoundingClientRect()])
      .filter(([, r]) => r.left < 0 || r.top < 0 || r.right > w + 0.5 || r.bottom > h + 0.5)
      .map(([n, r]) => `${n}: ${Math.round(r.left)},${Math.round(r.top)} ${Math.round(r.right)}x${Math.round(r.bottom)}`);
  });

test('present: phone portrait 390x844: every toolbar button within the viewport', async (ctx) => {
  const page = await open(ctx, { width: 390, height: 844 });
  assert.deepEqual(await outside(page), []);
  await shot(ctx, page, 'phone-390x844');
  assert.deepEqual(page.problems, []);
});

test('present: phone landscape 844x390: toolbar above the scene, legend clear of the grid labels', async (ctx) => {
  const page = await open(ctx, { width: 844, height: 390 });
  assert.deepEqual(await outside(page), []);
  const r = await page.evaluate(() => {
    const tools = document.querySelector('.view-tools').getBoundingClientRect();
    const view = document.querySelector('#viewport').getBoundingClientRect();
    return { toolsBottom: tools.bottom, viewHeight: view.height, viewTop: view.top };
  });
  assert.ok(r.toolsBottom - r.viewTop < r.viewHeight * 0.35, `toolbar covers ${Math.round(r.toolsBottom - r.viewTop)} of ${r.viewHeight} px`);
  await shot(ctx, page, 'phone-844x390');
  assert.deepEqual(page.problems, []);
});

// A touch phone's page (390x844 upright unless told), opened at hash.
async function openPhone(ctx, viewport = { width: 390, height: 844 }, hash = '') {
  const context = await ctx.browser.newContext({ viewport, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  await page.goto(ctx.baseUrl + hash, { waitUntil: 'domcontentloaded', timeout: 60_000 });
  await waitReady(page);
  await frames2(page);
  return page;
}

// The presentation button by its accessible name, which must be there, on screen and tappable.
async function tappable(page, name) {
  const button = page.getByRole('button', { name, exact: true });
  const b = await button.boundingBox();
  const { w, h } = await page.evaluate(() => ({ w: innerWidth, h: innerHeight }));
  assert.ok(b && b.width >= 32 && b.height >= 32 && b.x >= 0 && b.y >= 0 && b.x + b.width <= w && b.y + b.height <= h, `"${name}" is not a tappable button on screen: ${JSON.stringify(b)}`);
  return button;
}

test('present: a phone upright (390x844, touch) enters presentation with Present and leaves it with Exit; #present=1 too', async (ctx) => {
  const page = await openPhone(ctx);
  await (await tappable(page, 'Present')).tap();
  await frames2(page);
  assert.equal((await state(page)).presentation, true, 'Present turns it on');
  await shot(ctx, page, 'phone-390x844-on');
  await (await tappable(page, 'Exit presentation')).tap();
  await frames2(page);
  assert.equal((await state(page)).presentation, false, 'Exit leaves');

  await page.goto('about:blank'); // a new document, not a hash change
  await page.goto(`${ctx.baseUrl}#present=1`, { waitUntil: 'domcontentloaded', timeout: 60_000 });
  await waitReady(page);
  await frames2(page);
  assert.equal((await state(page)).presentation, true);
  await (await tappable(page, 'Exit presentation')).tap();
  await frames2(page);
  assert.equal((await state(page)).presentation, false, 'Exit leaves a #present=1 link');
  // On its side too, and every control of the top bar on screen in presentation.
  await page.setViewportSize({ width: 844, height: 390 });
  await page.evaluate(() => window.viewer.setPresentation(true));
  await frames2(page);
  await tappable(page, 'Exit presentation');
  assert.deepEqual(await outside(page), []);
  await page.setViewportSize({ width: 390, height: 844 });
  await frames2(page);
  assert.deepEqual(await outside(page), []);
  assert.deepEqual(page.problems, []);
});

test('present: no empty ⋯ menu in presentation on a phone (390x844, 844x390)', async (ctx) => {
  const page = await openPhone(ctx);
  for (const viewport of [{ width: 390, height: 844 }, { width: 844, height: 390 }]) {
    const size = `${viewport.width}x${viewport.height}`;
    await page.setViewportSize(viewport);
    await page.evaluate(() => window.viewer.setPresentation(false));
    await frames2(page);
    assert.equal(await page.locator('#tool-more').isVisible(), true, `⋯ holds Shape, Trail and Names at ${size}`);
    await page.evaluate(() => window.viewer.setPresentation(true));
    await frames2(page);
    // ⋯ hidden, or a menu of visible controls of a usable size.
    if (await page.locator('#tool-more').isVisible()) {
      await page.tap('#tool-more');
      await frames2(page);
      const shown = await page.evaluate(() =>
        [...document.querySelectorAll('#tool-more-menu > *')].filter((e) => {
          const r = e.getBoundingClientRect();
          return r.width >= 24 && r.height >= 24;
        }).length,
      );
      await shot(ctx, page, `phone-${size}-on-more`);
      assert.ok(shown > 0, `⋯ opens an empty menu in presentation at ${size}`);
    }
    await shot(ctx, page, `phone-${size}-on`);
  }
  assert.deepEqual(page.problems, []);
});

test('present: the angle-order select of an angles plot grows with the type at 1920x1080', async (ctx) => {
  const page = await open(ctx, { width: 1920, height: 1080 });
  const select = () =>
    page.evaluate(() => {
      const s = document.querySelector('.plot-card .angle-convention');
      const title = s.closest('.plot-head').querySelector('.plot-title');
      return { font: parseFloat(getComputedStyle(s).fontSize), height: s.getBoundingClientRect().height, title: parseFloat(getComputedStyle(title).fontSize) };
    });
  const off = await select();
  await page.evaluate(() => window.viewer.setPresentation(true));
  await page.selectOption('#present-focus', 'both');
  await frames2(page);
  await frames2(page);
  const on = await select();
  const grew = on.title / off.title;
  assert.ok(grew >= 1.3, `the plot's title ${off.title} -> ${on.title} px`);
  assert.ok(on.font >= off.font * grew * 0.9, `the angle-order select ${off.font} -> ${on.font} px, the title grew ${grew.toFixed(2)}x`);
  assert.ok(on.height >= off.height * grew * 0.9, `the angle-order select ${off.height} -> ${on.height} px high`);
  await page.locator('.plot-card:has(.angle-convention) .plot-head').first().screenshot({ path: join(ctx.artifacts, 'present-1920-angle-convention.png') });
  await shot(ctx, page, '1920-dark-on-both');
  assert.deepEqual(page.problems, []);
});

test('present: the help dialog fits (scrolls) at 1280x720; the link notice clears the 3D toolbar', async (ctx) => {
  const page = await open(ctx, { width: 1280, height: 720 });
  await page.click('#help-button');
  const fit = await page.evaluate(() => {
    const d = document.querySelector('#help-dialog').getBoundingClientRect();
    return { top: d.top, bottom: d.bottom, h: innerHeight };
  });
  assert.ok(fit.top >= 0 && fit.bottom <= fit.h, `help ${fit.top}..${fit.bottom} in ${fit.h}`);
  const last = page.locator('#help-dialog p.dim');
  await last.scrollIntoViewIfNeeded();
  assert.ok(await last.isVisible());
  await shot(ctx, page, '1280x720-help');
  await page.keyboard.press('Escape');

  // A local-file link's notice, then the toolbar's buttons can still be clicked.
  const page2 = await page.context().newPage();
  await page2.goto(`${ctx.baseUrl}#file=walk.tsv&size=1234&t=1`, { waitUntil: 'domcontentloaded', timeout: 60_000 });
  await waitReady(page2);
  await page2.waitForSelector('#notice:not([hidden])');
  const overlap = await page2.evaluate(() => {
    const n = document.querySelector('#notice').getBoundingClientRect();
    return [...document.querySelectorAll('.view-tools .btn, .view-tools .tool-field')].some((e) => {
      const r = e.getBoundingClientRect();
      return r.left < n.right && r.right > n.left && r.top < n.bottom && r.bottom > n.top;
    });
  });
  assert.equal(overlap, false, 'the notice covers the 3D toolbar');
  await shot(ctx, page2, '1280x720-link-notice');
});

test('present: screenshots at 1280x800 and tablet 820x1180', async (ctx) => {
  const page = await open(ctx, { width: 1280, height: 800 });
  await shot(ctx, page, '1280x800');
  await page.setViewportSize({ width: 820, height: 1180 });
  await frames2(page);
  await page.waitForTimeout(200);
  assert.deepEqual(await outside(page), []);
  await shot(ctx, page, 'tablet-820x1180');
  await page.evaluate(() => window.viewer.setPresentation(true));
  await frames2(page);
  await page.waitForTimeout(200);
  await shot(ctx, page, 'tablet-820x1180-on');
  assert.deepEqual(page.problems, []);
});
