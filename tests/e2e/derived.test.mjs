// Derived series in the viewer: window.viewer.derive and the Channels tab's Add form, each plot
// compared value for value with `sixdof derive` (the native CLI) on the same file; share links,
// CSV export, a bad SPEC, and screenshots with two derived plots.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { switchBack, switchConvention } from './convention.mjs';
import { afterOpen } from './open.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const DEMO = 'public/demo/gimbal-aircraft_6D.tsv'; // bodies 'gimbal' and 'aircraft'
const SAMPLE = 'tests/data/samples/qtm-3d-2016-dynamic.tsv'; // 53 markers
const API_SPECS = ['velocity:aircraft', 'relative:gimbal:aircraft', 'distance:gimbal:aircraft'];

const waitState = (page, s, timeout = 30_000) => page.waitForFunction((x) => document.body.dataset.state === x, s, { timeout });
const state = (page) => page.evaluate(() => window.viewer.state());

async function open(ctx, { width = 1280, height = 800, url = ctx.baseUrl, mobile = false, downloads = false } = {}) {
  const phone = mobile ? { deviceScaleFactor: 2, hasTouch: true, isMobile: true } : {};
  const context = await ctx.browser.newContext({ viewport: { width, height }, acceptDownloads: downloads, ...phone });
  ctx.cleanup = () => context.close();
  return { context, page: await newPage(context, url) };
}

async function newPage(context, url) {
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && page.problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  page.on('console', (m) => m.type() === 'error' && page.problems.push(`console.error: ${m.text()}`));
  await page.goto(url);
  await waitState(page, 'ready');
  return page;
}

// `sixdof derive FILE SPEC...`: { header, columns: { name: [text per frame] } }.
function cliDerive(ctx, file, specs) {
  const bin = join(ctx.root, 'build/native/sixdof');
  assert.ok(existsSync(bin), `${bin} is missing: build the CLI first (cmake --build build/native)`);
  const lines = execFileSync(bin, ['derive', join(ctx.root, file), ...specs], { encoding: 'utf8', maxBuffer: 1 << 28 }).trim().split('\n');
  const header = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(','));
  return { header, columns: Object.fromEntries(header.map((h, k) => [h, rows.map((r) => r[k])])) };
}

// window.viewer.derive(spec), its values as plain arrays (null for NaN).
const derive = (page, spec) =>
  page.evaluate(async (s) => {
    const r = await window.viewer.derive(s);
    return { spec: r.spec, label: r.label, columns: r.columns, values: r.values.map((a) => Array.from(a, (v) => (Number.isNaN(v) ? null : v))) };
  }, spec);

// The plot cards of `spec` (a relative pose has two: its position's, then its angles', id
// '…#angles'): the first card's title, every card's own, and the legends in order.
const cardsOf = (spec) => `.plot-card[data-group="derived:${spec}"], .plot-card[data-group="derived:${spec}#angles"]`;
const plotted = (page, spec) =>
  page.evaluate(([s, sel]) => {
    const cards = window.viewer.state().derived.includes(s) ? [...document.querySelectorAll(sel)] : [];
    if (!cards.length) return null;
    return {
      title: cards[0].querySelector('.plot-item').textContent,
      titles: cards.map((c) => c.querySelector('.plot-title').textContent),
      legend: cards.flatMap((c) => [...c.querySelectorAll('.legend-label')].map((e) => e.textContent)),
    };
  }, [spec, cardsOf(spec)]);

// One column against the CLI's text: empty where NaN, else equal to within 1e-9 (relative).
function assertSameColumn(values, texts, name) {
  assert.equal(values.length, texts.length, `${name}: ${values.length} values, the CLI wrote ${texts.length}`);
  let worst = 0;
  let defined = 0;
  for (let i = 0; i < texts.length; i++) {
    if (texts[i] === '') {
      assert.equal(values[i], null, `${name}[${i}]: ${values[i]} where the CLI has no value`);
      continue;
    }
    assert.notEqual(values[i], null, `${name}[${i}]: no value where the CLI has ${texts[i]}`);
    const ref = Number(texts[i]);
    worst = Math.max(worst, Math.abs(values[i] - ref) / Math.max(1, Math.abs(ref)));
    defined++;
  }
  assert.ok(defined > texts.length / 2, `${name}: only ${defined} defined values`);
  assert.ok(worst <= 1e-9, `${name}: differs from the CLI by ${worst}`);
}

function assertSameAsCli(result, cli) {
  result.columns.forEach((c, k) => {
    assert.ok(c in cli.columns, `the CLI has no column ${c} (it has ${cli.header.join(', ')})`);
    assertSameColumn(result.values[k], cli.columns[c], c);
  });
}

// The legend text the plots show (web/app/format.js reading()), for the CLI's text.
function readingOf(text) {
  if (text === '') return '—';
  const v = Number(text);
  const a = Math.abs(v);
  return v.toFixed(a >= 1000 ? 1 : a >= 100 ? 2 : 3);
}

