#!/usr/bin/env node
// The real-browser tests: builds the viewer (vite build into a temporary folder), serves it with
// vite preview on a free port, drives Debian's Chromium through playwright-core, and stops it
// all again. One browser and one built site serve every test; each test gets a browser context
// of its own while it runs (storage, routes, permissions and service workers; a context is reused
// by a later test only once cleaned, tests/e2e/pool.mjs) and its own ctx, so tests are
// independent of each other and of their order, and two run at once by default. Exits non-zero
// when a test fails; the last line is "N passed, N failed".
//
//   node tests/e2e/run.mjs            build + preview (what CI runs)
//   node tests/e2e/run.mjs --dev      the vite dev server instead (faster while editing)
//   node tests/e2e/run.mjs -g plots   only tests whose name contains "plots"
//   node tests/e2e/run.mjs -j 1       one test at a time (default 2, or SIXDOF_E2E_JOBS)
//   node tests/e2e/run.mjs --dist DIR serve DIR, a site already built by vite build, as is
//   node tests/e2e/run.mjs --fresh    a new browser context for every test (no reuse, see pool.mjs)
//
// A test is { name, fn(ctx), timeout?, alone? }: fn gets ctx = { browser, baseUrl, root,
// artifacts, distDir, cleanup }, sets ctx.cleanup to close what it opened, and throws to fail;
// alone: true runs it with no other test at the same time. What a test prints is shown under
// its result line.
//
// No mocks: the page runs the real web/lib API and the real wasm parser.
import { AsyncLocalStorage } from 'node:async_hooks';
import { mkdirSync, mkdtempSync, rmSync, existsSync, readFileSync, readdirSync } from 'node:fs';
import { createServer as netServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build, preview, createServer } from 'vite';
import { tests as viewerTests } from './viewer.test.mjs';
import { tests as shareTests } from './share.test.mjs';
import { tests as exportTests } from './export.test.mjs';
import { tests as hostingTests } from './hosting.test.mjs';
import { tests as safetyTests } from './safety.test.mjs';
import { tests as fallbackTests } from './fallback.test.mjs';
import { tests as derivedTests } from './derived.test.mjs';
import { tests as measurementTests } from './measurement.test.mjs';
import { tests as skeletonTests } from './skeleton.test.mjs';
import { tests as honestTests } from './honest.test.mjs';
import { tests as presentTests } from './present.test.mjs';
import { tests as sceneTests } from './scene.test.mjs';
import { tests as framesTests } from './frames.test.mjs';
import { tests as plotsTests } from './plots.test.mjs';
import { tests as compareTests } from './compare.test.mjs';
import { tests as lessonTests } from './lesson.test.mjs';
import { tests as findingTests } from './finding.test.mjs';
import { tests as cyclesTests } from './cycles.test.mjs';
import { tests as eventsTests } from './events.test.mjs';
import { tests as jointsTests } from './joints.test.mjs';
import { tests as forcePlatesTests } from './forceplates.test.mjs';
import { tests as c3dTests } from './c3d.test.mjs';
import { SOFTWARE_COMPOSITING_ARGS, SOFTWARE_WEBGL_ARGS, launchChromium } from '../../scripts/chromium.mjs';
import { contextPool } from './pool.mjs';

const tests = [...viewerTests, ...shareTests, ...exportTests, ...hostingTests, ...safetyTests, ...fallbackTests, ...derivedTests, ...measurementTests, ...skeletonTests, ...honestTests, ...presentTests, ...sceneTests, ...framesTests, ...plotsTests, ...compareTests, ...lessonTests, ...findingTests, ...cyclesTests, ...eventsTests, ...jointsTests, ...forcePlatesTests, ...c3dTests];

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const configFile = join(root, 'vite.config.js');
const artifacts = join(root, 'tests/artifacts');
const args = process.argv.slice(2);
const dev = args.includes('--dev');
const option = (flag) => (args.includes(flag) ? args[args.indexOf(flag) + 1] : null);
const grep = option('-g');
const prebuilt = option('--dist');
const jobs = Math.max(1, Number(option('-j') ?? process.env.SIXDOF_E2E_JOBS ?? 2) || 1);
const TEST_TIMEOUT_MS = 90_000;

function freePort() {
  return new Promise((ok, fail) => {
    const s = netServer();
    s.unref();
    s.on('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => ok(port));
    });
  });
}

// The CPU seconds (user + system) of this process and every process under it so far (Chromium's
// browser, GPU, renderers, utilities), from /proc (Linux; null elsewhere). A live process counts its
// own time and that of the children it has reaped (cutime, cstime), so a renderer of a closed context
// is counted by the zygote that reaped it, and a dead process is never counted twice. Read while the
// browser still runs; what a busy machine changes least, unlike wall time.
function treeCpuSeconds() {
  try {
    const tick = 100; // USER_HZ: 100 on every Linux this runs on
    const parent = new Map();
    const times = new Map();
    for (const pid of readdirSync('/proc')) {
      if (!/^\d+$/.test(pid)) continue;
      try {
        const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
        const f = stat.slice(stat.lastIndexOf(')') + 2).split(' '); // from field 3, state
        parent.set(Number(pid), Number(f[1]));
        times.set(Number(pid), (Number(f[11]) + Number(f[12]) + Number(f[13]) + Number(f[14])) / tick);
      } catch {
        // gone meanwhile
      }
    }
    // This process counts too, with the children it reaped (a test's own browser, the CLI).
    const mine = (pid) => {
      for (let p = pid; p > 1; p = parent.get(p)) if (p === process.pid) return true;
      return false;
    };
    let s = 0;
    for (const [pid, t] of times) if (mine(pid)) s += t;
    return s;
  } catch {
    return null;
  }
}

