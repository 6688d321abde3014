// Waiting in the e2e tests: on an open (data-state going to 'loading' and leaving it, never on a
// timeout), on two frames drawn, and on a condition the page answers.
import assert from 'node:assert/strict';

const noticeText = (page) => page.evaluate(() => (document.querySelector('#notice').hidden ? '' : document.querySelector('#notice').textContent.trim()));

// Runs action (which starts an open) and waits until that open has finished: data-state went to
// 'loading' and then left it, in `expected` ('ready' or 'error').
export async function afterOpen(page, action, expected = 'ready') {
  await page.evaluate(() => {
    window.__openEnd = null;
    let loading = false;
    const obs = new MutationObserver(() => {
      const s = document.body.dataset.state;
      if (s === 'loading') loading = true;
      else if (loading) {
        window.__openEnd = s;
        obs.disconnect();
      }
    });
    obs.observe(document.body, { attributes: true, attributeFilter: ['data-state'] });
  });
  await action();
  await page.waitForFunction(() => window.__openEnd !== null, null, { timeout: 30_000 });
  const state = await page.evaluate(() => window.__openEnd);
  assert.equal(state, expected, `the open ended in '${state}', expected '${expected}' (${await noticeText(page)})`);
}

// Arms a click on the progress bar's Cancel for the moment the bar shows (before the open that
// shows it starts): the reader opens tens of MB in well under a second on a quiet machine, so a
// click sent from the test after seeing the bar can arrive after the open ended. Before clicking it
// checks that a user could: the button on screen and not covered. Returns a function that resolves
// to { onScreen, uncovered, text } (the bar's text when it showed).
export async function cancelOnProgress(page) {
  await page.evaluate(() => {
    const progress = document.getElementById('progress');
    window.__cancelled = new Promise((resolve) => {
      new MutationObserver((_, observer) => {
        if (progress.hidden) return;
        observer.disconnect();
        const button = progress.querySelector('.progress-cancel');
        const r = button.getBoundingClientRect();
        const hit = document.elementFromPoint(r.x + r.width / 2, r.y + r.height / 2);
        const onScreen = r.width > 0 && r.x >= 0 && r.y >= 0 && r.right <= innerWidth && r.bottom <= innerHeight;
        const text = progress.textContent;
        button.click();
        resolve({ onScreen, uncovered: hit === button || button.contains(hit), text });
      }).observe(progress, { attributes: true, attributeFilter: ['hidden'] });
    });
  });
  return () => page.evaluate(() => window.__cancelled);
}

// Two animation frames: whatever a change scheduled has been drawn.
export const frames2 = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));

// Waits until `fn` (run in the page, may be async) returns something truthy: waitForFunction
// takes a Promise for true at once.
export async function until(page, fn, arg, what, timeout = 60_000) {
  const end = Date.now() + timeout;
  for (;;) {
    if (await page.evaluate(fn, arg)) return;
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await new Promise((ok) => setTimeout(ok, 250));
  }
}