test('derived: velocity, relative pose and distance through window.viewer.derive equal `sixdof derive`, follow the playhead, can be removed', async (ctx) => {
  const { page } = await open(ctx);
  const plots0 = (await state(page)).plots;
  const cli = cliDerive(ctx, DEMO, API_SPECS);
  const results = [];
  for (const spec of API_SPECS) results.push(await derive(page, spec));
  assert.deepEqual(results.map((r) => r.spec), API_SPECS);
  assert.match(results[0].label, /^aircraft velocity, unfiltered, mm\/s$/);
  for (const r of results) assertSameAsCli(r, cli);
  const s = await state(page);
  assert.deepEqual(s.derived, API_SPECS);
  assert.equal(s.plots, plots0 + 4); // the relative pose: its position's plot and its angles'
  assert.equal(s.error, '');
  for (const r of results) {
    const card = await plotted(page, r.spec);
    assert.ok(card, `no plot card for ${r.spec}`);
    assert.equal(card.legend.length, r.columns.length);
    if (r.spec.startsWith('relative:')) {
      // mm and degrees on axes of their own: 20 degrees were a flat line beside 400 mm.
      assert.equal(r.label, 'aircraft in gimbal, XYZ: position mm, angles deg');
      assert.equal(card.title, 'aircraft in gimbal, XYZ');
      assert.deepEqual(card.titles, ['Position (mm)', 'Angles (deg)']);
    } else {
      assert.equal(card.title, r.label);
      assert.deepEqual(card.titles, ['']);
    }
  }
  // The legends show the values at the playhead, as every plot does.
  await page.evaluate(() => window.viewer.seek(7.5));
  await page.waitForTimeout(100);
  const { index } = await state(page);
  for (const spec of API_SPECS) {
    const shown = await page.$$eval(cardsOf(spec).replaceAll('"]', '"] .legend-value'), (els) => els.map((e) => e.textContent));
    const r = results.find((x) => x.spec === spec);
    assert.deepEqual(shown, r.columns.map((c) => readingOf(cli.columns[c][index])), `${spec} at frame index ${index}`);
  }
  // Remove the distance from its card.
  await page.click('.plot-card[data-group="derived:distance:gimbal:aircraft"] .plot-remove');
  const s2 = await state(page);
  assert.deepEqual(s2.derived, API_SPECS.slice(0, 2));
  assert.equal(s2.plots, plots0 + 3);
  assert.equal(await page.evaluate(() => window.viewer.removeDerived('velocity:aircraft')), true);
  assert.deepEqual((await state(page)).derived, API_SPECS.slice(1, 2));
  // The relative pose's angles card removes the SPEC: both its cards go.
  await page.click('.plot-card[data-group="derived:relative:gimbal:aircraft#angles"] .plot-remove');
  assert.deepEqual((await state(page)).derived, []);
  assert.equal((await state(page)).plots, plots0);
  assert.deepEqual(page.problems, []);
});

// Opens the Channels tab's Add form and adds a series with it; resolves to the SPEC it built.
async function addWithForm(page, kind, items, { seq, cutoff, frame } = {}) {
  await page.click('#tab-channels');
  const form = page.locator('.derive-add');
  if (!(await form.evaluate((d) => d.open))) await page.click('.derive-summary');
  await page.selectOption('.derive-form select >> nth=0', kind);
  const fields = page.locator('.derive-field:not([hidden]) select');
  for (let k = 0; k < items.length; k++) await fields.nth(k + 1).selectOption({ label: items[k] });
  if (seq != null) await page.locator('.derive-field:not([hidden]) select').nth(items.length + 1).selectOption(seq);
  if (cutoff != null) await page.fill('.derive-field input[type=number]', String(cutoff));
  if (frame != null) await page.locator('.derive-field:not([hidden]) select').last().selectOption(frame);
  const spec = await page.textContent('.derive-spec');
  const before = (await state(page)).derived.length;
  await page.click('.derive-actions button[type=submit]');
  await page.waitForFunction((n) => window.viewer.state().derived.length > n, before, { timeout: 20_000 });
  return spec;
}