function withTimeout(promise, ms, what) {
  let timer;
  return Promise.race([
    promise.finally(() => clearTimeout(timer)),
    new Promise((_, fail) => {
      timer = setTimeout(() => fail(new Error(`${what} timed out after ${ms / 1000} s`)), ms);
    }),
  ]);
}

async function startServer() {
  const port = await freePort();
  if (dev) {
    const server = await createServer({ configFile, logLevel: 'warn', server: { host: '127.0.0.1', port, strictPort: true } });
    await server.listen();
    return { url: `http://127.0.0.1:${port}/`, close: () => server.close() };
  }
  const outDir = prebuilt ? resolve(prebuilt) : mkdtempSync(join(tmpdir(), 'sixdof-e2e-'));
  if (!prebuilt) {
    const t0 = Date.now();
    await build({ configFile, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
    console.log(`built in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  }
  const server = await preview({
    configFile,
    logLevel: 'warn',
    build: { outDir },
    preview: { host: '127.0.0.1', port, strictPort: true, open: false },
  });
  return {
    url: `http://127.0.0.1:${port}/`,
    outDir,
    close: async () => {
      await new Promise((ok) => server.httpServer.close(ok));
      if (!prebuilt) rmSync(outDir, { recursive: true, force: true });
    },
  };
}

// console.log inside a test goes to that test's own lines (tests run side by side).
const testLog = new AsyncLocalStorage();
const print = console.log.bind(console);
console.log = (...a) => {
  const lines = testLog.getStore();
  if (lines) lines.push(a.join(' '));
  else print(...a);
};

// Runs one test with its own ctx; resolves to { ok, seconds, lines }.
async function runOne(t, shared) {
  const ctx = { ...shared, cleanup: null };
  const lines = [];
  const t0 = Date.now();
  let error = null;
  await testLog.run(lines, async () => {
    try {
      // A test may ask for more than the default; with `jobs` tests sharing the machine each has
      // that many times its budget (a guard against a hang, not a speed check).
      await withTimeout(t.fn(ctx), (t.timeout ?? TEST_TIMEOUT_MS) * (t.alone ? 1 : jobs), t.name);
    } catch (err) {
      error = err;
    } finally {
      await Promise.resolve(ctx.cleanup?.()).catch((err) => lines.push(`      cleanup failed: ${err?.message ?? err}`));
    }
  });
  return { ok: !error, error, seconds: (Date.now() - t0) / 1000, lines };
}

async function main() {
  if (!existsSync(join(root, 'web/lib/wasm/sixdof.wasm'))) {
    console.error('web/lib/wasm/sixdof.wasm is missing: build the parser first (npm run build).');
    console.log('0 passed, 1 failed');
    process.exit(1);
  }
  mkdirSync(artifacts, { recursive: true });
  const started = Date.now();
  const server = await startServer();
  const browser = await launchChromium({ args: [...SOFTWARE_WEBGL_ARGS, ...SOFTWARE_COMPOSITING_ARGS] });
  // Contexts are reused between tests, cleaned (tests/e2e/pool.mjs); --fresh gives each test a new one.
  const pool = args.includes('--fresh') ? null : contextPool(browser);
  // distDir: the built site (null with --dev), for tests that serve it themselves.
  const shared = { browser: pool?.browser ?? browser, baseUrl: server.url, root, artifacts, distDir: server.outDir ?? null };
  const queue = tests.filter((t) => !grep || t.name.includes(grep));
  const times = [];
  let passed = 0;
  let failed = 0;
  let running = 0;
  let aloneRunning = false;
  const report = (t, r) => {
    times.push([r.seconds, t.name]);
    if (r.ok) {
      passed++;
      print(`  ✓ ${t.name} (${r.seconds.toFixed(1)} s)`);
    } else {
      failed++;
      print(`  ✗ ${t.name} (${r.seconds.toFixed(1)} s)\n      ${String(r.error?.stack ?? r.error).split('\n').slice(0, 6).join('\n      ')}`);
    }
    for (const l of r.lines) print(l);
  };
  // `jobs` workers take the next test in order; a test marked alone waits until the others are
  // done and holds the rest back until it is.
  let cpu = null;
  const worker = async () => {
    for (;;) {
      while (aloneRunning || (queue[0]?.alone && running > 0)) await new Promise((ok) => setTimeout(ok, 50));
      const t = queue.shift();
      if (!t) return;
      running++;
      if (t.alone) aloneRunning = true;
      try {
        report(t, await runOne(t, shared));
      } finally {
        running--;
        if (t.alone) aloneRunning = false;
      }
    }
  };
  try {
    await Promise.all(Array.from({ length: jobs }, worker));
  } finally {
    cpu = treeCpuSeconds();
    await pool?.close().catch(() => {});
    await browser.close().catch(() => {});
    await server.close().catch(() => {});
  }
  const slowest = times.sort((a, b) => b[0] - a[0]).slice(0, 10);
  if (slowest.length > 1) print(`\nslowest (of ${times.length}, ${jobs} at a time, ${((Date.now() - started) / 1000).toFixed(1)} s in all):\n${slowest.map(([s, n]) => `  ${s.toFixed(1).padStart(6)} s  ${n}`).join('\n')}`);
  if (cpu !== null) print(`cpu: ${cpu.toFixed(1)} s (this process and Chromium's, user + system, build and server included), ${((Date.now() - started) / 1000).toFixed(1)} s wall`);
  if (pool) print(`contexts: ${pool.stats().made} made, ${pool.stats().reused} reused`);
  print(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((err) => {
  console.error(err);
  console.log('0 passed, 1 failed');
  process.exit(1);
});
