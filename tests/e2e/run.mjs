#!/usr/bin/env node
// The real-browser tests: builds the viewer (vite build into a temporary folder), serves it with
// vite preview on a free port, drives Debian's Chromium through playwright-core, and stops it
// all again. Exits non-zero when a test fails; the last line is "N passed, N failed".
//
//   node tests/e2e/run.mjs            build + preview (what CI runs)
//   node tests/e2e/run.mjs --dev      the vite dev server instead (faster while editing)
//   node tests/e2e/run.mjs -g plots   only tests whose name contains "plots"
//
// No mocks: the page runs the real web/lib API and the real wasm parser.
import { mkdirSync, mkdtempSync, rmSync, existsSync } from 'node:fs';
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
import { SOFTWARE_WEBGL_ARGS, launchChromium } from '../../scripts/chromium.mjs';

const tests = [...viewerTests, ...shareTests, ...exportTests, ...hostingTests, ...safetyTests, ...fallbackTests, ...derivedTests, ...measurementTests, ...skeletonTests, ...honestTests, ...presentTests, ...sceneTests, ...framesTests, ...plotsTests, ...compareTests];

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const configFile = join(root, 'vite.config.js');
const artifacts = join(root, 'tests/artifacts');
const args = process.argv.slice(2);
const dev = args.includes('--dev');
const grep = args.includes('-g') ? args[args.indexOf('-g') + 1] : null;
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
  const outDir = mkdtempSync(join(tmpdir(), 'sixdof-e2e-'));
  const t0 = Date.now();
  await build({ configFile, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  console.log(`built in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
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
      rmSync(outDir, { recursive: true, force: true });
    },
  };
}

async function main() {
  if (!existsSync(join(root, 'web/lib/wasm/sixdof.wasm'))) {
    console.error('web/lib/wasm/sixdof.wasm is missing: build the parser first (npm run build).');
    console.log('0 passed, 1 failed');
    process.exit(1);
  }
  mkdirSync(artifacts, { recursive: true });
  const server = await startServer();
  const browser = await launchChromium({ args: SOFTWARE_WEBGL_ARGS });
  // distDir: the built site (null with --dev), for tests that serve it themselves.
  const ctx = { browser, baseUrl: server.url, root, artifacts, distDir: server.outDir ?? null };
  let passed = 0;
  let failed = 0;
  try {
    for (const t of tests) {
      if (grep && !t.name.includes(grep)) continue;
      const t0 = Date.now();
      try {
        await withTimeout(t.fn(ctx), t.timeout ?? TEST_TIMEOUT_MS, t.name); // a test may ask for more
        passed++;
        console.log(`  ✓ ${t.name} (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
      } catch (err) {
        failed++;
        console.log(`  ✗ ${t.name}\n      ${String(err?.stack ?? err).split('\n').slice(0, 6).join('\n      ')}`);
      } finally {
        await ctx.cleanup?.();
        ctx.cleanup = null;
      }
    }
  } finally {
    await browser.close().catch(() => {});
    await server.close().catch(() => {});
  }
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((err) => {
  console.error(err);
  console.log('0 passed, 1 failed');
  process.exit(1);
});