test('derived: the Add form says a failure beside itself, not in a notice over it, until the form changes; the same item twice cannot be added', async (ctx) => {
  const { page } = await open(ctx);
  const noticeShown = () => page.evaluate(() => !document.querySelector('#notice').hidden);
  await page.click('#tab-channels');
  await page.click('.derive-summary');
  // A cutoff above Nyquist (150 Hz here): the C++ sentence under the form; the notice, which
  // floated over the form's selects, stays hidden.
  await page.selectOption('.derive-form select >> nth=0', 'speed');
  await page.fill('.derive-field input[type=number]', '200');
  await page.click('.derive-actions button[type=submit]');
  await page.waitForSelector('.derive-error:not([hidden])');
  assert.match(await page.textContent('.derive-error'), /asks for a 200 Hz low-pass, but the cutoff must be below half the sampling rate \(150 Hz\)/);
  assert.equal(await noticeShown(), false);
  // A cutoff below 0: Add disabled, and the form says why (the browser's own bubble was all).
  await page.fill('.derive-field input[type=number]', '-3');
  assert.equal(await page.isDisabled('.derive-actions button[type=submit]'), true);
  assert.equal(await page.textContent('.derive-spec'), 'The cutoff is a number of Hz, 0 or more (0: unfiltered).');
  // Changing the form clears it; a good cutoff adds.
  await page.fill('.derive-field input[type=number]', '10');
  assert.equal(await page.isHidden('.derive-error'), true);
  const spec = await page.textContent('.derive-spec');
  assert.match(spec, /^speed:.*:10$/);
  await page.click('.derive-actions button[type=submit]');
  await page.waitForFunction((s) => window.viewer.state().derived.includes(s), spec);
  assert.equal(await page.isHidden('.derive-error'), true);
  // One item as P and Q: no SPEC, Add disabled, and why (the Add showed the Plots tab).
  await page.click('#tab-channels');
  await page.selectOption('.derive-form select >> nth=0', 'distance');
  const fields = page.locator('.derive-field:not([hidden]) select');
  await fields.nth(1).selectOption({ label: 'gimbal' });
  await fields.nth(2).selectOption({ label: 'gimbal' });
  assert.equal(await page.isDisabled('.derive-actions button[type=submit]'), true);
  assert.equal(await page.textContent('.derive-spec'), 'Choose two different items.');
  await fields.nth(2).selectOption({ label: 'aircraft' });
  assert.equal(await page.textContent('.derive-spec'), 'distance:gimbal:aircraft');
  await page.screenshot({ path: join(ctx.artifacts, 'derived-form-1280x800.png') });
  assert.deepEqual(page.problems, []);
});

test('derived: the Add form builds relative, speed, angular velocity and angle3 SPECs from the file\'s names; the plots equal `sixdof derive`', async (ctx) => {
  const { page } = await open(ctx);
  const specs = [];
  specs.push(await addWithForm(page, 'relative', ['gimbal', 'aircraft'], { seq: 'ZYX' }));
  specs.push(await addWithForm(page, 'speed', ['aircraft'], { cutoff: 10 }));
  // The form keeps its fields after Add: speed's 10 Hz stands in angular velocity's Low-pass
  // until cleared; then a low-pass of its own (issue 31).
  specs.push(await addWithForm(page, 'angvel', ['aircraft'], { frame: 'local', cutoff: 0 }));
  specs.push(await addWithForm(page, 'angvel', ['aircraft'], { frame: 'local', cutoff: 6 }));
  assert.deepEqual(specs, ['relative:gimbal:aircraft:ZYX', 'speed:aircraft:10', 'angvel:aircraft:local', 'angvel:aircraft:local:6']);
  // Angles after Relative: its own default sequence, not the ZYX chosen for the relative pose.
  await page.click('#tab-channels');
  await page.selectOption('.derive-form select >> nth=0', 'relative');
  await page.selectOption('.derive-form select >> nth=0', 'angles');
  assert.match(await page.textContent('.derive-spec'), /^angles:[^:]+$/);
  assert.deepEqual((await state(page)).derived, specs);
  const cli = cliDerive(ctx, DEMO, specs);
  // The plotted series are the store's results: ask derive() for the same SPEC (answered from the store).
  for (const spec of specs) assertSameAsCli(await derive(page, spec), cli);
  assert.equal((await page.$$('.plot-card[data-group^="derived:"]')).length, 5); // the relative pose's two

  // Markers: a 3D file's names in the lists (as text), the angle at Q of P-Q-R.
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#open-button')]);
  await chooser.setFiles(join(ctx.root, SAMPLE));
  await page.waitForFunction(() => window.viewer.summary()?.kind === '3D' && document.body.dataset.state === 'ready');
  assert.deepEqual((await state(page)).derived, [], 'a new capture keeps the old derived series');
  const spec = await addWithForm(page, 'angle3', ['L_HUM', 'L_HLE', 'L_USP']);
  assert.equal(spec, 'angle3:L_HUM:L_HLE:L_USP');
  assertSameAsCli(await derive(page, spec), cliDerive(ctx, SAMPLE, [spec]));
  assert.deepEqual(page.problems, []);
});

