// Force plates as the page shows them (issue 28): the real running trial (a runner on an
// instrumented treadmill, two plates in lab coordinates, unzeroed, the Left one empty but for its
// noise and one brush) draws no arrow and no centre-of-pressure path in flight or on the empty
// plate, plots the plates' force
// beside the first markers, and Info reads each plate's unloaded level and loaded share; a force
// file alone whose plate rests at -56 N and writes its centre of pressure 12 m away is framed on
// the plate (Fit, F), not 12 m off, and reads as loaded only in its contact. Info's Contacts table
// lists the C++'s per-contact figures (its CSV is `sixdof contacts`'s) and shows a plate's name as
// text. Screenshots of both.
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { plateFile } from '../web/synthetic-plate.js';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const DIR = 'tests/data/samples';
const RUN = ['qtm-running-JDX_S999_run_0021.tsv', 'qtm-running-JDX_S999_run_0021_f_1.tsv', 'qtm-running-JDX_S999_run_0021_f_2.tsv'];
const SYNTHETIC = 'unzeroed_f_1.tsv';
const ODD_NAME = '<img src=x onerror="window.__xss=1">Plate, "A"'; // the synthetic plate's name

// A page at `query` whose /hosted/NAME answers the sample NAME, or the synthetic plate.
async function openHosted(ctx, query, { width = 1280, height = 720 } = {}) {
  const context = await ctx.browser.newContext({ viewport: { width, height }, serviceWorkers: 'block' });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && page.problems.push(`console.error: ${m.text()}`));
  await page.route('**/hosted/**', (r) => {
    const name = decodeURIComponent(new URL(r.request().url()).pathname.split('/hosted/')[1]);
    const body = name === SYNTHETIC ? Buffer.from(plateFile({ offset: -56, name: ODD_NAME })) : readFileSync(join(ctx.root, DIR, name));
    r.fulfill({ status: 200, body, contentType: 'text/tab-separated-values' });
  });
  await page.goto(`${ctx.baseUrl}?${query.map((n) => `url=${encodeURIComponent(`./hosted/${n}`)}`).join('&')}`);
  await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: 30_000 });
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'ready');
  return page;
}

async function seek(page, seconds) {
  await page.evaluate((t) => window.viewer.seek(t), seconds);
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
}

// The Info tab's Force plates rows, as cell texts; back to the plots after.
async function plateRows(page) {
  await page.click('#tab-info');
  const rows = await page.$$eval('#panel-info .info-section', (sections) => {
    const s = sections.find((x) => x.querySelector('h3')?.textContent === 'Force plates');
    return s ? [...s.querySelectorAll('tr')].map((tr) => [...tr.children].map((td) => td.textContent)) : [];
  });
  await page.click('#tab-plots');
  return rows;
}

// The Info tab's Contacts section: its title, notes and rows as cell texts (the head first).
async function contactRows(page) {
  await page.click('#tab-info');
  const out = await page.$eval('#panel-info [data-section="contacts"]', (s) => ({
    title: s.querySelector('h3').textContent,
    notes: [...s.querySelectorAll('.info-note')].map((p) => p.textContent),
    rows: [...s.querySelectorAll('tr')].map((tr) => [...tr.children].map((td) => td.textContent)),
  }));
  await page.click('#tab-plots');
  return out;
}

const camera = (page) => page.evaluate(() => window.viewer.state().camera);
const distance = (c) => Math.hypot(...c.position.map((v, k) => v - c.target[k]));

