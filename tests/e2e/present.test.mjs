// Presentation mode, the light theme and small screens: larger type at a projector's size, the
// #present=1 link, the scene's clear colour per theme, the phone toolbar, the help at 720 px; and
// screenshots at projector, laptop, tablet and phone sizes in tests/artifacts/present-*.png.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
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

// The composited layers that draw, from the DevTools protocol's layer tree: [{ width, height,
// node }] (node: the element's class), and their area over the page's. A software compositor
// blends every one of them whole each frame the 3D view changes.
async function drawingLayers(page) {
  const cdp = await page.context().newCDPSession(page);
  const tree = new Promise((ok) => cdp.on('LayerTree.layerTreeDidChange', (e) => e.layers && ok(e.layers)));
  await cdp.send('DOM.enable');
  await cdp.send('LayerTree.enable');
  await page.evaluate(() => window.viewer.seek(0.5)); // a frame drawn: the tree is sent
  const layers = (await tree).filter((l) => l.drawsContent && !l.invisible && l.width * l.height > 0);
  const out = [];
  for (const l of layers) {
    const node = l.backendNodeId ? (await cdp.send('DOM.describeNode', { backendNodeId: l.backendNodeId }).catch(() => null))?.node : null;
    const at = node?.attributes?.indexOf('class') ?? -1;
    const cls = at >= 0 ? node.attributes[at + 1] : '';
    out.push({ width: l.width, height: l.height, node: node ? `${node.localName}.${cls}` : '' });
  }
  await cdp.detach();
  const { w, h } = await page.evaluate(() => ({ w: innerWidth, h: innerHeight }));
  return { layers: out, area: out.reduce((s, l) => s + l.width * l.height, 0) / (w * h) };
}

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
  assert.equal(await page.locator('#export-button').isVisible(), false, 'non-essential controls hide');
  // Copy link stays, as its icon: a teacher sends the class the view on the screen.
  assert.equal(await page.locator('#share-button').isVisible(), true, 'Copy link shows while presenting');
  assert.equal(await page.locator('#share-button .label').isVisible(), false, 'Copy link is its icon');
  assert.equal(await page.locator('#play').isVisible(), true);
  assert.equal(await page.locator('.view-tools [data-view="top"]').isVisible(), true);
  await page.waitForFunction(() => location.hash.includes('present=1'));
  assert.match(await page.evaluate(() => window.viewer.link()), /present=1/);
  // The transport in a layer of its own: squashed with the names' layer over the view, it made one
  // layer from the view's top to the screen's foot (1920x990), 2.91 times the page drawn a frame.
  const drawnLayers = await drawingLayers(page);
  const big = drawnLayers.layers.filter((l) => l.width * l.height > 0.3 * 1920 * 1080);
  assert.ok(drawnLayers.area < 2.4, `the layers drawn presenting: ${drawnLayers.area.toFixed(2)} times the page: ${JSON.stringify(big)}`);
  await shot(ctx, page, '1920-dark-on');
  await page.evaluate(() => window.viewer.setPresentation(false));
  await frames2(page);
  await frames2(page);
  const back = { ...(await fontSizes(page)), tick: await plotTickFont(page) };
  assert.deepEqual(back, off, 'setPresentation(false) restores the sizes');
  assert.equal((await state(page)).presentation, false);
  await page.waitForFunction(() => !location.hash.includes('present=1'));
  assert.equal(await page.locator('#share-button .label').isVisible(), true);
  assert.equal(await page.locator('#export-button').isVisible(), true);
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
  // Range, the timeline and Add event in one row, as off presentation: the larger type's buttons
  // and gaps put Add event on a row of its own, 62 px of the view's height.
  const rows = await page.evaluate(() => ['.range-btn', '.timeline', '.event-add-btn'].map((sel) => Math.round(document.querySelector(`.transport > ${sel}`).getBoundingClientRect().top)));
  assert.ok(Math.max(...rows) - Math.min(...rows) <= 8, `the timeline's row presenting on a phone: tops ${rows}`);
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

// Whether an element is on screen: laid out, not hidden by visibility, and inside the viewport.
const onScreen = (page, selector) =>
  page.evaluate((s) => {
    const e = document.querySelector(s);
    if (!e || !e.offsetParent || getComputedStyle(e).visibility === 'hidden') return false;
    const r = e.getBoundingClientRect();
    return r.width > 0 && r.height > 0 && r.left >= 0 && r.top >= 0 && r.right <= innerWidth + 0.5 && r.bottom <= innerHeight + 0.5;
  }, selector);

