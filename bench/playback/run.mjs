#!/usr/bin/env node
// Playback benchmark (`npm run bench`, scripts/bench.sh): the viewer in headless Chromium with
// software WebGL at 1280x800 playing the demo, a 45 KB export just opened, a 10-body 200 MB
// capture with 10 s trails, 50 bodies and 200 markers with trails, and the demo presented (P) at
// 1920x1080 and 1280x720 as on a projector; each beside a plain three.js scene
// of the same canvas size (floor.html) measured in the same run. Prints medians of RUNS runs and
// ratios to the floor: frames per second, the longest frame, a plot zoom's and pan's time, time to open and
// shader programs.
//   node bench/playback/run.mjs [--dev] [--runs N] [--mb 200] [--only demo,small,big,many,markers,present,present720] [--tree DIR]
// --tree serves the viewer of another checkout (an older revision, for A/B) with this one's data.
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { benchCaptures } from './data.mjs';
import { SOFTWARE_WEBGL_ARGS, launchChromium } from '../../scripts/chromium.mjs';
import { startViewer } from './server.mjs';
import { markFlag, perFrame, sampleProcs } from './procs.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const args = process.argv.slice(2);
const opt = (name, d) => (args.includes(name) ? args[args.indexOf(name) + 1] : d);
const RUNS = Number(opt('--runs', 3));
const SECONDS = Number(opt('--seconds', 3));
const only = opt('--only', 'demo,small,big,many,markers,present,present720').split(',');
const VIEWPORT = { width: 1280, height: 800 };

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const MARK = markFlag();

// Animation frames over `ms` and what each cost the GPU process and the renderer:
// { fps, longest (ms), cost: { gpu, renderer (CPU ms per frame), gpuFaults } or null }.
async function frames(page, ms) {
  const before = sampleProcs(MARK);
  const r = await framesIn(page, ms);
  return { ...r, cost: perFrame(before, sampleProcs(MARK), r.count) };
}

function framesIn(page, ms) {
  return page.evaluate(
    (ms) =>
      new Promise((ok) => {
        const d = [];
        let t0 = 0;
        let last = 0;
        requestAnimationFrame(function f(t) {
          if (!t0) t0 = last = t;
          else d.push(t - last), (last = t);
          if (t - t0 < ms) requestAnimationFrame(f);
          else ok({ fps: (d.length / (last - t0)) * 1000, longest: Math.max(...d), count: d.length });
        });
      }),
    ms,
  );
}

async function floor(browser, base, size, antialias = true, viewport = VIEWPORT) {
  const page = await browser.newPage({ viewport });
  const three = join(root, 'node_modules/three/build');
  await page.route('**/__floor.html*', (r) => r.fulfill({ contentType: 'text/html', body: readFileSync(join(root, 'bench/playback/floor.html')) }));
  await page.route('**/__three/*', (r) => r.fulfill({ contentType: 'text/javascript', body: readFileSync(join(three, r.request().url().split('/').pop())) }));
  await page.goto(`${base}__floor.html?w=${size.w}&h=${size.h}${antialias ? '' : '&aa=0'}`, { timeout: 120_000 });
  await page.waitForFunction(() => window.ready);
  await frames(page, 500);
  const runs = [];
  for (let r = 0; r < RUNS; r++) runs.push(await frames(page, SECONDS * 1000));
  await page.close();
  return { fps: median(runs.map((x) => x.fps)), longest: median(runs.map((x) => x.longest)), cost: medianCost(runs) };
}

// The median of each cost over runs, or null without /proc.
function medianCost(runs) {
  if (runs.some((r) => !r.cost)) return null;
  return Object.fromEntries(Object.keys(runs[0].cost).map((k) => [k, median(runs.map((r) => r.cost[k]))]));
}