test('derived: a share link reopens the same derived plots; Copy link includes them', async (ctx) => {
  const { context, page } = await open(ctx);
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(ctx.baseUrl).origin });
  for (const spec of ['distance:gimbal:aircraft', 'velocity:aircraft:12.5', 'relative:gimbal:aircraft']) await derive(page, spec);
  await page.evaluate(() => window.viewer.seek(2.5));
  await page.waitForFunction(() => /derived=/.test(location.hash) && /t=2\.5(&|$)/.test(location.hash), null, { timeout: 5000 });
  await page.click('#share-button');
  const link = await page.evaluate(async () => {
    for (let i = 0; i < 50 && !(await navigator.clipboard.readText()); i++) await new Promise((ok) => setTimeout(ok, 50));
    return navigator.clipboard.readText();
  });
  assert.match(link, /&derived=distance%3Agimbal%3Aaircraft,velocity%3Aaircraft%3A12\.5,relative%3Agimbal%3Aaircraft(&|$)/);
  const s1 = await state(page);
  const page2 = await newPage(context, link);
  await page2.waitForFunction((n) => window.viewer.state().derived.length === n, s1.derived.length, { timeout: 20_000 });
  const s2 = await state(page2);
  assert.deepEqual(s2.derived, s1.derived);
  assert.equal(s2.plots, s1.plots);
  assert.equal(s2.time, 2.5);
  for (const spec of s1.derived) assert.deepEqual(await plotted(page2, spec), await plotted(page, spec));
  assert.deepEqual(page2.problems, []);

  // A link whose SPEC does not fit the file: its sentence shows, the other SPECs still open.
  const page3 = await newPage(context, `${ctx.baseUrl}#derived=velocity%3Anope,distance%3Agimbal%3Aaircraft`);
  await page3.waitForFunction(() => window.viewer.state().derived.length === 1, null, { timeout: 20_000 });
  const s3 = await state(page3);
  assert.deepEqual(s3.derived, ['distance:gimbal:aircraft']);
  assert.match(s3.error, /Could not add “velocity:nope” .*'nope'/);

  // The address edited by hand on the open page: the new SPECs are added, the new failure said.
  await page3.evaluate(() => (location.hash = 'derived=speed%3Aaircraft%3Aabc,velocity%3Aaircraft'));
  await page3.waitForFunction(() => window.viewer.state().derived.includes('velocity:aircraft'), null, { timeout: 20_000 });
  await page3.waitForFunction(() => /speed:aircraft:abc/.test(window.viewer.state().error ?? ''), null, { timeout: 5000 });
  assert.deepEqual((await state(page3)).derived, ['distance:gimbal:aircraft', 'velocity:aircraft']);
  assert.doesNotMatch((await state(page3)).error, /velocity:nope/);

  // Two that do not fit: one notice names both (each used to replace the one before).
  const page4 = await newPage(context, `${ctx.baseUrl}#derived=velocity%3Anope,distance%3Agimbal%3Aaircraft,angles%3Aaircraft%3AXYQ`);
  await page4.waitForFunction(() => /derived series from the link/.test(window.viewer.state().error ?? ''), null, { timeout: 20_000 });
  const s4 = await state(page4);
  assert.deepEqual(s4.derived, ['distance:gimbal:aircraft']);
  assert.match(s4.error, /^Could not add 2 derived series from the link “velocity:nope”: .*'nope'.*\n“angles:aircraft:XYQ”: .*'XYQ'/);
});

test('derived: a bad SPEC rejects with its sentence, shows it on the page and keeps the capture', async (ctx) => {
  const { page } = await open(ctx);
  const before = await state(page);
  for (const [spec, names] of [
    ['velocity:nope', /'nope'.*'gimbal'.*'aircraft'/],
    ['angles:aircraft:XYQ', /'XYQ'/],
    ['warp:aircraft', /'warp'/],
  ]) {
    const err = await page.evaluate((s) => window.viewer.derive(s).then(() => null, (e) => ({ code: e.code, message: e.message })), spec);
    assert.ok(err, `${spec} was accepted`);
    assert.equal(err.code, 'BAD_SPEC');
    assert.match(err.message, names);
    const s = await state(page);
    assert.ok(s.error.includes(err.message), `the page shows "${s.error}", not "${err.message}"`);
    assert.equal(s.state, 'ready');
    assert.deepEqual(s.derived, []);
    assert.equal(s.plots, before.plots);
    assert.equal(await page.evaluate(() => window.viewer.summary().frames), 4800);
  }
  await page.screenshot({ path: join(ctx.artifacts, 'derived-bad-spec-1280x800.png') });
  assert.deepEqual(page.problems, []);
});

test('derived: CSV export has the derived columns, named as `sixdof derive` names them, with its values', async (ctx) => {
  const { page } = await open(ctx, { downloads: true });
  const dir = mkdtempSync(join(tmpdir(), 'sixdof-derived-'));
  const specs = ['velocity:aircraft', 'distance:gimbal:aircraft'];
  for (const spec of specs) await derive(page, spec);
  await page.evaluate(() => window.viewer.setRange(1, 2));
  await page.click('#export-button');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-export="csv"]')]);
  const path = join(dir, 'out.csv');
  await dl.saveAs(path);
  const lines = readFileSync(path, 'utf8').trim().split('\n');
  rmSync(dir, { recursive: true, force: true });
  const header = lines[0].split(',');
  const cli = cliDerive(ctx, DEMO, specs);
  const names = cli.header.slice(2);
  assert.deepEqual(header.slice(-names.length), names);
  const frameCol = header.indexOf('frame');
  let rows = 0;
  for (const line of lines.slice(1)) {
    const f = line.split(',');
    const i = Number(f[frameCol]) - 1;
    assert.equal(cli.columns.frame[i], f[frameCol]);
    assert.deepEqual(f.slice(-names.length), names.map((n) => cli.columns[n][i]), `frame ${f[frameCol]}`);
    rows++;
  }
  assert.ok(rows >= 300, `only ${rows} rows in 1 s at 300 Hz`);
});