test('force plates: the running trial draws no arrow or COP path in flight or on the empty plate, plots the plates\' force, Info reads each plate unloaded and loaded', async (ctx) => {
  const page = await openHosted(ctx, RUN);
  const visible = (await page.evaluate(() => window.viewer.state())).visible;
  assert.deepEqual([visible.Left, visible.Right], [{ force: true, moment: false, cop: false }, { force: true, moment: false, cop: false }]);

  // Flight at 0.29-0.35 s (the Right plate's Force_Z 7-23 N about its unloaded 15 N; the Left
  // plate's noise -16 N at 0.315 s, 21 N below its unloaded 5 N, for 4 samples): no arrow.
  for (const t of [0.3, 0.31, 0.315, 0.32, 0.33, 0.34]) {
    await seek(page, t);
    for (const id of ['f1.p0', 'f2.p0']) assert.equal(await page.evaluate((i) => window.viewer.screenPoint(i), id), null, `an arrow on ${id} at ${t} s`);
  }
  await page.screenshot({ path: join(ctx.artifacts, 'forceplates-running-flight.png') });
  // The centre of pressure's path over the trail (0.5 s): both contacts' (to 0.286 s, from 0.376
  // s, on the file's Force_Z), nothing across the flight between them, on the floor; none on the
  // empty plate.
  await seek(page, 0.45);
  const path = await page.evaluate(() => window.viewer.trailPath('f2.p0'));
  assert.ok(path && path.segments.some((g) => g.t1 < 0.29) && path.segments.some((g) => g.t0 > 0.37), 'no path in both contacts');
  const across = path.segments.filter((g) => g.t1 > 0.287 && g.t0 < 0.375);
  assert.deepEqual(across, [], 'a path drawn across the flight');
  assert.ok(path.segments.every((g) => g.from[2] === 0 && g.to[2] === 0), 'a path off the floor');
  assert.deepEqual((await page.evaluate(() => window.viewer.trailPath('f1.p0'))).segments, [], 'a path on the empty plate');
  // Stance at 0.15 s (Right Force_Z about -2000 N): the arrow, under the markers.
  await seek(page, 0.15);
  assert.ok(await page.evaluate(() => window.viewer.screenPoint('f2.p0')), 'no arrow on the loaded Right plate');

  // F frames the runner: the target within the markers' reach, the camera a few metres away.
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press('f');
  const cam = await camera(page);
  assert.ok(cam.target[0] > 0 && cam.target[0] < 1500 && cam.target[1] > 0 && cam.target[1] < 1800, `F aimed at ${cam.target}`);
  assert.ok(distance(cam) < 6000, `F put the camera ${distance(cam)} mm away`);
  await page.screenshot({ path: join(ctx.artifacts, 'forceplates-running-stance.png') });

  const [head, ...rows] = await plateRows(page);
  assert.deepEqual(head, ['Plate', 'Model', 'Size', 'Data in', 'Loaded (+20\u00a0N)']);
  assert.deepEqual(rows.map((r) => r.slice(0, 4)), [['Left', 'Bertec Unknown', '1638 × 483 mm', 'lab'], ['Right', 'Bertec Unknown', '1638 × 483 mm', 'lab']]);
  // The Loaded cell: the share, then the level it counts from.
  const [left, right] = rows.map((r) => /^([\d.]+)%unloaded (-?[\d.]+)\u00a0N$/.exec(r[4]));
  assert.ok(left && right, `Loaded cells ${rows.map((r) => r[4])}`);
  // The C++'s baselines (plateContacts), numpy's 5.37 and 15.51 N (tests/data/golden/analysis/plates.json).
  assert.deepEqual([left[2], right[2]], ['5.4', '15.5']);
  // The Left plate: its one brush at 2.15-2.27 s (|F| >= 20 N in 20 % of its samples, noise).
  const share = (m) => Number(m[1]);
  assert.ok(share(left) > 0.5 && share(left) < 1.5, `Left loaded ${left[1]} %`);
  assert.ok(share(right) > 70 && share(right) < 76, `Right loaded ${right[1]} %`);

  // The Contacts table: the Right plate's 29 (numpy's first: 0.033-0.286 s, 2002 N, 278.7 N·s),
  // the Left plate's sentence; its CSV is sixdof contacts's.
  const contacts = await contactRows(page);
  assert.equal(contacts.title, 'Contacts (29)');
  assert.match(contacts.notes.join(' '), /The plate 'Left': no load exceeds the threshold of 20 N above its baseline/);
  assert.deepEqual(contacts.rows[0], ['Plate', '#', 'Start s', 'End s', 'Duration s', 'Peak N', 'Time to peak s', 'Impulse N·s', 'Loading rate kN/s', 'Max rate kN/s']);
  assert.equal(contacts.rows.length, 30);
  assert.deepEqual(contacts.rows[1], ['Right', '1', '0.033', '0.286', '0.253', '2002', '0.109', '278.7', '19.0', '93.0']);
  await page.click('#tab-info');
  await page.evaluate(() => document.querySelector('#panel-info [data-section="contacts"]').scrollIntoView());
  await page.screenshot({ path: join(ctx.artifacts, 'forceplates-contacts-1280.png') });
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#panel-info [data-field="contacts-csv"]')]);
  assert.equal(dl.suggestedFilename(), 'qtm-running-JDX_S999_run_0021_contacts.csv');
  const saved = join(mkdtempSync(join(tmpdir(), 'sixdof-e2e-contacts-')), dl.suggestedFilename());
  await dl.saveAs(saved);
  const csv = readFileSync(saved, 'utf8').trim().split('\n');
  assert.equal(csv.length, 30);
  assert.match(csv[0], /^file,plate,contact,start_s,end_s,duration_s,peak_N,peak_BW,/);
  assert.match(csv[1], /^qtm-running-JDX_S999_run_0021_f_2\.tsv,Right,1,0\.03292,0\.28583,/);
  // A click on a row goes to the contact's start.
  await page.click('#panel-info [data-section="contacts"] tbody tr:nth-child(2)');
  assert.ok(Math.abs((await page.evaluate(() => window.viewer.state().time)) - Number(csv[2].split(',')[3])) < 0.02, 'the row did not seek');
  await page.click('#tab-plots');

  // On a phone the table's last column (the Loaded share) stays on screen: the share wraps under its bar.
  await page.setViewportSize({ width: 390, height: 844 });
  await page.click('#tab-info');
  const edges = await page.$$eval('#panel-info .info-section', (sections) => {
    const s = sections.find((x) => x.querySelector('h3')?.textContent === 'Force plates');
    return [...s.querySelectorAll('tr > :last-child')].map((c) => c.getBoundingClientRect().right);
  });
  assert.ok(edges.length === 3 && edges.every((r) => r <= 390), `the Loaded column ends at ${edges} px of 390`);
  await page.evaluate(() => [...document.querySelectorAll('#panel-info h3')].find((h) => h.textContent === 'Force plates').scrollIntoView());
  await page.screenshot({ path: join(ctx.artifacts, 'forceplates-info-390.png') });
  assert.deepEqual(page.problems, []);
});

