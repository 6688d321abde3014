// A body's angles card in another Euler/Cardan convention through its select (ui/angle-convention.js),
// as a user does it, for the e2e tests of one file and of a measurement.
import assert from 'node:assert/strict';

// On the card of plot group `group` (the body's file angles, e.g. 'b0:angles'): waits for the
// select to mark `own` as the file's own, chooses `seq`, and waits for the derived card
// angles:BODY:SEQ to replace the file's. Resolves to { spec, derivedCard, columns, values } (the
// derived series as viewer.derive gives it, NaN as null).
export async function switchConvention(page, { group, body, own, seq }) {
  const card = `.plot-card[data-group="${group}"]`;
  await page.waitForSelector(`${card} select.angle-convention`);
  await page.waitForFunction(([c, o]) => [...document.querySelector(`${c} select.angle-convention`).options].some((x) => x.textContent === `${o} (the file's own)`), [card, own]);
  assert.equal(await page.$eval(`${card} select.angle-convention`, (s) => s.value), '');
  await page.selectOption(`${card} select.angle-convention`, seq);
  const spec = `angles:${body}:${seq}`;
  await page.waitForFunction(([s, c]) => window.viewer.state().derived.includes(s) && !document.querySelector(c), [spec, card]);
  const derivedCard = `.plot-card[data-group="derived:${spec}"]`;
  assert.equal(await page.$eval(`${derivedCard} select.angle-convention`, (s) => s.value), seq);
  const r = await page.evaluate(async (s) => {
    const x = await window.viewer.derive(s);
    return { columns: x.columns, values: x.values.map((a) => Array.from(a, (v) => (Number.isNaN(v) ? null : v))) };
  }, spec);
  return { spec, derivedCard, ...r };
}

// Back to the file's columns from the derived card of switchConvention: it goes, `group`'s returns.
export async function switchBack(page, { group, spec, derivedCard }) {
  await page.selectOption(`${derivedCard} select.angle-convention`, '');
  await page.waitForFunction(([s, c]) => !window.viewer.state().derived.includes(s) && !!document.querySelector(c), [spec, `.plot-card[data-group="${group}"]`]);
}