test('derived: screenshots with two derived plots at 1280x800 and at phone size (390x844)', async (ctx) => {
  for (const [w, h, mobile] of [[1280, 800, false], [390, 844, true]]) {
    const { context, page } = await open(ctx, { width: w, height: h, mobile });
    await derive(page, 'velocity:aircraft');
    await derive(page, 'relative:gimbal:aircraft');
    await page.evaluate(() => window.viewer.seek(5));
    await page.locator('.plot-card[data-group="derived:relative:gimbal:aircraft"]').scrollIntoViewIfNeeded();
    await page.waitForTimeout(300);
    await page.screenshot({ path: join(ctx.artifacts, `derived-plots-${w}x${h}.png`) });
    for (const spec of ['velocity:aircraft', 'relative:gimbal:aircraft']) {
      const card = page.locator(`.plot-card[data-group="derived:${spec}"]`);
      const box = await card.boundingBox();
      assert.ok(box && box.x >= 0 && box.x + box.width <= w + 1, `${spec} card off screen: ${JSON.stringify(box)}`);
      const rm = await card.locator('.plot-remove').boundingBox();
      assert.ok(rm && rm.x + rm.width <= w && rm.width >= 24, `${spec} remove button: ${JSON.stringify(rm)}`);
    }
    await page.click('#tab-channels');
    await page.click('.derive-summary');
    await page.selectOption('.derive-form select >> nth=0', 'velocity');
    await page.waitForTimeout(100);
    const form = await page.locator('.derive-form').boundingBox();
    assert.ok(form && form.x >= 0 && form.x + form.width <= w + 1, `the Add form is off screen: ${JSON.stringify(form)}`);
    await page.screenshot({ path: join(ctx.artifacts, `derived-add-form-${w}x${h}.png`) });
    assert.deepEqual(page.problems, []);
    await context.close();
  }
});

// The statistics of the CLI's text of one column over frames [begin, end), by plain arithmetic.
function statsOfText(texts, times, begin, end) {
  let n = 0, sum = 0, sum2 = 0, min = Infinity, max = -Infinity, tMin = NaN, tMax = NaN;
  for (let i = begin; i < end; i++) {
    if (texts[i] === '') continue;
    const v = Number(texts[i]);
    n++;
    sum += v;
    sum2 += v * v;
    if (v < min) [min, tMin] = [v, times[i]];
    if (v > max) [max, tMax] = [v, times[i]];
  }
  const mean = sum / n;
  let ss = 0;
  for (let i = begin; i < end; i++) if (texts[i] !== '') ss += (Number(texts[i]) - mean) ** 2;
  return { count: n, min, max, mean, sd: Math.sqrt(ss / (n - 1)), rms: Math.sqrt(sum2 / n), timeOfMin: tMin, timeOfMax: tMax };
}

test('derived: with more plots shown than Info lists statistics of, the derived series come first and a note says how many', async (ctx) => {
  // 53 markers, every plot shown: 53 groups and the derived one; Info lists 24. The derived
  // series (added last) was the one dropped, and nothing said so.
  const { page } = await open(ctx);
  await page.setInputFiles('#file-input', join(ctx.root, 'tests/data/samples/qtm-3d-2016-dynamic.tsv'));
  await waitState(page, 'ready');
  const groups = await page.evaluate(() => {
    let n = 0;
    for (const [label, quantities] of Object.entries(window.viewer.state().visible)) {
      for (const q of Object.keys(quantities)) n += window.viewer.setVisible(label, q, true) ? 1 : 0;
    }
    return n;
  });
  assert.ok(groups > 24, `${groups} plot groups`);
  const { label } = await derive(page, 'speed:L_HEAD');
  await page.click('#tab-info');
  await page.waitForFunction(() => document.querySelector('.info-stats-cut'), null, { timeout: 30_000 });
  const titles = await page.$$eval('[data-testid="info-stats"] .info-stats-title', (ts) => ts.map((t) => t.textContent));
  assert.equal(titles.length, 24);
  assert.equal(titles[0], label);
  assert.equal(await page.textContent('.info-stats-cut'), `The first 24 of the ${groups + 1} plots shown (derived series first); hide some in Channels to see the others here.`);
  assert.deepEqual(page.problems, []);
});

