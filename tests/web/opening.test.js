// openCapture from Blobs and http(s) URLs, in the calling thread (Node has no Web Worker; the
// Worker path runs in tests/web/browser.test.js and, as worker.js, in transfer.test.js): real
// fetch() against a local server, the URL rules, HTTP and network failures, the size limit and
// progress.
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { CaptureError, openCapture, parseCapture } from '../../web/lib/index.js';
import { dataDir, digest, failure, readBytes } from './helpers.js';
import { closedPort, serve, serveChunked, serveClaim, serveForever, serveGzip, startServer } from './server.js';

const sample = readBytes(join(dataDir, 'samples/qtm-3d-2016-dynamic.tsv'));
const sampleText = new TextDecoder().decode(sample);
// The key block and column header of the sample, then the same 64 rows again and again.
const head = sampleText.slice(0, sampleText.indexOf('\n', sampleText.indexOf('\nFrame\t') + 1) + 1);
const rows = `1\t0.00000${'\t1.000'.repeat(159)}\n`.repeat(64);

let server;
beforeAll(async () => {
  server = await startServer({
    '/sample.tsv': serve(sample),
    '/chunked.tsv': serveChunked(sample, 4321),
    '/gzip.tsv': serveGzip(sample),
    '/error.tsv': (req, res) => {
      res.writeHead(500, 'Internal Server Error');
      res.end('oops');
    },
    '/forever.tsv': serveForever(head, rows, 1),
    '/claims-2gb.tsv': serveClaim(2_000_000_000),
  });
});
afterAll(() => server.close());

describe('openCapture(url)', () => {
  it('streams an http URL to the same capture as parseCapture', async () => {
    const want = digest(await parseCapture(sample));
    expect(digest(await openCapture(server.url('/sample.tsv')))).toEqual(want);
    expect(digest(await openCapture(new URL(server.url('/chunked.tsv'))))).toEqual(want);
    expect(digest(await openCapture(server.url('/gzip.tsv')))).toEqual(want);
  });

  it('reports progress with the size when the server gives it, null when it cannot', async () => {
    const seen = [];
    await openCapture(server.url('/sample.tsv'), { onProgress: (p) => seen.push(p) });
    expect(seen[0]).toEqual({ bytesDone: 0, bytesTotal: sample.length });
    expect(seen.at(-1)).toEqual({ bytesDone: sample.length, bytesTotal: sample.length });
    for (let i = 1; i < seen.length; i++) expect(seen[i].bytesDone).toBeGreaterThanOrEqual(seen[i - 1].bytesDone);

    const chunked = [];
    await openCapture(server.url('/chunked.tsv'), { onProgress: (p) => chunked.push(p) });
    expect(chunked.at(-1)).toEqual({ bytesDone: sample.length, bytesTotal: null });
    const gz = [];
    await openCapture(server.url('/gzip.tsv'), { onProgress: (p) => gz.push(p) });
    expect(gz.at(-1)).toEqual({ bytesDone: sample.length, bytesTotal: null }); // the length was compressed
  });

  it('rejects what is not http(s) with BAD_URL, before any request', async () => {
    for (const url of ['javascript:alert(1)', 'data:text/plain,Frame%09Time', 'file:///etc/passwd',
      'ftp://example.com/a.tsv', 'blob:http://x/1', 'not a url', '/relative/without/a/page']) {
      const e = await failure(openCapture(url));
      expect(e, url).toBeInstanceOf(CaptureError);
      expect(e.code, url).toBe('BAD_URL');
      expect(e.message).toMatch(/\.$/);
    }
  });

  it('rejects a non-OK status with HTTP and the status in the message', async () => {
    const e404 = await failure(openCapture(server.url('/missing.tsv')));
    expect(e404).toBeInstanceOf(CaptureError);
    expect(e404.code).toBe('HTTP');
    expect(e404.status).toBe(404);
    expect(e404.message).toContain('404');
    const e500 = await failure(openCapture(server.url('/error.tsv')));
    expect(e500.code).toBe('HTTP');
    expect(e500.message).toContain('HTTP 500 Internal Server Error');
  });

  it('rejects a failed connection with NETWORK, naming CORS as a possible cause', async () => {
    const port = await closedPort();
    const e = await failure(openCapture(`http://127.0.0.1:${port}/a.tsv`));
    expect(e).toBeInstanceOf(CaptureError);
    expect(e.code).toBe('NETWORK');
    expect(e.message).toContain(`127.0.0.1:${port}`);
    expect(e.message).toContain('cross-origin requests (CORS)');
  });

  it('rejects a failed connection while the device is offline with OFFLINE, not naming CORS', async () => {
    const port = await closedPort();
    vi.stubGlobal('navigator', { onLine: false });
    try {
      const e = await failure(openCapture(`http://127.0.0.1:${port}/a.tsv`));
      expect(e).toBeInstanceOf(CaptureError);
      expect(e.code).toBe('OFFLINE');
      expect(e.message).toBe(`Could not fetch http://127.0.0.1:${port}/a.tsv: this device is offline.`);
    } finally {
      vi.unstubAllGlobals();
    }
  });

  it('stops an endless response at maxBytes with TOO_LARGE and closes the connection', async () => {
    const e = await failure(openCapture(server.url('/forever.tsv'), { maxBytes: 2_000_000 }));
    expect(e).toBeInstanceOf(CaptureError);
    expect(e.code).toBe('TOO_LARGE');
    expect(e.message).toContain('2 MB');
    await expect.poll(() => server.closed.includes('/forever.tsv')).toBe(true);
  });

  it('refuses a response whose Content-Length is over maxBytes before reading it', async () => {
    const e = await failure(openCapture(server.url('/claims-2gb.tsv')));
    expect(e.code).toBe('TOO_LARGE');
    expect(e.message).toBe(
      `The response from ${new URL(server.url('/')).host} is 2 GB, over the limit of 1.5 GB (maxBytes).`,
    );
  });
});

