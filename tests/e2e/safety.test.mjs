// Page safety: the malformed corpus through the real page (the CLI's sentences, the open capture
// kept), the size limit, URLs that are not http(s) or that the host refuses, and markup in
// event names and metadata values shown as text.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { join } from 'node:path';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const MALFORMED = ['garbage-token.tsv', 'decimal-comma.tsv', 'binary.bin', 'utf16le.tsv', 'empty.tsv', 'header-only.tsv'];
const waitState = (page, s, timeout = 30_000) => page.waitForFunction((x) => document.body.dataset.state === x, s, { timeout });
const notice = (page) => page.evaluate(() => (document.querySelector('#notice').hidden ? '' : document.querySelector('#notice').textContent.replace(/\s+/g, ' ').trim()));

async function open(ctx, query = '', wait = 'ready') {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 } });
  ctx.cleanup = () => context.close();
  const page = await context.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(e.message));
  page.on('console', (m) => m.type() === 'error' && m.text().includes('listener failed') && page.problems.push(`console: ${m.text()}`)); // a failure the page's hub caught
  await page.goto(ctx.baseUrl + query);
  await waitState(page, wait);
  return page;
}

// The sentence `sixdof inspect FILE` prints on stderr, without its "FILE: " prefix.
function cliSentence(ctx, file) {
  try {
    execFileSync(join(ctx.root, 'build/native/sixdof'), ['inspect', file], { encoding: 'utf8', stdio: ['ignore', 'ignore', 'pipe'] });
  } catch (e) {
    return e.stderr.trim().slice(file.length + 2);
  }
  throw new Error(`${file} opened in the CLI`);
}

// Opens through the page's file input and waits for the open to end in `expected`.
async function openFile(page, files, expected) {
  await page.evaluate(() => {
    window.__end = null;
    let loading = false;
    new MutationObserver((_, obs) => {
      const s = document.body.dataset.state;
      if (s === 'loading') loading = true;
      else if (loading) (window.__end = s), obs.disconnect();
    }).observe(document.body, { attributes: true, attributeFilter: ['data-state'] });
  });
  await page.setInputFiles('#file-input', files);
  await page.waitForFunction(() => window.__end !== null);
  assert.equal(await page.evaluate(() => window.__end), expected, await notice(page));
}

test('safety: the malformed corpus shows the CLI sentence and keeps the open capture', async (ctx) => {
  const page = await open(ctx);
  await page.evaluate(() => window.viewer.seek(4));
  const before = await page.evaluate(() => window.viewer.summary());
  for (const name of MALFORMED) {
    const file = join(ctx.root, 'tests/data/malformed', name);
    const sentence = cliSentence(ctx, file);
    await openFile(page, file, 'error');
    const text = await notice(page);
    assert.ok(text.includes(name), `${name}: the notice does not name the file: ${text}`);
    assert.ok(text.includes(sentence), `${name}: expected “${sentence}”, the page says “${text}”`);
    assert.deepEqual(await page.evaluate(() => window.viewer.summary()), before, `${name}: the open capture was replaced`);
    assert.equal((await page.evaluate(() => window.viewer.state())).time, 4);
  }
  assert.deepEqual(page.problems, []);
});

test('safety: a file over the size limit is refused with its size and the limit', async (ctx) => {
  // ?maxBytes=1000 lowers the limit for everything, the demo too.
  const page = await open(ctx, '?maxBytes=1000', 'error');
  // The demo comes by fetch (its size may be unknown until read): refused while reading.
  assert.match(await notice(page), /gimbal-aircraft_6D\.tsv.* is over the limit of 1 kB \(maxBytes\)/);
  const fmt = (n) => (n >= 1e6 ? `${Number((n / 1e6).toPrecision(3))} MB` : `${Number((n / 1e3).toPrecision(3))} kB`);
  const file = join(ctx.root, 'tests/data/samples/qtm-3d-2016-dynamic.tsv');
  await openFile(page, file, 'error');
  const text = await notice(page);
  assert.match(text, /qtm-3d-2016-dynamic\.tsv/);
  assert.match(text, new RegExp(`The file is ${fmt(statSync(file).size).replace('.', '\\.')}, over the limit of 1 kB \\(maxBytes\\)\\.`));
  assert.equal(await page.evaluate(() => window.viewer.summary()), null);
  assert.deepEqual(page.problems, []);
});

test('safety: ?url= that is not http(s), a 404 and a host without CORS say what happened and what to do', async (ctx) => {
  let page = await open(ctx, `?url=${encodeURIComponent('ftp://example.org/walk.tsv')}`, 'error');
  assert.match(await notice(page), /Only http and https URLs can be opened, not 'ftp:'/);
  await ctx.cleanup();
  page = await open(ctx, `?url=${encodeURIComponent('javascript:window.__xss=1')}`, 'error');
  assert.match(await notice(page), /Only http and https URLs can be opened, not 'javascript:'/);
  assert.equal(await page.evaluate(() => window.__xss), undefined);
  await ctx.cleanup();
  page = await open(ctx, '?url=./nope.tsv', 'error');
  assert.match(await notice(page), /answered HTTP 404.*There is no file at that address: check the link\./);
  // Not a blank page: the demo opens behind the message, which stays, and so does the link.
  await page.waitForFunction(() => window.viewer.summary()?.kind === '6D');
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'error');
  assert.match(await notice(page), /answered HTTP 404/);
  assert.match(page.url(), /\?url=\.\/nope\.tsv/);
  await ctx.cleanup();
  // Another origin that sends no Access-Control-Allow-Origin.
  const body = readFileSync(join(ctx.root, 'tests/data/samples/qtm-3d-2016-dynamic.tsv'));
  const server = createServer((req, res) => res.writeHead(200, { 'content-type': 'text/plain' }).end(body));
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  try {
    const other = `http://localhost:${server.address().port}/walk.tsv`;
    page = await open(ctx, `?url=${encodeURIComponent(other)}`, 'error');
    assert.match(await notice(page), /Could not fetch .*walk\.tsv.*CORS.*ask its owner to send Access-Control-Allow-Origin, or download the file and drop it here\./);
    await page.screenshot({ path: join(ctx.artifacts, 'cors-error-1280x720.png') });
  } finally {
    server.close();
  }
});

test('safety: markup in event names and metadata values shows literally and runs nothing', async (ctx) => {
  const page = await open(ctx);
  const evil = '<img src=x onerror="window.__xss=1">';
  const lines = readFileSync(join(ctx.root, 'public/demo/gimbal-aircraft_6D.tsv'), 'latin1').split('\r\n').slice(0, 312);
  lines[6] = `DESCRIPTION\t${evil}`;
  lines.splice(11, 0, `EVENT\t${evil}\t100\t0.33`);
  const text = lines.join('\r\n') + '\r\n';
  await openFile(page, { name: 'xss_6D.tsv', mimeType: 'text/plain', buffer: Buffer.from(text, 'latin1') }, 'ready');
  await page.click('#tab-info');
  const info = await page.locator('#panel-info').textContent();
  assert.ok(info.split(evil).length - 1 >= 2, `the event name and the description are not both shown literally: ${info.slice(0, 400)}`);
  assert.match(await page.getAttribute('.timeline-event', 'title'), /<img src=x onerror/);
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => window.__xss), undefined, 'markup from the file ran');
  assert.equal(await page.locator('img[src="x"]').count(), 0);
  assert.deepEqual(page.problems, []);
});