test('derived: statistics in the Info tab and viewer.stats over the selected range equal the arithmetic of `sixdof derive`', async (ctx) => {
  const { page } = await open(ctx);
  const spec = 'speed:aircraft';
  const cli = cliDerive(ctx, DEMO, [spec]);
  const times = cli.columns.time.map(Number);
  await derive(page, spec);
  await page.evaluate(() => window.viewer.setRange(2, 5));
  await page.click('#tab-info');
  const title = 'aircraft speed, unfiltered (mm/s)';
  await page.waitForFunction((t) => [...document.querySelectorAll('.info-stats-title')].some((e) => e.textContent.startsWith(t.split(' (')[0])), title, { timeout: 20_000 });
  const begin = times.findIndex((t) => t >= 2);
  const end = times.findIndex((t) => t > 5);
  const want = statsOfText(cli.columns[spec], times, begin, end);
  const got = await page.evaluate((s) => window.viewer.stats(s), spec);
  assert.deepEqual(got.range, [2, 5]);
  assert.equal(got.frames, end - begin);
  const s = got.series[0];
  for (const key of Object.keys(want)) {
    assert.ok(Math.abs(s[key] - want[key]) <= 1e-9 * Math.max(1, Math.abs(want[key])), `${key}: ${s[key]} vs ${want[key]}`);
  }
  // The section shows the same numbers as the API, as the plots write them.
  await page.waitForFunction(() => /2\.000 – 5\.000 s/.test(document.querySelector('[data-testid="info-stats"] h3')?.textContent ?? ''));
  const row = await page.$$eval('[data-testid="info-stats"] .info-stats-title', (titles, label) => {
    const t = titles.find((e) => e.textContent.startsWith(label));
    return [...t.nextElementSibling.querySelectorAll('tbody tr:first-child td')].map((td) => td.textContent);
  }, 'aircraft speed');
  assert.equal(row[0], 'speed');
  assert.equal(row[1], readingOf(String(want.min)));
  assert.equal(row[2], readingOf(String(want.max)));
  assert.equal(row[4], readingOf(String(want.mean)));
  assert.equal(row[7], `${want.timeOfMin.toFixed(3)} s`);
  // A file's own group by item label and quantity; an unknown key gives null.
  const pos = await page.evaluate(() => window.viewer.stats('gimbal', 'position'));
  assert.deepEqual(pos.series.map((x) => x.label), ['X', 'Y', 'Z']);
  assert.ok(pos.series.every((x) => x.count === pos.frames && x.trackedShare === 1), JSON.stringify(pos.series[0]));
  assert.equal(await page.evaluate(() => window.viewer.stats('no such thing')), null);
  // The whole capture once the range is cleared.
  await page.evaluate(() => window.viewer.setRange(null));
  await page.waitForFunction(() => /whole capture/.test(document.querySelector('[data-testid="info-stats"] h3')?.textContent ?? ''));
  const whole = await page.evaluate((sp) => window.viewer.stats(sp), spec);
  assert.equal(whole.frames, times.length);
  assert.equal(whole.series[0].count, cli.columns[spec].filter((x) => x !== '').length);
  await page.screenshot({ path: join(ctx.artifacts, 'derived-info-stats-1280x800.png') });
  assert.deepEqual(page.problems, []);
});

test('derived: a body angle card switches convention (the file\'s own marked) to the derived angles of `sixdof derive`, and back', async (ctx) => {
  const { page } = await open(ctx);
  const group = 'b0:angles';
  const r = await switchConvention(page, { group, body: 'gimbal', own: 'XYZ', seq: 'ZYX' });
  assertSameAsCli(r, cliDerive(ctx, DEMO, [r.spec]));
  await page.$eval(r.derivedCard, (e) => e.scrollIntoView());
  await page.screenshot({ path: join(ctx.artifacts, 'derived-angle-convention-1280x800.png') });
  // Back to the file's columns: the derived card goes, the file's card returns.
  await switchBack(page, { group, ...r });
  assert.deepEqual(page.problems, []);
});

