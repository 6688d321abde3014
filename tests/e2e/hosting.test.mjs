// Offline (the service worker) and hosting: the built dist/ under a sub-path of a plain static
// server (no vite), the demo and a ?url= capture from the same server.
import assert from 'node:assert/strict';
import { cpSync, createReadStream, existsSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { createServer } from 'node:http';
import { extname, join, normalize } from 'node:path';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const waitState = (page, s, timeout = 30_000) => page.waitForFunction((x) => document.body.dataset.state === x, s, { timeout });
const TYPES = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.svg': 'image/svg+xml', '.png': 'image/png', '.webmanifest': 'application/manifest+json', '.tsv': 'text/tab-separated-values' };

// A plain static server: PREFIX/ maps to dist, /data/ to tests/data/samples; nothing else.
function staticServer(dist, samples, prefix) {
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    let file = null;
    if (path.startsWith(prefix)) file = join(dist, normalize(path.slice(prefix.length) || '/').replace(/^(\.\.[/\\])+/, ''));
    else if (path.startsWith('/data/')) file = join(samples, normalize(path.slice(6)).replace(/^(\.\.[/\\])+/, ''));
    if (file && existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!file || !existsSync(file)) {
      res.writeHead(404, { 'content-type': 'text/plain' });
      return res.end('not found');
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
    createReadStream(file).pipe(res);
  });
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => ok({ server, url: `http://127.0.0.1:${server.address().port}` })));
}

test('offline: after one visit the viewer opens with the demo with the network off', async (ctx) => {
  if (!ctx.distDir) return console.log('      skipped: needs the built site (not --dev)');
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, serviceWorkers: 'allow' });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  await page.goto(ctx.baseUrl);
  await waitState(page, 'ready');
  const cached = await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    for (let i = 0; i < 100; i++) {
      const keys = (await caches.keys()).filter((k) => k.startsWith('sixdof-'));
      if (keys.length) {
        const urls = (await (await caches.open(keys[0])).keys()).map((r) => new URL(r.url).pathname);
        if (urls.some((u) => u.endsWith('.wasm')) && urls.some((u) => u.endsWith('gimbal-aircraft_6D.tsv'))) return { keys, urls };
      }
      await new Promise((ok) => setTimeout(ok, 100));
    }
    return null;
  });
  assert.ok(cached, 'the caches were not filled');
  assert.equal(cached.keys.length, 1);
  assert.ok(cached.urls.includes('/') && cached.urls.some((u) => /\/assets\/index-.*\.js$/.test(u)) && cached.urls.includes('/manifest.webmanifest'), cached.urls.join(' '));
  await context.setOffline(true);
  await page.reload();
  await waitState(page, 'ready');
  const s = await page.evaluate(() => window.viewer.summary());
  assert.equal(s.kind, '6D');
  assert.equal(s.items.length, 2);
  assert.ok(await page.evaluate(() => !!navigator.serviceWorker.controller), 'the page is not controlled by the worker');
  // The manifest is linked and parses.
  const manifest = await page.evaluate(async () => (await fetch(document.querySelector('link[rel=manifest]').href)).json());
  assert.equal(manifest.display, 'standalone');
  assert.deepEqual(manifest.icons.filter((i) => i.type === 'image/png').map((i) => i.sizes), ['192x192', '512x512', '512x512']);
  await context.setOffline(false);
});