// Opens `file` through the file input (or the demo when null), plays it with trails, zooms.
// present: in presentation mode (ui/present.js), at `viewport`.
async function viewer(browser, base, file, trail, { viewport = VIEWPORT, present = false } = {}) {
  const page = await browser.newPage({ viewport });
  await page.goto(base, { timeout: 120_000 });
  await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 120_000 });
  const programsFirst = (await page.evaluate(() => window.viewer.sceneStats?.()))?.programs ?? null;
  let open = null;
  let interactive = null;
  let programsMade = null;
  if (file) {
    // As a user opens a file: once the page is idle after its first capture (it has made every
    // kind's shader programs then, scene/warm-up.js), 500 ms later.
    await page.waitForFunction(() => window.viewer.sceneStats?.()?.warm !== false, null, { timeout: 30_000 });
    await page.waitForTimeout(500);
    const idsBefore = (await page.evaluate(() => window.viewer.sceneStats?.()))?.programIds ?? [];
    // In the page: from the input's change event to ready with the new capture (its summary
    // differs from the one open before), and to the first animation frame after it that came
    // within 50 ms of the one before.
    await page.evaluate(() => {
      const input = document.querySelector('#file-input');
      const key = () => JSON.stringify(window.viewer.summary());
      const before = key();
      window.__open = new Promise((ok) => {
        input.addEventListener('change', () => {
          const t0 = performance.now();
          let ready = 0;
          let last = 0;
          requestAnimationFrame(function f(t) {
            if (!ready && document.body.dataset.state === 'ready' && key() !== before) ready = performance.now();
            if (ready && last && t - last < 50 && t > ready) return ok({ open: (ready - t0) / 1000, interactive: (t - t0) / 1000 });
            last = t;
            requestAnimationFrame(f);
          });
        }, { once: true, capture: true });
      });
    });
    await page.setInputFiles('#file-input', file);
    ({ open, interactive } = await page.evaluate(() => window.__open));
    await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 300_000, polling: 20 });
    const idsAfter = (await page.evaluate(() => window.viewer.sceneStats?.()))?.programIds ?? [];
    programsMade = idsAfter.filter((id) => !idsBefore.includes(id)).length;
  }
  if (present) {
    await page.evaluate(() => window.viewer.setPresentation(true));
    await page.waitForTimeout(500); // the layout and the plots' type settle
  }
  const after = await frames(page, 1000); // the first second after ready: any freeze shows here
  const stats = await page.evaluate(() => window.viewer.sceneStats?.() ?? null);
  await page.evaluate((s) => {
    const t = document.querySelector('#trail');
    if (s !== null) {
      t.value = String(s);
      t.dispatchEvent(new Event('input'));
    }
    window.viewer.setLoop(true);
    window.viewer.play();
  }, trail);
  await frames(page, 500);
  const runs = [];
  for (let r = 0; r < RUNS; r++) runs.push(await frames(page, SECONDS * 1000));
  await page.evaluate(() => window.viewer.pause());
  const zooms = [];
  for (let r = 0; r < RUNS; r++) {
    zooms.push(
      await page.evaluate(
        (r) =>
          new Promise((ok) => {
            const t0 = performance.now();
            window.viewer.setRange(0.1 * (r + 1), 0.1 * (r + 1) + 1);
            requestAnimationFrame(() => requestAnimationFrame(() => ok(performance.now() - t0)));
          }),
        r,
      ),
    );
    await page.evaluate(() => window.viewer.setRange(null));
  }
  // A pan of the zoomed range: a horizontal wheel over the first plot (plots/wheel.js).
  await page.evaluate(() => window.viewer.setRange(1, 2));
  const pans = [];
  for (let r = 0; r < RUNS; r++) {
    pans.push(
      await page.evaluate(
        () =>
          new Promise((ok) => {
            const over = document.querySelector('.plot-card .u-over');
            const t0 = performance.now();
            over.dispatchEvent(new WheelEvent('wheel', { deltaX: over.clientWidth / 10, bubbles: true, cancelable: true }));
            requestAnimationFrame(() => requestAnimationFrame(() => ok(performance.now() - t0)));
          }),
      ),
    );
  }
  await page.evaluate(() => window.viewer.setRange(null));
  const size = await page.evaluate(() => {
    const c = document.querySelector('.scene-canvas');
    return { w: c.clientWidth, h: c.clientHeight };
  });
  await page.close();
  return { fps: median(runs.map((x) => x.fps)), longest: median(runs.map((x) => x.longest)), cost: medianCost(runs), zoom: median(zooms), pan: median(pans), open, interactive, afterLongest: after.longest, programsFirst, programsMade, stats, size };
}