test('derived: the Add form offers the plate SPECs where the files hold a force plate; freemoment and grf of the running trial equal `sixdof derive`', async (ctx) => {
  const { page } = await open(ctx);
  await page.click('#tab-channels');
  await page.click('.derive-summary');
  const offered = () =>
    page.evaluate(() => Object.fromEntries([...document.querySelector('.derive-form select').options].map((o) => [o.value, !o.disabled])));
  const demo = await offered();
  assert.equal(demo.grf, false, 'the demo has no force plate: no grf');
  assert.equal(demo.freemoment, false);
  assert.equal(demo.velocity, true);
  const base = 'tests/data/samples/qtm-running-JDX_S999_run_0021';
  const files = [`${base}.tsv`, `${base}_f_1.tsv`, `${base}_f_2.tsv`].map((f) => join(ctx.root, f));
  await afterOpen(page, () => page.setInputFiles('#file-input', files));
  const running = await offered();
  assert.equal(running.grf, true);
  assert.equal(running.freemoment, true);
  const spec = await addWithForm(page, 'freemoment', ['Right']);
  assert.equal(spec, 'freemoment:Right');
  // Forces in body weights: the mass field (kg) in the SPEC.
  await page.selectOption('.derive-form select >> nth=0', 'grf');
  await page.locator('.derive-field:not([hidden]) select').nth(1).selectOption({ label: 'Right' });
  await page.fill('.derive-field:not([hidden]) input[type=number]', '70');
  const grf = await page.textContent('.derive-spec');
  await page.click('.derive-actions button[type=submit]');
  await page.waitForFunction(() => window.viewer.state().derived.length === 2, null, { timeout: 20_000 });
  assert.equal(grf, 'grf:Right:70');
  const cli = cliDerive(ctx, `${base}_f_2.tsv`, [spec, grf]);
  for (const s of [spec, grf]) assertSameAsCli(await derive(page, s), cli);
  const card = `.plot-card[data-group="derived:${spec}"]`;
  await page.waitForSelector(card);
  const shown = await plotted(page, spec);
  assert.match(shown.title, /Right free moment/, JSON.stringify(shown));
  assert.match((await plotted(page, grf)).title, /Right ground reaction force/);
  await page.$eval(card, (e) => e.scrollIntoView());
  await page.screenshot({ path: join(ctx.artifacts, 'derived-free-moment-1280x800.png') });
  // The Add form with grf chosen (its plate list and Body mass field), at three sizes in both themes.
  await page.click('#tab-channels');
  await page.selectOption('.derive-form select >> nth=0', 'grf');
  for (const [width, height] of [[1280, 720], [1920, 1080], [390, 844]]) {
    await page.setViewportSize({ width, height });
    for (const theme of ['dark', 'light']) {
      await page.evaluate((t) => window.viewer.setTheme(t), theme);
      await page.$eval('.derive-form', (e) => e.scrollIntoView({ block: 'center' }));
      await page.screenshot({ path: join(ctx.artifacts, `derived-plate-form-${width}x${height}-${theme}.png`) });
    }
  }
  assert.deepEqual(page.problems, []);
});

