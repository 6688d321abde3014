// Waiting on an open in the e2e tests: on data-state going to 'loading' and leaving it, never on a
// timeout.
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
