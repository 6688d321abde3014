// Events edited in the viewer (issue 27): the running trial's force plates give foot contacts that
// wait on the timeline as a group; accepted, then an event added at the playhead with E, dragged,
// renamed, given a side, another deleted and brought back with Ctrl+Z; the share link opens the
// same list in a new page, whose events CSV holds the detected rows `sixdof events` writes for the
// same files, byte for byte. One page does it all: the e2e suite is long.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

export const tests = [];
const test = (name, fn, opts = {}) => tests.push({ name, fn, ...opts });

const DIR = 'tests/data/samples';
const RUN = ['qtm-running-JDX_S999_run_0021.tsv', 'qtm-running-JDX_S999_run_0021_f_1.tsv', 'qtm-running-JDX_S999_run_0021_f_2.tsv'];

// A page whose /hosted/NAME answers the sample NAME (so a link of URLs opens again in a new page).
async function newPage(ctx, context, url) {
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && page.problems.push(`console.error: ${m.text()}`));
  await page.route('**/hosted/**', (r) => {
    const name = decodeURIComponent(new URL(r.request().url()).pathname.split('/hosted/')[1]);
    try {
      r.fulfill({ status: 200, body: readFileSync(join(ctx.root, DIR, name)), contentType: 'text/tab-separated-values' });
    } catch {
      r.fulfill({ status: 404, body: 'not found' });
    }
  });
  await page.goto(url);
  await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: 30_000 });
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'ready');
  return page;
}

const events = (page) => page.evaluate(() => window.viewer.events());
const frames2 = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
// An event as a link and the CSV must keep it.
const kept = (e) => ({ name: e.name, context: e.context, time: e.time, frame: e.frame, source: e.source, file: e.file });

