// What a lesson needs of the transport. Playback keys whatever has focus: after a list is chosen
// from with the pointer (the speed, a presentation's Show) Space plays and pauses and the arrows
// step; a list reached with Tab keeps its own keys; a presenter's clicker (PageDown, PageUp) plays
// and restarts. One way to count frames: a number and its place among the capture's frames.
import assert from 'node:assert/strict';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn, timeout: 180_000 });

const state = (page) => page.evaluate(() => window.viewer.state());

async function open(ctx) {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 800 } });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  await page.goto(ctx.baseUrl, { waitUntil: 'domcontentloaded', timeout: 60_000 });
  await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 60_000 });
  return page;
}

// A choice made as a mouse makes it: a press on the list (which focuses it), then its option chosen.
async function chooseWithPointer(page, selector, value) {
  await page.focus(selector);
  await page.dispatchEvent(selector, 'pointerdown', { bubbles: true });
  await page.selectOption(selector, value);
}

test('keys: after the speed is chosen with the pointer, Space plays and pauses and → steps', async (ctx) => {
  const page = await open(ctx);
  await chooseWithPointer(page, '#speed', '2');
  assert.equal((await state(page)).speed, 2);
  assert.notEqual(await page.evaluate(() => document.activeElement?.id), 'speed', 'the list gave the focus back');
  await page.keyboard.press('Space');
  assert.equal((await state(page)).playing, true, 'Space plays');
  await page.keyboard.press('Space');
  const paused = await state(page);
  assert.equal(paused.playing, false, 'Space pauses');
  assert.equal(paused.speed, 2, 'Space did not open or change the list');
  await page.keyboard.press('ArrowRight');
  assert.equal((await state(page)).index, paused.index + 1, '→ steps one frame');
  assert.equal((await state(page)).speed, 2, '→ did not change the speed');
});

test('keys: a list reached with Tab keeps its arrows; a clicker plays with PageDown and restarts with PageUp', async (ctx) => {
  const page = await open(ctx);
  await page.focus('#speed');
  await page.keyboard.press('ArrowDown');
  const chosen = await state(page);
  assert.notEqual(chosen.speed, 1, 'the focused list took ↓ (its keyboard use)');
  assert.equal(chosen.index, 0, '↓ on the list did not move the playhead');
  await page.evaluate(() => document.activeElement.blur());
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  assert.equal((await state(page)).index, 2);
  await page.keyboard.press('PageDown');
  assert.equal((await state(page)).playing, true, 'PageDown plays');
  await page.keyboard.press('PageDown');
  assert.equal((await state(page)).playing, false, 'PageDown pauses');
  await page.keyboard.press('PageUp');
  const back = await state(page);
  assert.equal(back.index, 0, 'PageUp goes back to the start');
});

test('frames: a trimmed export reads "frame 982 (1 of 15)", its count as the title says; the demo, numbered 1..n, "frame 1 / n"', async (ctx) => {
  const page = await open(ctx);
  const readout = () => page.evaluate(() => document.querySelector('.readout-frame').innerText.replace(/\s+/g, ' ').trim());
  assert.match(await readout(), /^frame 1 \/ \d+$/);
  const { readFileSync } = await import('node:fs');
  const { join } = await import('node:path');
  const buffer = readFileSync(join(ctx.root, 'tests/data/fixtures/6d-trimmed-events.tsv'));
  await page.setInputFiles('#file-input', { name: 'trimmed_6D.tsv', mimeType: 'text/tab-separated-values', buffer });
  await page.waitForFunction(() => window.viewer.state().frame === 982, null, { timeout: 60_000 });
  assert.equal(await readout(), 'frame 982 (1 of 15)');
  await page.keyboard.press('End');
  assert.equal(await readout(), 'frame 996 (15 of 15)');
  await page.screenshot({ path: join(ctx.artifacts, 'lesson-frames-1280.png') });
});