const VIEW_SETTINGS = ['#follow', '#glyph', '#reference-frame', '#trail', '#labels'];

for (const viewport of [{ width: 1920, height: 1080 }, { width: 390, height: 844 }]) {
  const size = `${viewport.width}x${viewport.height}`;
  test(`present: Follow, Frame, Shape, Trail and Names in one menu while presenting (${size}); Esc closes it, not the presentation`, async (ctx) => {
    const page = await open(ctx, viewport);
    await page.evaluate(() => window.viewer.setPresentation(true));
    await frames2(page);
    assert.equal(await onScreen(page, '#tool-more'), true, 'the menu button shows in presentation');
    for (const s of VIEW_SETTINGS) assert.equal(await onScreen(page, s), false, `${s} waits in the closed menu`);
    await page.click('#tool-more');
    await frames2(page);
    for (const s of VIEW_SETTINGS) assert.equal(await onScreen(page, s), true, `${s} in the open menu`);
    assert.deepEqual(await outside(page), []);
    await page.selectOption('#follow', { label: 'aircraft' });
    await page.selectOption('#reference-frame', { label: 'gimbal' });
    await frames2(page);
    assert.equal((await state(page)).referenceFrame, 'gimbal');
    await shot(ctx, page, `${size}-on-menu`);
    await page.keyboard.press('Escape');
    await frames2(page);
    assert.equal(await onScreen(page, '#follow'), false, 'Esc closes the menu');
    assert.equal((await state(page)).presentation, true, 'and leaves the presentation on');
    await page.keyboard.press('Escape');
    await frames2(page);
    assert.equal((await state(page)).presentation, false, 'a second Esc leaves it');
    // One control, one state: Follow is back in the toolbar with its choice.
    const follow = await page.evaluate(() => ({ n: document.querySelectorAll('#follow').length, value: document.querySelector('#follow').selectedOptions[0].text, inMenu: !!document.querySelector('#follow').closest('#tool-more-menu') }));
    assert.deepEqual(follow, { n: 1, value: 'aircraft', inMenu: false });
    assert.deepEqual(page.problems, []);
  });
}

test('present: the caption names the frame the view is seen from, in presentation too, as text; none in the lab (1280x720)', async (ctx) => {
  const page = await open(ctx, { width: 1280, height: 720 });
  assert.equal(await onScreen(page, '#frame-caption'), false, 'no caption in the lab frame');
  await page.selectOption('#reference-frame', { label: 'gimbal' });
  await frames2(page);
  assert.equal(await page.textContent('#frame-caption'), 'Seen from gimbal');
  assert.equal(await onScreen(page, '#frame-caption'), true);
  const off = await page.evaluate(() => parseFloat(getComputedStyle(document.querySelector('#frame-caption')).fontSize));
  await page.evaluate(() => window.viewer.setPresentation(true));
  await frames2(page);
  assert.equal(await onScreen(page, '#frame-caption'), true, 'in presentation');
  const on = await page.evaluate(() => parseFloat(getComputedStyle(document.querySelector('#frame-caption')).fontSize));
  assert.ok(on > off, `larger in presentation: ${off} -> ${on} px`);
  // Clear of the corner legends and the 3D toolbar.
  const overlaps = await page.evaluate(() => {
    const c = document.querySelector('#frame-caption').getBoundingClientRect();
    return [...document.querySelectorAll('.scale-badge, .axes-legend, .view-tools > *')]
      .filter((e) => e.offsetParent)
      .filter((e) => {
        const r = e.getBoundingClientRect();
        return r.left < c.right && r.right > c.left && r.top < c.bottom && r.bottom > c.top;
      })
      .map((e) => e.className);
  });
  assert.deepEqual(overlaps, []);
  await shot(ctx, page, '1280x720-on-caption');
  await page.evaluate(() => window.viewer.setReferenceFrame(null));
  await frames2(page);
  assert.equal(await onScreen(page, '#frame-caption'), false, 'back in the lab: none');

  // A body's name with markup is shown as written.
  const evil = '<img src=x onerror="window.__xss=1">';
  const lines = readFileSync(join(ctx.root, 'public/demo/gimbal-aircraft_6D.tsv'), 'latin1').split('\r\n');
  for (const i of [9, 11]) lines[i] = lines[i].replace('gimbal', evil); // BODY_NAMES, the columns' names
  await page.setInputFiles('#file-input', { name: 'names_6D.tsv', mimeType: 'text/plain', buffer: Buffer.from(lines.join('\r\n'), 'latin1') });
  await page.waitForFunction(() => document.querySelector('.file-name')?.textContent.includes('names_6D') && document.body.dataset.state === 'ready', null, { timeout: 60_000 });
  await page.evaluate((name) => window.viewer.setReferenceFrame(name), evil);
  await frames2(page);
  assert.equal(await page.textContent('#frame-caption'), `Seen from ${evil}`);
  assert.equal(await page.locator('img[src="x"]').count(), 0);
  assert.equal(await page.evaluate(() => window.__xss), undefined);
  assert.deepEqual(page.problems, []);
});