test('events: detected contacts accepted, one added with E, dragged, renamed, one deleted and undone; the link and the events CSV keep them', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, serviceWorkers: 'block', acceptDownloads: true });
  ctx.cleanup = () => context.close();
  const query = `?${RUN.map((n) => `url=${encodeURIComponent(`./hosted/${n}`)}`).join('&')}`;
  const page = await newPage(ctx, context, ctx.baseUrl + query);

  // What the CLI finds in the same files: the oracle of the detected rows.
  const cli = execFileSync(join(ctx.root, 'build/native/sixdof'), ['events', ...RUN.map((n) => join(ctx.root, DIR, n))], { stdio: ['ignore', 'pipe', 'ignore'] }).toString().trim().split('\n');
  const cliDetected = cli.slice(1).filter((l) => l.split(',')[4] === 'detected');
  assert.ok(cliDetected.length > 10, `the CLI found ${cliDetected.length} contacts`);

  // The contacts wait as a pending group: on the timeline (lighter), in the bar, in Info.
  await page.waitForFunction(() => window.viewer.events().pending.length > 0, null, { timeout: 30_000 });
  const opened = await events(page);
  assert.equal(opened.pending.length, cliDetected.length, 'the pending group is not what the CLI finds');
  assert.equal(await page.locator('.timeline-event.pending').count(), opened.pending.length);
  const strikes = opened.pending.filter((e) => e.role === 'contact').length;
  assert.match(await page.textContent('.event-bar .event-pending'), new RegExp(`^${strikes} foot contacts found in the force plates`));
  assert.ok(await page.locator('.event-bar').isVisible(), 'the bar is not shown');
  // Each mark's tooltip names the event, its side, time and source; Left and Right differ in colour.
  const first = opened.pending[0];
  assert.match(await page.getAttribute('.timeline-event.pending >> nth=0', 'title'), new RegExp(`^${first.name} · ${first.context} · ${first.time.toFixed(3)} s, frame ${first.frame} · detected`));
  const colours = await page.evaluate(() => [...new Set([...document.querySelectorAll('.timeline-event')].map((m) => `${m.dataset.context}=${m.style.getPropertyValue('--ev')}`))]);
  assert.ok(colours.length >= 2 && new Set(colours.map((c) => c.split('=')[1])).size === colours.length, `sides share a colour: ${colours}`);

  await page.click('.event-bar .event-pending button:text-is("Accept")');
  let now = await events(page);
  assert.equal(now.pending.length, 0);
  assert.equal(now.events.filter((e) => e.source === 'detected').length, cliDetected.length);
  assert.equal(await page.locator('.timeline-event.pending').count(), 0);
  assert.match(await page.textContent('.event-bar .event-status'), /accepted/);

  // E adds an event at the playhead, named "Event" (none named yet), the time base's frame.
  await page.evaluate(() => window.viewer.seek(1.5));
  await page.locator('#viewport').click({ position: { x: 5, y: 300 } }); // the page has the keys
  await page.keyboard.press('e');
  await page.waitForFunction(() => window.viewer.events().events.some((e) => e.source === 'user'));
  now = await events(page);
  const added = now.events.find((e) => e.source === 'user');
  const t0 = await page.evaluate(() => window.viewer.state().time);
  assert.deepEqual([added.name, added.context, added.time, added.file], ['Event', 'General', t0, RUN[0]]);
  assert.equal(now.selected, added.id, 'the new event is not selected');
  assert.equal(await page.inputValue('.event-bar .event-name'), 'Event');

  // Dragged 80 px right on the timeline: it lands on a frame of the time base, the playhead with it.
  const mark = page.locator(`.timeline-event[data-id="${added.id}"]`);
  const box = await mark.boundingBox();
  const track = await page.locator('#timeline-events').boundingBox(); // the marks' span
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2, { steps: 4 });
  await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  await page.waitForFunction((id) => window.viewer.events().events.find((e) => e.id === id)?.time > 1.6, added.id);
  now = await events(page);
  const moved = now.events.find((e) => e.id === added.id);
  const span = await page.evaluate(() => [window.viewer.summary().frames, window.viewer.summary().frequency]);
  const duration = (span[0] - 1) / span[1];
  assert.ok(Math.abs(moved.time - (t0 + (80 / track.width) * duration)) < 2 / span[1], `dragged to ${moved.time} s from ${t0} s`);
  const state = await page.evaluate(() => window.viewer.state());
  assert.equal(state.time, moved.time, 'the playhead did not follow the drag');
  assert.equal(moved.frame, state.frame, "the moved event's frame is not the playhead's");

  // Dragged 60 px right on a plot, by its line: the same edit (no range selected), undone by Ctrl+Z.
  await page.click('#tab-plots');
  const over = page.locator('.plot-card .u-over >> nth=0');
  await over.scrollIntoViewIfNeeded();
  const ob = await over.boundingBox();
  const y = ob.y + ob.height * 0.6;
  const hoverTime = async (x) => {
    await page.mouse.move(x, y);
    return Number((await page.textContent('.plot-card .plot-hover-time >> nth=0')).replace(' s', ''));
  };
  const [x1, x2] = [ob.x + 40, ob.x + ob.width - 40];
  const [h1, h2] = [await hoverTime(x1), await hoverTime(x2)];
  const xOf = (t) => x1 + ((t - h1) / (h2 - h1)) * (x2 - x1);
  const px = xOf(moved.time);
  await page.mouse.move(px, y);
  assert.ok(await over.evaluate((o) => o.classList.contains('over-event')), "the plot's pointer does not say the line can be moved");
  await page.mouse.down();
  await page.mouse.move(px + 30, y, { steps: 4 });
  assert.ok(await page.locator('.plot-card .plot-event-drag >> nth=0').isVisible(), 'no line where the event goes');
  await page.mouse.move(px + 60, y, { steps: 4 });
  await page.mouse.up();
  await page.waitForFunction(([id, t]) => window.viewer.events().events.find((e) => e.id === id)?.time !== t, [added.id, moved.time]);
  const onPlot = (await events(page)).events.find((e) => e.id === added.id);
  const want = h1 + ((px + 60 - x1) / (x2 - x1)) * (h2 - h1);
  const perPx = (h2 - h1) / (x2 - x1);
  assert.ok(Math.abs(onPlot.time - want) < 2 * perPx, `dragged on the plot to ${onPlot.time} s, the pointer at ${want} s (${perPx} s a pixel)`);
  const afterPlot = await page.evaluate(() => window.viewer.state());
  assert.equal(afterPlot.time, onPlot.time, 'the playhead did not follow the drag on the plot');
  assert.equal(afterPlot.range ?? null, null, 'the drag on an event selected a range');
  await page.keyboard.press('Control+z');
  await page.waitForFunction(([id, t]) => window.viewer.events().events.find((e) => e.id === id)?.time === t, [added.id, moved.time]);
  // A drag from another (not selected) event's line still selects a range: the contacts lie a few pixels apart.
  const other = (await events(page)).events.find((e) => e.id !== added.id && Math.abs(e.time - moved.time) > 0.5);
  const ox = xOf(other.time);
  await page.mouse.move(ox, y);
  await page.mouse.down();
  await page.mouse.move(ox + 40, y, { steps: 4 });
  await page.mouse.move(ox + 80, y, { steps: 4 });
  await page.mouse.up();
  await page.waitForFunction(() => window.viewer.state().range);
  assert.equal((await events(page)).events.find((e) => e.id === other.id).time, other.time, 'a drag from an unselected event moved it');
  await page.mouse.dblclick(ox, y); // the range reset
  await page.waitForFunction(() => !window.viewer.state().range);

  // Renamed in the bar (Enter), and its side set to Left.
  await page.fill('.event-bar .event-name', 'Hit');
  await page.press('.event-bar .event-name', 'Enter');
  await page.selectOption('.event-bar .event-side', 'Left');
  await page.waitForFunction((id) => {
    const e = window.viewer.events().events.find((x) => x.id === id);
    return e?.name === 'Hit' && e.context === 'Left';
  }, added.id);

  // Info lists every event; a click on a row seeks there; Delete deletes it, Ctrl+Z brings it back.
  await page.click('#tab-info');
  const rows = page.locator('#panel-info .info-events tbody tr');
  assert.equal(await rows.count(), now.events.length);
  const before = (await events(page)).events.map(kept);
  const victim = (await events(page)).events[3];
  await page.click(`#panel-info .info-events tr[data-id="${victim.id}"] td.num >> nth=0`);
  assert.equal(await page.evaluate(() => window.viewer.state().time), victim.time, 'a click on a row did not seek there');
  assert.equal((await events(page)).selected, victim.id);
  await page.keyboard.press('Delete');
  assert.equal((await events(page)).events.length, before.length - 1);
  assert.equal(await page.locator(`.timeline-event[data-id="${victim.id}"]`).count(), 0);
  assert.match(await page.textContent('.event-bar .event-status'), new RegExp(`Deleted “${victim.name}”`));
  await page.keyboard.press('Control+z');
  assert.deepEqual((await events(page)).events.map(kept), before, 'Ctrl+Z did not bring the deleted event back');
  assert.match(await page.textContent('#panel-info .info-events'), /Hit/);

  // Pictures of the timeline and the Info table, wide and on a phone.
  await page.evaluate((id) => window.viewer.seek(window.viewer.events().events.find((e) => e.id === id).time), added.id);
  await page.click(`#panel-info .info-events tr[data-id="${added.id}"] td.num >> nth=0`);
  await frames2(page);
  await page.screenshot({ path: join(ctx.artifacts, 'events-1280x720.png') });
  await page.click('#tab-plots');
  await frames2(page);
  await page.screenshot({ path: join(ctx.artifacts, 'events-plots-1280x720.png') });

  // The link carries the list; a new page opens with it, nothing pending, the same events.
  const link = await page.evaluate(() => window.viewer.link());
  assert.match(link, /[#&]events=/);
  const again = await newPage(ctx, context, link);
  await again.waitForFunction((n) => window.viewer.events().events.length === n, before.length, { timeout: 30_000 });
  await again.waitForFunction(() => window.viewer.events().pending.length === 0 && !document.querySelector('.timeline-event.pending'));
  assert.deepEqual((await events(again)).events.map(kept), before, 'the link did not restore the same list');
  assert.equal(await again.locator('.timeline-event').count(), before.length);

  // The events CSV: the CLI's columns, its detected rows to the byte, the user's row with them.
  const [download] = await Promise.all([again.waitForEvent('download'), again.evaluate(() => window.viewer.exportAs('events-csv'))]);
  assert.equal(download.suggestedFilename(), 'qtm-running-JDX_S999_run_0021_events.csv');
  const csv = readFileSync(await download.path(), 'utf8').trim().split('\n');
  assert.equal(csv[0], cli[0]);
  assert.deepEqual(csv.slice(1).filter((l) => l.split(',')[4] === 'detected'), cliDetected);
  const hit = csv.find((l) => l.startsWith('Hit,'));
  assert.equal(hit, `Hit,Left,${moved.time},${moved.frame},user,${RUN[0]}`);

  // A phone upright: the timeline's row holds the marks, the bar fits the width.
  await again.setViewportSize({ width: 390, height: 844 });
  await again.evaluate((t) => window.viewer.seek(t), moved.time);
  const hitMark = await again.locator('.timeline-event[data-context="Left"][data-role="other"]').boundingBox();
  await again.mouse.click(hitMark.x + hitMark.width / 2, hitMark.y + hitMark.height / 2);
  const tapped = await events(again);
  assert.equal(tapped.events.find((e) => e.id === tapped.selected)?.name, 'Hit', 'a tap on the mark did not select it');
  await frames2(again);
  const bar = await again.locator('.event-bar').boundingBox();
  assert.ok(bar.x >= 0 && bar.x + bar.width <= 390, `the bar overflows the phone's width: ${JSON.stringify(bar)}`);
  await again.screenshot({ path: join(ctx.artifacts, 'events-phone-390x844.png') });
  await again.click('#tab-info');
  await again.locator('#panel-info .info-events').scrollIntoViewIfNeeded();
  await frames2(again);
  await again.screenshot({ path: join(ctx.artifacts, 'events-info-phone-390x844.png') });

  // Discarded, the detected contacts stay discarded in the link's page: found again, not offered.
  const fresh = await newPage(ctx, context, ctx.baseUrl + query);
  await fresh.waitForFunction(() => window.viewer.events().pending.length > 0, null, { timeout: 30_000 });
  await fresh.click('.event-bar .event-pending button:text-is("Discard")');
  assert.equal((await events(fresh)).discarded, true);
  await fresh.waitForFunction(() => /[#&]discarded=1/.test(location.hash), null, { timeout: 10_000 });
  const reopened = await newPage(ctx, context, await fresh.evaluate(() => window.viewer.link()));
  // Detection has ended once the markers' direction of progression is known.
  await reopened.waitForFunction(() => window.viewer.events().discarded && window.viewer.state().progression, null, { timeout: 30_000 });
  assert.equal((await events(reopened)).pending.length, 0, 'the discarded contacts are offered again');
  assert.equal(await reopened.locator('.timeline-event.pending').count(), 0);
  assert.equal(await reopened.locator('.event-bar .event-pending').isVisible(), false);

  assert.deepEqual(page.problems, []);
  assert.deepEqual(again.problems, []);
  assert.deepEqual([...fresh.problems, ...reopened.problems], []);
}, { timeout: 180_000 });

test('events: a walk without plates gets its contacts from the heel and toe markers; Side and Front look at it walking along +Y', async (ctx) => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  await page.route('**/gait/**', (r) => r.fulfill({ status: 200, body: readFileSync(join(ctx.root, 'tests/data/gait/walk_y.tsv')), contentType: 'text/tab-separated-values' }));
  await page.goto(`${ctx.baseUrl}?url=${encodeURIComponent('./gait/walk_y.tsv')}`);
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && window.viewer.state().progression, null, { timeout: 30_000 });
  const s = await page.evaluate(() => window.viewer.state());
  assert.equal(s.progression.name, '+Y');
  assert.equal(s.progression.treadmill, false);
  // The pending group is what `sixdof events --markers` finds in the same file.
  const cli = execFileSync(join(ctx.root, 'build/native/sixdof'), ['events', join(ctx.root, 'tests/data/gait/walk_y.tsv'), '--markers'], { stdio: ['ignore', 'pipe', 'ignore'] })
    .toString()
    .trim()
    .split('\n')
    .slice(1)
    .filter((l) => l.split(',')[4] === 'detected');
  const { pending } = await events(page);
  assert.ok(cli.length > 4, `the CLI found ${cli.length} contacts`);
  assert.deepEqual(
    pending.map((e) => `${e.name},${e.context},${e.time}`),
    cli.map((l) => l.split(',').slice(0, 3).join(',')),
  );
  assert.match(await page.textContent('.event-bar .event-pending'), /foot contacts found from the heel and toe markers/);
  assert.match(await page.getAttribute('.timeline-event.pending >> nth=0', 'title'), /detected from the heel and toe markers \(not yet accepted\)$/);
  // Side from the subject's right (+X for a walk along +Y), Front facing the subject (+Y).
  assert.match(await page.getAttribute('[data-view="side"]', 'title'), /sagittal plane, from the subject's right \(walking \+Y/);
  const look = async (view) => {
    await page.click(`[data-view="${view}"]`);
    await frames2(page);
    const { position, target } = (await page.evaluate(() => window.viewer.state())).camera;
    const d = position.map((v, i) => v - target[i]);
    const n = Math.hypot(...d);
    return d.map((v) => v / n);
  };
  const side = await look('side');
  assert.ok(side[0] > 0.99, `Side looks from ${side.map((v) => v.toFixed(3))}, not +X`);
  const front = await look('front');
  assert.ok(front[1] > 0.99, `Front looks from ${front.map((v) => v.toFixed(3))}, not +Y`);
  assert.deepEqual(page.problems, []);
});
