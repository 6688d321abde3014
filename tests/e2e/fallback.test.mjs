// Without WebGL: a Chromium started with WebGL disabled opens the demo, says the 3D view needs
// WebGL2, plots and plays the capture, and nothing the page offers throws (no TypeError).
import assert from 'node:assert/strict';
import { SOFTWARE_COMPOSITING_ARGS, launchChromium } from '../../scripts/chromium.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

test('no WebGL: the plots, transport, tools, keys and export work; 3D pictures say why they cannot', async (ctx) => {
  const browser = await launchChromium({ args: ['--disable-webgl', '--disable-webgl2', ...SOFTWARE_COMPOSITING_ARGS] });
  ctx.cleanup = () => browser.close();
  for (const viewport of [{ width: 1280, height: 720 }, { width: 390, height: 844 }]) {
    const page = await browser.newPage({ viewport, acceptDownloads: true });
    const problems = [];
    page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
    page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
    await page.goto(ctx.baseUrl);
    await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 30_000 });
    assert.equal(await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2')), false, 'WebGL is still on');

    const note = await page.evaluate(() => {
      const n = document.querySelector('#viewport-note');
      return n.hidden ? '' : n.textContent;
    });
    assert.match(note, /needs WebGL2/);
    assert.equal(await page.evaluate(() => document.querySelector('.scene-canvas')), null);
    const s = await page.evaluate(() => window.viewer.state());
    assert.ok(s.plots > 0, 'no plots');
    assert.equal(s.camera, null);
    assert.equal(await page.evaluate(() => window.viewer.screenPoint('b0')), null);

    // Every control that reaches the scene: view buttons, Follow, Trail, Names, the F key.
    for (const v of ['home', 'top', 'side', 'front']) await page.click(`[data-view="${v}"]`);
    await page.selectOption('#follow', { index: 1 });
    await page.evaluate(() => {
      const t = document.querySelector('#trail');
      t.value = '5';
      t.dispatchEvent(new Event('input', { bubbles: true }));
    });
    if (await page.locator('#tool-more').isVisible()) await page.click('#tool-more'); // a phone: Names is behind ⋯
    await page.click('#labels');
    await page.keyboard.press('f');
    await page.evaluate(() => window.viewer.seek(2));
    assert.equal((await page.evaluate(() => window.viewer.state())).index > 0, true, 'seek did not move');

    // Export: the 3D entries are disabled; asked anyway, they fail with a sentence, not a TypeError.
    await page.click('#export-button');
    assert.deepEqual(await page.evaluate(() => [...document.querySelectorAll('[data-needs=scene]')].map((b) => b.disabled)), [true, true, true]);
    await page.keyboard.press('Escape');
    for (const what of ['scene-png', 'scene-png-2x', 'webm']) {
      const err = await page.evaluate((w) => window.viewer.exportAs(w).then(() => null, (e) => ({ name: e?.name, message: String(e?.message ?? e) })), what);
      assert.ok(err, `${what} did not fail`);
      assert.notEqual(err.name, 'TypeError', `${what}: ${err.message}`);
      assert.match(err.message, /WebGL|cannot record/, `${what}: ${err.message}`);
    }
    const [dl] = await Promise.all([page.waitForEvent('download'), page.evaluate(() => window.viewer.exportAs('plots-png'))]);
    assert.match(dl.suggestedFilename(), /_plots\.png$/);
    assert.deepEqual(problems, []);
    await page.close();
  }
});