// Font sizes as shares of the window's height: the plots' ticks (drawn on the canvas), the plots'
// values in their headers, the 3D grid's numbers.
const typeShares = (page) =>
  page.evaluate(() => {
    const h = innerHeight;
    const px = (s) => parseFloat(getComputedStyle(document.querySelector(s)).fontSize);
    const ctx = document.querySelector('.plot-card .uplot canvas').getContext('2d');
    const tick = parseFloat(/([0-9.]+)px/.exec(ctx.font)[1]) / (window.devicePixelRatio || 1);
    return { tick: tick / h, value: px('.legend-value') / h, grid: px('.scene-label.tick') / h, playhead: document.querySelector('.plot-playhead').getBoundingClientRect().width };
  });

for (const viewport of [{ width: 1920, height: 1080 }, { width: 1280, height: 720 }]) {
  const size = `${viewport.width}x${viewport.height}`;
  test(`present: ticks and plot values at 2.8 % of the screen's height or more, the playhead line thicker (${size})`, async (ctx) => {
    const page = await open(ctx, viewport);
    const off = await typeShares(page);
    await page.evaluate(() => window.viewer.setPresentation(true));
    await page.selectOption('#present-focus', 'both');
    await frames2(page);
    await frames2(page);
    const on = await typeShares(page);
    const pct = (x) => `${(x * 100).toFixed(2)} %`;
    console.log(`      ${size}: ticks ${pct(off.tick)} -> ${pct(on.tick)}, values ${pct(off.value)} -> ${pct(on.value)}, grid ${pct(off.grid)} -> ${pct(on.grid)}, playhead ${off.playhead} -> ${on.playhead} px`);
    for (const k of ['tick', 'value', 'grid']) assert.ok(on[k] >= 0.028, `${k}: ${pct(on[k])} of the height`);
    assert.ok(on.playhead > off.playhead, `the playhead line ${off.playhead} -> ${on.playhead} px`);
    assert.deepEqual(page.problems, []);
  });
}

test('present: a link written while presenting keeps the Show choice (both, a plot) and opens with it (1280x720)', async (ctx) => {
  const page = await open(ctx, { width: 1280, height: 720 });
  await page.evaluate(() => window.viewer.setPresentation(true));
  await page.selectOption('#present-focus', 'both');
  await page.waitForFunction(() => location.hash.includes('present=both'));
  const both = await page.evaluate(() => window.viewer.link());
  assert.match(both, /present=both/);
  const id = await page.evaluate(() => [...document.querySelectorAll('.plot-card')][4].dataset.group); // aircraft's angles
  await page.selectOption('#present-focus', id);
  await page.waitForFunction(() => /present=b\d+a(&|$)/.test(location.hash));
  const plot = await page.evaluate(() => window.viewer.link());

  const reopen = async (link) => {
    await page.goto('about:blank');
    await page.goto(link, { waitUntil: 'domcontentloaded', timeout: 60_000 });
    await waitReady(page);
    await frames2(page);
    await frames2(page);
    return page.evaluate(() => ({ on: window.viewer.state().presentation, show: document.querySelector('#present-focus').value, focus: document.body.dataset.presentFocus }));
  };
  assert.deepEqual(await reopen(both), { on: true, show: 'both', focus: 'both' });
  assert.equal(await page.locator('#viewport').isVisible(), true);
  assert.equal(await page.locator('.side').isVisible(), true);
  assert.deepEqual(await reopen(plot), { on: true, show: id, focus: 'plot' });
  await page.waitForFunction((g) => document.querySelector(`.plot-card[data-group="${g}"].present-chosen canvas`)?.getBoundingClientRect().height > 400, id, { timeout: 10_000 });
  // A plot not shown before: the link shows it (the presentation made it visible).
  await page.evaluate(() => window.viewer.setPresentation(false));
  await page.evaluate(() => window.viewer.setVisible('gimbal', 'residual', false));
  await page.evaluate(() => window.viewer.setPresentation(true));
  await page.selectOption('#present-focus', 'b0:residual');
  await page.waitForFunction(() => location.hash.includes('present=b0r'));
  assert.deepEqual(await reopen(await page.evaluate(() => window.viewer.link())), { on: true, show: 'b0:residual', focus: 'plot' });
  // An old link: the 3D view.
  assert.deepEqual(await reopen(`${ctx.baseUrl}#present=1`), { on: true, show: 'scene', focus: 'scene' });
  assert.deepEqual(page.problems, []);
});

