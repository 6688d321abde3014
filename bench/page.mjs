// A benchmark page in headless Chromium: serves `html` at / and the repo's files under the
// folders `allowed` names (web/lib and the benchmark's own), opens it, and gives `run` the tab
// (with window.rendererCpu(): the renderer's CPU ms from /proc, NaN off Linux) and the
// browser's version. Used by bench/derive/chromium.mjs and bench/events/chromium.mjs.
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium } from '../scripts/chromium.mjs';
import { markFlag, sampleProcs } from './playback/procs.mjs';

const root = fileURLToPath(new URL('../', import.meta.url));
const types = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm', '.html': 'text/html' };

export async function inChromiumPage(html, allowed, run) {
  const pattern = new RegExp(`^/(${allowed.map((a) => a.replace(/[/.]/g, '\\$&')).join('|')})/`);
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname));
    if (path === '/') {
      res.writeHead(200, { 'Content-Type': 'text/html' }).end(html);
      return;
    }
    const file = join(root, path);
    if (!file.startsWith(root) || !existsSync(file) || !statSync(file).isFile() || !pattern.test(path)) {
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
    await tab.exposeFunction('rendererCpu', () => sampleProcs(mark)?.renderer?.cpu ?? NaN);
    tab.on('pageerror', (e) => console.error('page error:', e.message));
    await tab.goto(`http://127.0.0.1:${server.address().port}/`);
    await tab.waitForFunction(() => window.ready === true);
    return await run(tab, browser.version());
  } finally {
    await browser.close();
    server.close();
  }
}