test('force plates: a force file alone, unzeroed at -56 N with its COP 12 m away, frames the plate and reads loaded only in its contact', async (ctx) => {
  const page = await openHosted(ctx, [SYNTHETIC]);
  await seek(page, 0.1); // before the contact: the -56 N of the offset, the COP at -12 m
  assert.equal(await page.evaluate(() => window.viewer.screenPoint('p0')), null, 'an arrow on the unloaded plate');
  await seek(page, 0.4);
  assert.ok(await page.evaluate(() => window.viewer.screenPoint('p0')), 'no arrow at the contact\'s peak');
  for (const frame of [() => page.dblclick('.scene-canvas'), () => page.keyboard.press('f')]) {
    await frame();
    const cam = await camera(page);
    // The plate lies at x 0-600, y -200-200; its arrows about 1 m high.
    assert.ok(Math.abs(cam.target[0] - 300) < 400 && Math.abs(cam.target[1]) < 400, `framed about ${cam.target}`);
    assert.ok(distance(cam) < 5000, `the camera ${distance(cam)} mm away`);
  }
  await page.screenshot({ path: join(ctx.artifacts, 'forceplates-unzeroed.png') });
  const [, row] = await plateRows(page);
  // The contact is 39 % of the file; the plate rests at -56 N (noise of ±3 N).
  assert.match(row[4], /^3[89]\.\d%unloaded -5\d\.\d\u00a0N$/);
  // The plate's name, as the file gives it, is text in the Contacts table: no element made of it.
  const contacts = await contactRows(page);
  assert.equal(contacts.title, 'Contacts (1)');
  assert.equal(contacts.rows[1][0], ODD_NAME);
  assert.equal(await page.evaluate(() => document.querySelector('#panel-info [data-section="contacts"] img') === null && !window.__xss), true);
  assert.deepEqual(page.problems, []);
});