test('present: with the 3D view and plots, "N more plots below" says the plots out of sight and scrolls to them (1280x720)', async (ctx) => {
  const page = await open(ctx, { width: 1280, height: 720 });
  await page.evaluate(() => window.viewer.setPresentation(true));
  assert.equal(await onScreen(page, '#more-below'), false, 'not with the 3D view alone');
  await page.selectOption('#present-focus', 'both');
  await frames2(page);
  await frames2(page);
  await page.waitForTimeout(200);
  assert.equal(await onScreen(page, '#more-below'), true, 'six plots: some are below');
  const text = await page.textContent('#more-below');
  // The cards whose top is below the panel's bottom edge (or a few pixels above it: the plots are
  // fitted to a fraction of a pixel), by index.
  const below = () =>
    page.evaluate(() => {
      const bottom = document.querySelector('#panel-plots').getBoundingClientRect().bottom;
      return [...document.querySelectorAll('#panel-plots .plot-card')].map((c, i) => [i, c.getBoundingClientRect().top]).filter(([, top]) => top > bottom - 4).map(([i]) => i);
    });
  const hiddenNow = await below();
  assert.ok(hiddenNow.length > 0 && text === `${hiddenNow.length} more plots below`, `"${text}" for cards ${hiddenNow} below`);
  assert.deepEqual(await cutCards(page), [], 'the cue does not cut a plot');
  await shot(ctx, page, '1280x720-on-both-more');
  await page.click('#more-below');
  // The first card out of sight scrolls to the panel's top.
  await page.waitForFunction(
    (i) => Math.abs(document.querySelectorAll('#panel-plots .plot-card')[i].getBoundingClientRect().top - document.querySelector('#panel-plots').getBoundingClientRect().top) < 2,
    hiddenNow[0],
    { timeout: 5000 },
  );
  await page.waitForTimeout(300); // the smooth scroll ends
  await page.evaluate(() => (document.querySelector('#panel-plots').scrollTop = 1e6));
  await page.waitForTimeout(300);
  assert.equal(await onScreen(page, '#more-below'), false, 'none below at the end');
  // All plots fit: no cue.
  await page.evaluate(() => ['position', 'angles', 'residual'].forEach((q) => window.viewer.setVisible('aircraft', q, false)));
  await page.evaluate(() => window.viewer.setVisible('gimbal', 'residual', false));
  await frames2(page);
  await frames2(page);
  await page.waitForTimeout(200);
  assert.equal(await onScreen(page, '#more-below'), false, 'two plots fit: no cue');
  assert.deepEqual(page.problems, []);
});

test('present: the speed list shows "0.25×" whole at 1280x720 and 390x844', async (ctx) => {
  const page = await open(ctx, { width: 1280, height: 720 });
  await page.evaluate(() => {
    window.viewer.setSpeed(0.25);
    window.viewer.setPresentation(true);
  });
  // The width the list needs for its chosen entry alone, against the width it has.
  const fit = () =>
    page.evaluate(() => {
      const s = document.querySelector('#speed');
      const probe = s.cloneNode(false);
      probe.removeAttribute('id');
      probe.append(new Option(s.selectedOptions[0].text));
      probe.style.width = 'auto';
      probe.style.minWidth = '0';
      s.after(probe);
      const need = probe.getBoundingClientRect().width;
      probe.remove();
      return { text: s.selectedOptions[0].text, need, has: s.getBoundingClientRect().width };
    });
  for (const viewport of [{ width: 1280, height: 720 }, { width: 390, height: 844 }]) {
    await page.setViewportSize(viewport);
    await frames2(page);
    const f = await fit();
    assert.equal(f.text, '0.25×');
    assert.ok(f.has >= f.need - 0.5, `at ${viewport.width}x${viewport.height} the list is ${f.has} px wide, "0.25×" needs ${f.need}`);
    assert.deepEqual(await outside(page), []);
  }
  await page.setViewportSize({ width: 1280, height: 720 });
  await frames2(page);
  await page.locator('.transport').screenshot({ path: join(ctx.artifacts, 'present-1280x720-speed.png') });
  assert.deepEqual(page.problems, []);
});