describe('openCapture(blob)', () => {
  it('refuses a File over maxBytes before reading it, naming both sizes', async () => {
    const file = new File([sample], 'walk.tsv');
    const e = await failure(openCapture(file, { maxBytes: 100_000 }));
    expect(e).toBeInstanceOf(CaptureError);
    expect(e.code).toBe('TOO_LARGE');
    expect(e.message).toBe('The file is 304 kB, over the limit of 100 kB (maxBytes).');
    expect(digest(await openCapture(file, { maxBytes: sample.length }))).toEqual(digest(await parseCapture(sample)));
  });

  it('reports progress from 0 to the size', async () => {
    const seen = [];
    await openCapture(new Blob([sample]), { onProgress: (p) => seen.push(p) });
    expect(seen[0]).toEqual({ bytesDone: 0, bytesTotal: sample.length });
    expect(seen.at(-1)).toEqual({ bytesDone: sample.length, bytesTotal: sample.length });
  });

  it('rejects a parse error as a CaptureError with line, column and offset', async () => {
    const text = 'NO_OF_FRAMES\t2\nFrame\tTime\tA X\tA Y\tA Z\n1\t0\t1\t2\t3\n2\t0.01\t1\t2\tx3\n';
    const e = await failure(openCapture(new Blob([text])));
    expect(e).toBeInstanceOf(CaptureError);
    expect(e).toMatchObject({ name: 'CaptureError', code: 'BAD_NUMBER', line: 4, column: 5, offset: text.indexOf('x3') });
    expect(e.message).toContain("'x3'");
    expect(e.stack).toBeTypeOf('string');
  });

  it('rejects what it cannot open with a TypeError', async () => {
    await expect(openCapture(42)).rejects.toThrow(TypeError);
    await expect(openCapture(null)).rejects.toThrow(TypeError);
    await expect(parseCapture('Frame\tTime')).rejects.toThrow(TypeError);
  });
});