// Three viewports and two themes each: longer than one test's default on a loaded machine.
tests.push({ name: 'derived: the Add form offers EMG for an analog file\'s channels; its envelope and RMS equal `sixdof derive`; screenshots in both themes', timeout: 300_000, fn: async (ctx) => {
  const EMG = 'tests/data/emg/emg_01_a.tsv'; // 'EMG R VL', 'EMG R BF', 'Sync' at 2 kHz
  for (const [w, h, mobile] of [[1280, 720, false], [1920, 1080, false], [390, 844, true]]) {
    const { context, page } = await open(ctx, { width: w, height: h, mobile });
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#open-button')]);
    await chooser.setFiles(join(ctx.root, EMG));
    await page.waitForFunction(() => window.viewer.summary()?.kind === 'analog' && document.body.dataset.state === 'ready');
    await page.click('#tab-channels');
    if (!(await page.locator('.derive-add').evaluate((d) => d.open))) await page.click('.derive-summary');
    // An analog file has no body or marker: only the kinds of a channel are offered.
    const offered = await page.$$eval('.derive-form select >> nth=0', ([s]) => [...s.options].filter((o) => !o.disabled).map((o) => o.value));
    assert.deepEqual(offered, ['emg']);
    if (w === 1280) {
      const envelope = await addWithForm(page, 'emg', ['EMG R VL']);
      assert.equal(envelope, 'emg:EMG R VL');
      await page.click('#tab-channels');
      await page.locator('.derive-field:not([hidden]) select').nth(2).selectOption('rms');
      const rms = await addWithForm(page, 'emg', ['EMG R BF']);
      assert.equal(rms, 'emg:EMG R BF:rms');
      const cli = cliDerive(ctx, EMG, [envelope, rms]);
      for (const spec of [envelope, rms]) assertSameAsCli(await derive(page, spec), cli);
      const card = await plotted(page, envelope);
      assert.equal(card.title, 'EMG R VL envelope, band-pass 20\u2013450 Hz, low-pass 6 Hz');
      // Each envelope's onsets and offsets wait on the timeline as detected events, of the side the
      // channel's name says (R: Right), accepted as the foot contacts are.
      await page.waitForFunction(() => ['EMG R VL', 'EMG R BF'].every((n) => window.viewer.events().pending.some((e) => e.name === `${n} onset`)));
      const { pending } = await page.evaluate(() => window.viewer.events());
      assert.ok(pending.every((e) => /^EMG R (VL|BF) (onset|offset)$/.test(e.name) && e.context === 'Right' && e.source === 'detected'), JSON.stringify(pending[0]));
      assert.equal(await page.locator('#timeline-events .timeline-event.pending').count(), pending.length);
      assert.match(await page.locator('.event-bar .event-pending .event-text').textContent(), /^\d+ EMG onsets found in the envelopes/);
      await page.click('#tab-plots');
      await page.screenshot({ path: join(ctx.artifacts, 'derived-emg-onsets-pending.png') });
      assert.equal(await page.evaluate(() => window.viewer.acceptEvents()), pending.length);
      assert.equal((await page.evaluate(() => window.viewer.events())).events.filter((e) => e.source === 'detected').length, pending.length);
      // The spectrum of the EMG R VL channel over the range (samples 1000-2999, 0.5-1.4995 s): SciPy's
      // welch (tests/data/golden/analysis/emg.json) mean and median frequency, drawn under its series.
      const welch = JSON.parse(readFileSync(join(ctx.root, 'tests/data/golden/analysis/emg.json'), 'utf8')).welch;
      await page.evaluate(() => window.viewer.setRange(0.5, 1.4995));
      const vl = '.plot-card[data-group="c0:values"]';
      await page.click(`${vl} .spectrum-toggle`);
      await page.waitForFunction((c) => /^Welch/.test(document.querySelector(`${c} .spectrum-line`)?.textContent ?? ''), vl);
      assert.equal(await page.textContent(`${vl} .spectrum-line`), `Welch PSD over 0.50–1.50 s · mean ${welch.mean.toFixed(1)} Hz (dashed) · median ${welch.median.toFixed(1)} Hz`);
      assert.equal(await page.locator(`${vl} .spectrum-area canvas`).count(), 1);
      await page.locator(vl).scrollIntoViewIfNeeded();
      await page.screenshot({ path: join(ctx.artifacts, 'derived-emg-spectrum.png') });
      await page.evaluate(() => window.viewer.setRange(null));
      // % MVC from another file (Open MVC trial… by the Peak field): a file without the channel is
      // said under the form; the trial itself as its own MVC gives peak= its envelope's peak and
      // mvc= its name, the series peaks at 100 % MVC, the title names the file.
      await page.click('#tab-channels');
      await page.selectOption('.derive-form select >> nth=0', 'emg');
      await page.locator('.derive-field:not([hidden]) select').nth(1).selectOption({ label: 'EMG R VL' });
      await page.locator('.derive-field:not([hidden]) select').nth(2).selectOption('envelope');
      await page.setInputFiles('.derive-field input[type=file]', join(ctx.root, 'tests/data/emg/emg_02_a.tsv'));
      await page.waitForFunction(() => !document.querySelector('.derive-error').hidden);
      assert.match(await page.textContent('.derive-error'), /'EMG R VL'.*emg_02_a\.tsv|emg_02_a\.tsv.*'EMG R VL'/);
      await page.setInputFiles('.derive-field input[type=file]', join(ctx.root, EMG));
      await page.waitForFunction(() => /^emg:EMG R VL:peak=0\.\d+:mvc=emg_01_a\.tsv$/.test(document.querySelector('.derive-spec').textContent));
      await page.screenshot({ path: join(ctx.artifacts, 'derived-emg-mvc-form.png') });
      const mvcSpec = await page.textContent('.derive-spec');
      await page.click('.derive-actions button[type=submit]');
      await page.waitForFunction((s) => window.viewer.state().derived.includes(s), mvcSpec);
      const mvcCard = await plotted(page, mvcSpec);
      assert.match(mvcCard.title, /, % MVC \(peak 0\.\d+ in emg_01_a\.tsv\)$/);
      const mvcValues = (await derive(page, mvcSpec)).values[0];
      assert.ok(Math.abs(Math.max(...mvcValues) - 100) < 1e-9, `the MVC-normalised envelope peaks at ${Math.max(...mvcValues)} %`);
      await page.click('#tab-plots');
      await page.locator(`.plot-card[data-group="derived:${mvcSpec}"]`).scrollIntoViewIfNeeded();
      await page.screenshot({ path: join(ctx.artifacts, 'derived-emg-mvc-plot.png') });
    } else {
      await derive(page, 'emg:EMG R VL');
    }
    for (const theme of ['dark', 'light']) {
      await page.evaluate((t) => window.viewer.setTheme(t), theme);
      await page.click('#tab-plots');
      await page.locator('.plot-card[data-group="derived:emg:EMG R VL"]').scrollIntoViewIfNeeded();
      await page.waitForTimeout(300);
      await page.screenshot({ path: join(ctx.artifacts, `derived-emg-plot-${w}x${h}-${theme}.png`) });
      await page.click('#tab-channels');
      await page.selectOption('.derive-form select >> nth=0', 'emg');
      await page.waitForTimeout(200);
      await page.screenshot({ path: join(ctx.artifacts, `derived-emg-form-${w}x${h}-${theme}.png`) });
    }
    assert.deepEqual(page.problems, []);
    await context.close();
  }
} });
