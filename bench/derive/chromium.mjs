#!/usr/bin/env node
// The derive benchmark in headless Chromium (bench/derive/core.js in a page that imports
// web/lib/index.js as it is, served from the repo): node bench/derive/chromium.mjs [--frames N]
// [--bodies B] [--runs R]. Prints medians, of wall time and of the renderer's CPU time (from /proc);
// never passes or fails.
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium } from '../../scripts/chromium.mjs';
import { markFlag, sampleProcs } from '../playback/procs.mjs';

const root = fileURLToPath(new URL('../../', import.meta.url));
function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
}
const types = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm', '.html': 'text/html' };
const page = `<!doctype html><meta charset="utf-8"><title>derive bench</title><script type="module">
import { deriveSeries } from '/web/lib/index.js';
import { runDeriveBench, synthCapture } from '/bench/derive/core.js';
window.bench = async (frames, bodies, runs) =>
  runDeriveBench(deriveSeries, synthCapture(frames, bodies), runs, () => performance.now(), window.rendererCpu);
window.ready = true;
</script>`;

const server = createServer((req, res) => {
  const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname));
  if (path === '/') {
    res.writeHead(200, { 'Content-Type': 'text/html' }).end(page);
    return;
  }
  const file = join(root, path);
  if (!file.startsWith(root) || !existsSync(file) || !statSync(file).isFile() || !/^\/(web\/lib|bench\/derive)\//.test(path)) {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { 'Content-Type': types[extname(file)] || 'application/octet-stream' });
  createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const mark = markFlag();
const browser = await launchChromium({ args: ['--headless=new', '--js-flags=--max-old-space-size=8192 --expose-gc', mark] });
try {
  const tab = await browser.newPage();
  // The renderer's CPU time (ms, 10 ms ticks; null off Linux), for the page to time each side by.
  await tab.exposeFunction('rendererCpu', () => sampleProcs(mark)?.renderer?.cpu ?? NaN);
  tab.on('pageerror', (e) => console.error('page error:', e.message));
  await tab.goto(`http://127.0.0.1:${server.address().port}/`);
  await tab.waitForFunction(() => window.ready === true);
  const version = browser.version();
  const r = await tab.evaluate(([f, b, n]) => window.bench(f, b, n), [option('frames', 1_000_000), option('bodies', 10), option('runs', 5)]);
  const { formatDeriveResult } = await import('./core.js');
  console.log(formatDeriveResult(`Chromium ${version}`, r));
} finally {
  await browser.close();
  server.close();
}