async function main() {
  // The synthetic captures only for the cases that open them (they need the native CLI).
  const synthetic = ['big', 'many', 'markers'].some((n) => only.includes(n));
  const caps = synthetic ? await benchCaptures(root, { cli: process.env.SIXDOF_CLI || join(root, 'build/native/sixdof'), bigMb: Number(opt('--mb', 200)) }) : {};
  const server = await startViewer(resolve(opt('--tree', root)), { dev: args.includes('--dev') });
  const browser = await launchChromium({ args: [...SOFTWARE_WEBGL_ARGS, MARK] });
  const f2 = (v) => (v == null ? '-' : v.toFixed(2));
  const f0 = (v) => (v == null ? '-' : v.toFixed(0));
  try {
    const cases = [
      ['demo', null, null], // as it opens: the default 3 s trails
      ['small', join(root, 'tests/data/samples/qtm-3d-2014-two-markers.tsv'), null], // the 45 KB export: open to interactive
      ['big', caps.big, 10],
      ['many', caps.many, 10],
      ['markers', caps.markers, 10],
      ['present', null, null, { present: true, viewport: { width: 1920, height: 1080 } }], // a projector: the 16-20 fps
      ['present720', null, null, { present: true, viewport: { width: 1280, height: 720 } }],
    ].filter(([n]) => only.includes(n));
    const labels = { demo: 'demo (6D, 2 bodies, 3 s trails)', small: '45 KB 3D export, opened', big: '10 bodies, big, 10 s trails', many: '50 bodies, 10 s trails', markers: '200 markers, 10 s trails', present: 'demo presented, 1920x1080', present720: 'demo presented, 1280x720' };
    console.log(`software WebGL, ${VIEWPORT.width}x${VIEWPORT.height} unless said, medians of ${RUNS} runs of ${SECONDS} s`);
    for (const [name, file, trail, how = {}] of cases) {
      const v = await viewer(browser, server.url, file, trail, how);
      const fl = await floor(browser, server.url, v.size, true, how.viewport);
      // The viewer is not multisampled on software WebGL: the same floor without, beside.
      const plain = v.stats && !v.stats.antialias ? await floor(browser, server.url, v.size, false, how.viewport) : null;
      console.log(
        `${labels[name].padEnd(30)} ${f2(v.fps).padStart(6)} fps (floor ${f2(fl.fps)}, ratio ${f2(v.fps / fl.fps)})` +
          `  longest ${f0(v.longest)} ms (floor ${f0(fl.longest)})  zoom ${f0(v.zoom)} ms, pan ${f0(v.pan)} ms` +
          (v.open != null ? `  open ${f2(v.open)} s, interactive ${f2(v.interactive)} s, longest frame after ${f0(v.afterLongest)} ms, programs made by the open ${v.programsMade}` : '') +
          (v.stats ? `  programs ${v.programsFirst}->${v.stats.programs}, draw calls ${v.stats.calls}` : '') +
          `  canvas ${v.size.w}x${v.size.h}` +
          (v.stats ? (v.stats.antialias ? ', multisampled' : ', not multisampled (software WebGL: scene/view.js; the floor is)') : ''),
      );
      if (plain)
        console.log(
          `${''.padEnd(30)} floor not multisampled: ${f2(plain.fps)} fps (ratio ${f2(v.fps / plain.fps)}), longest ${f0(plain.longest)} ms` +
            (v.cost && plain.cost ? `, GPU process ${f0(plain.cost.gpu)} ms a frame (ratio ${f2(v.cost.gpu / plain.cost.gpu)})` : ''),
        );
      if (v.cost && fl.cost)
        console.log(
          `${''.padEnd(30)} CPU per frame: GPU process ${f0(v.cost.gpu)} ms (floor ${f0(fl.cost.gpu)}, ratio ${f2(v.cost.gpu / fl.cost.gpu)}),` +
            ` renderer ${f0(v.cost.renderer)} ms (floor ${f0(fl.cost.renderer)}); GPU process page faults ${f0(v.cost.gpuFaults)} (floor ${f0(fl.cost.gpuFaults)})`,
        );
    }
  } finally {
    await browser.close().catch(() => {});
    await server.close();
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