test('hosting: dist/ under /sixdof-viewer/ of a plain static server opens the demo and a ?url= file', async (ctx) => {
  if (!ctx.distDir) return console.log('      skipped: needs the built site (not --dev)');
  const { server, url } = await staticServer(ctx.distDir, join(ctx.root, 'tests/data/samples'), '/sixdof-viewer/');
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, serviceWorkers: 'block' });
  ctx.cleanup = async () => {
    await context.close();
    await new Promise((ok) => server.close(ok));
  };
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  await page.goto(`${url}/sixdof-viewer/`);
  await waitState(page, 'ready');
  assert.equal((await page.evaluate(() => window.viewer.summary())).kind, '6D');
  // The built page carries the Content-Security-Policy, and wasm, Worker and plots work under it.
  assert.match(await page.evaluate(() => document.querySelector('meta[http-equiv=Content-Security-Policy]')?.content ?? ''), /script-src 'self' 'wasm-unsafe-eval'/);
  assert.ok((await page.evaluate(() => document.querySelectorAll('.plot-card canvas').length)) > 0, 'no plots');
  await page.goto(`${url}/sixdof-viewer/?url=${encodeURIComponent(`${url}/data/qtm-3d-2016-dynamic.tsv`)}`);
  await waitState(page, 'ready');
  const s = await page.evaluate(() => window.viewer.summary());
  assert.equal(s.kind, '3D');
  assert.match(await page.textContent('#file-name'), /qtm-3d-2016-dynamic\.tsv/);
  // A 404 says so.
  await page.goto(`${url}/sixdof-viewer/?url=${encodeURIComponent(`${url}/data/nope.tsv`)}`);
  await waitState(page, 'error');
  assert.match(await page.textContent('#notice'), /HTTP 404/);
  assert.deepEqual(problems.filter((p) => !/404|Failed to load resource/.test(p)), []);
});

test('offline: a new deploy replaces the cached viewer on the next visits and its old cache goes', async (ctx) => {
  if (!ctx.distDir) return console.log('      skipped: needs the built site (not --dev)');
  // A copy of dist/ that this test redeploys: a changed page and, as every real deploy, a
  // service worker with a new VERSION (vite.config.js hashes the built files into it).
  const site = mkdtempSync(join(tmpdir(), 'sixdof-deploy-'));
  cpSync(ctx.distDir, site, { recursive: true });
  const { server, url } = await staticServer(site, join(ctx.root, 'tests/data/samples'), '/v/');
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 }, serviceWorkers: 'allow' });
  ctx.cleanup = async () => {
    await context.close();
    await new Promise((ok) => server.close(ok));
    rmSync(site, { recursive: true, force: true });
  };
  const page = await context.newPage();
  const cacheKeys = () => page.evaluate(async () => (await caches.keys()).filter((k) => k.startsWith('sixdof-')));
  await page.goto(`${url}/v/`);
  await waitState(page, 'ready');
  await page.evaluate(() => navigator.serviceWorker.ready);
  await page.waitForFunction(async () => !!navigator.serviceWorker.controller || (await caches.keys()).length > 0);
  const [oldKey] = await cacheKeys();
  assert.ok(oldKey, 'no cache after the first visit');

  const swFile = join(site, 'sw.js');
  const sw = readFileSync(swFile, 'utf8');
  const version = /const VERSION = '([^']+)'/.exec(sw)?.[1];
  assert.ok(version, 'dist/sw.js has no VERSION');
  writeFileSync(swFile, sw.replace(`'${version}'`, `'${version}-next'`));
  const indexFile = join(site, 'index.html');
  writeFileSync(indexFile, readFileSync(indexFile, 'utf8').replace('</head>', '<meta name="deploy" content="next" /></head>'));

  // The visit that finds the new worker may still be served the old page; within two visits
  // the page is the new one, served from the new cache, and only that cache is left.
  let deployed = false;
  for (let visit = 0; visit < 4 && !deployed; visit++) {
    await page.goto(`${url}/v/`);
    await waitState(page, 'ready');
    deployed = await page.evaluate(() => document.querySelector('meta[name=deploy]')?.content === 'next');
    if (!deployed) await page.evaluate(() => navigator.serviceWorker.getRegistration().then((r) => r.update()).then(() => new Promise((ok) => setTimeout(ok, 500))));
  }
  assert.ok(deployed, 'four visits after a deploy still show the old page');
  await page.waitForFunction((k) => caches.keys().then((keys) => !keys.includes(k)), oldKey, { timeout: 10_000 });
  assert.deepEqual(await cacheKeys(), [`sixdof-${version}-next`]);
  // And the new page is what opens offline.
  await context.setOffline(true);
  await page.reload();
  await waitState(page, 'ready');
  assert.equal(await page.evaluate(() => document.querySelector('meta[name=deploy]')?.content), 'next');
  assert.equal((await page.evaluate(() => window.viewer.summary())).kind, '6D');
  await context.setOffline(false);
});
