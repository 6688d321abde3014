// The JS API in a real browser (Debian's Chromium, headless, through playwright-core), served by
// the Vite dev server: the wasm asset and the module Worker load as Vite serves them, openCapture
// parses in the Worker and transfers the arrays, errors keep their class and fields, cancelling
// terminates the Worker, and a cross-origin URL without CORS fails as NETWORK.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openTestPage } from './browser-page.js';
import { cliInspect, dataDir } from './helpers.js';
import { serve, startServer } from './server.js';

const samplePath = join(dataDir, 'samples/synthetic-6d-two-bodies.tsv');

let testPage;
let browser;
let page;
let otherOrigin;
let base;

beforeAll(async () => {
  testPage = await openTestPage();
  ({ base, browser, page } = testPage);
  otherOrigin = await startServer({ '/sample.tsv': serve(readFileSync(samplePath)) }); // no CORS headers
}, 120_000);

afterAll(async () => {
  await testPage?.close();
  await otherOrigin?.close();
});

describe('in Chromium', () => {
  it('openCapture(File) parses in a module Worker and transfers the arrays', async () => {
    const text = readFileSync(samplePath, 'latin1');
    const result = await page.evaluate(async (text) => {
      const { openCapture, parseCapture } = window.sixdof;
      const file = new File([text], 'two-bodies.tsv');
      const progress = [];
      const before = window.workers.length;
      const c = await openCapture(file, { onProgress: (p) => progress.push(p) });
      const here = await parseCapture(await file.arrayBuffer());
      const b = c.bodies[0];
      const same = (x, y) => x.length === y.length && x.every((v, i) => Object.is(v, y[i]));
      return {
        workersStarted: window.workers.length - before,
        keptIdle: !window.workers.at(-1).terminated,
        kind: c.kind,
        frames: c.frame.length,
        names: c.bodies.map((x) => x.name),
        types: [c.frame, c.time, b.x, b.rotation, b.tracked].map((a) => a.constructor.name),
        ownBuffers: [c.frame, b.x, b.rotation].every((a) => a.byteOffset === 0 && a.buffer.byteLength >= a.byteLength &&
          a.buffer.byteLength <= Math.ceil(a.byteLength * 1.04) + 16 * 9 * 8),
        x5: b.x[5],
        rot: Array.from(b.rotation.subarray(9, 18)),
        sameAsMainThread: same(b.x, here.bodies[0].x) && same(c.bodies[1].rotation, here.bodies[1].rotation) && same(c.time, here.time),
        lastProgress: progress.at(-1),
        size: file.size,
      };
    }, text);
    expect(result.workersStarted).toBeLessThanOrEqual(1);
    expect(result.keptIdle).toBe(true); // a small heap: kept for the next call
    expect(result.kind).toBe('6D');
    expect(result.frames).toBe(3000);
    expect(result.names).toEqual(['rig0-gimbal 0', 'rig1-aircraft 1']);
    expect(result.types).toEqual(['Int32Array', 'Float64Array', 'Float64Array', 'Float64Array', 'Uint8Array']);
    expect(result.ownBuffers).toBe(true);
    expect(result.x5).toBe(parseFloat(text.split(/\r?\n/)[12 + 5].split('\t')[2]));
    expect(result.rot).toEqual(text.split(/\r?\n/)[13].split('\t').slice(9, 18).map(parseFloat));
    expect(result.sameAsMainThread).toBe(true);
    expect(result.lastProgress).toEqual({ bytesDone: result.size, bytesTotal: result.size });
    // And the same summary as the native CLI.
    expect(cliInspect(samplePath).summary.frames).toBe(result.frames);
  });

  it('a large File (many blocks of rows) gives the same arrays in the Worker as in the page thread', async () => {
    const r = await page.evaluate(async () => {
      const { openCapture, parseCapture } = window.sixdof;
      // About 40 MB, made in the page: 3 bodies, every value different, body 2 untracked in
      // every 7th frame.
      const names = ['A', 'B', 'C'];
      const fields = ['X', 'Y', 'Z', 'Roll', 'Pitch', 'Yaw', 'Residual', ...Array.from({ length: 9 }, (_, k) => `Rot[${k}]`)];
      const header = ['Frame', 'Time', ...names.flatMap((n) => fields.map((f, k) => (k ? f : `${n} X`)).concat(''))];
      const lines = [`NO_OF_FRAMES\t0\nFREQUENCY\t100\nBODY_NAMES\t${names.join('\t')}\n${header.join('\t')}\n`];
      const frames = 90_000;
      for (let f = 1; f <= frames; f++) {
        const row = [f, ((f - 1) / 100).toFixed(3)];
        for (let b = 0; b < 3; b++) {
          for (let k = 0; k < 16; k++) row.push(b === 2 && f % 7 === 0 ? '' : ((f * 7 + k * 131 + b * 17) % 100003 / 97).toFixed(3));
          row.push('');
        }
        lines.push(row.join('\t') + '\n');
      }
      const file = new File(lines, 'big.tsv');
      const c = await openCapture(file);
      const here = await parseCapture(await file.arrayBuffer());
      const same = (x, y) => x.length === y.length && x.every((v, i) => Object.is(v, y[i]));
      const pairs = [[c.frame, here.frame], [c.time, here.time]];
      c.bodies.forEach((b, i) => {
        const h = here.bodies[i];
        pairs.push([b.x, h.x], [b.y, h.y], [b.z, h.z], [b.residual, h.residual], [b.rotation, h.rotation], [b.tracked, h.tracked]);
        b.angles.values.forEach((a, k) => pairs.push([a, h.angles.values[k]]));
      });
      return { size: file.size, frames: c.frame.length, same: pairs.every(([x, y]) => same(x, y)),
        untracked: c.bodies[2].tracked.filter((t) => !t).length,
        x: c.bodies[1].x[frames - 1], expectedX: Number(((frames * 7 + 17) % 100003 / 97).toFixed(3)) };
    });
    expect(r.size).toBeGreaterThan(30e6);
    expect(r.frames).toBe(90_000);
    expect(r.same).toBe(true);
    expect(r.untracked).toBe(Math.floor(90_000 / 7));
    expect(r.x).toBe(r.expectedX);
  });

  it('a browser without wasm SIMD gets the scalar build, in the page and in the Worker, with the same arrays', async () => {
    const old = await browser.newPage();
    try {
      // A browser before wasm SIMD (Safari before 16.4), as far as our feature test can tell.
      await old.addInitScript(() => {
        WebAssembly.validate = () => false;
      });
      const wasmRequests = [];
      old.on('request', (r) => r.url().endsWith('.wasm') && wasmRequests.push(new URL(r.url()).pathname));
      await old.goto(`${base}tests/web/browser/index.html`);
      await old.waitForSelector('body[data-state="ready"]', { state: 'attached' });
      const text = readFileSync(samplePath, 'latin1');
      const fingerprint = async (p) => p.evaluate(async (text) => {
        const c = await window.sixdof.openCapture(new File([text], 'two-bodies.tsv'));
        const here = await window.sixdof.parseCapture(new TextEncoder().encode(text));
        const sum = (cap) => [cap.frame, cap.time, ...cap.bodies.flatMap((b) => [b.x, b.rotation, b.tracked, ...b.angles.values])]
          .map((a) => Array.from(a).join(',')).join(';');
        return { worker: sum(c), page: sum(here), frames: c.frame.length };
      }, text);
      const scalar = await fingerprint(old);
      const simd = await fingerprint(page);
      expect(wasmRequests.some((u) => u.endsWith('/sixdof-scalar.wasm'))).toBe(true);
      expect(wasmRequests.some((u) => u.endsWith('/sixdof.wasm'))).toBe(false);
      expect(scalar.frames).toBe(3000);
      expect(scalar.worker).toBe(simd.worker);
      expect(scalar.page).toBe(simd.page);
    } finally {
      await old.close();
    }
  });

  it('does not keep a Worker whose heap grew past 64 MB (a 16.7 MB line: about 89 MB): its memory goes back', async () => {
    const r = await page.evaluate(async () => {
      const { openCapture } = window.sixdof;
      const text = await (await fetch('/tests/data/samples/synthetic-6d-two-bodies.tsv')).text();
      const big = text.replace('DESCRIPTION\t--', `DESCRIPTION\t${'x'.repeat(16.7e6)}`);
      const c = await openCapture(new File([big], 'long-line.tsv'));
      const worker = window.workers.findLast((w) => w.opens > 0); // the one that parsed it
      const afterBig = worker.terminated;
      await openCapture(new File([text], 'small.tsv'));
      return { description: c.metadata.description.length, afterBig, afterSmall: window.workers.at(-1).terminated,
        fresh: window.workers.at(-1) !== worker };
    });
    expect(r).toEqual({ description: 16.7e6, afterBig: true, afterSmall: false, fresh: true });
  });

  it('starts a warm Worker in place of one it terminates, so the next open starts none', async () => {
    const r = await page.evaluate(async () => {
      const { openCapture } = window.sixdof;
      const text = await (await fetch('/tests/data/samples/synthetic-6d-two-bodies.tsv')).text();
      const big = text.replace('DESCRIPTION\t--', `DESCRIPTION\t${'x'.repeat(16.7e6)}`);
      await openCapture(new File([big], 'long-line.tsv'));
      const spare = window.workers.at(-1);
      const spareAlive = !spare.terminated && window.workers.at(-2).terminated;
      const before = window.workers.length;
      let stats = null;
      const c = await openCapture(new File([text], 'small.tsv'), { onStats: (s) => (stats = s) });
      const stages = ['startMs', 'loadMs', 'readMs', 'feedMs', 'buildMs', 'receiptMs'];
      return { spareAlive, started: window.workers.length - before, same: window.workers.at(-1) === spare,
        frames: c.frame.length, stages: stages.filter((k) => Number.isFinite(stats[k]) && stats[k] >= 0) };
    });
    expect(r).toEqual({ spareAlive: true, started: 0, same: true, frames: 3000,
      stages: ['startMs', 'loadMs', 'readMs', 'feedMs', 'buildMs', 'receiptMs'] });
  });

  it('reuses the idle Worker for the next file', async () => {
    const r = await page.evaluate(async () => {
      const { openCapture } = window.sixdof;
      const url = '/tests/data/samples/qtm-3d-2014-two-markers.tsv';
      await openCapture(url);
      const before = window.workers.length;
      const worker = window.workers.at(-1);
      const c = await openCapture(url);
      return { started: window.workers.length - before, same: window.workers.at(-1) === worker,
        alive: !worker.terminated, frames: c.frame.length };
    });
    expect(r).toEqual({ started: 0, same: true, alive: true, frames: 720 });
  });

  it('a parse error crosses from the Worker as a CaptureError with its fields', async () => {
    const e = await page.evaluate(async () => {
      const { openCapture, CaptureError } = window.sixdof;
      const text = 'NO_OF_FRAMES\t2\nFrame\tTime\tA X\tA Y\tA Z\n1\t0\t1\t2\t3\n2\t0.01\t1\tabc\t3\n';
      try {
        await openCapture(new Blob([text]));
        return null;
      } catch (err) {
        return { isCaptureError: err instanceof CaptureError, isError: err instanceof Error, name: err.name,
          code: err.code, line: err.line, column: err.column, offset: err.offset, message: err.message,
          expectedOffset: text.indexOf('abc'), terminated: window.workers.at(-1).terminated };
      }
    });
    expect(e).toMatchObject({ isCaptureError: true, isError: true, name: 'CaptureError', code: 'BAD_NUMBER',
      line: 4, column: 4, terminated: true });
    expect(e.offset).toBe(e.expectedOffset);
    expect(e.message).toContain("'abc'");
  });

  it('cancelling terminates the Worker and rejects with CANCELLED', async () => {
    const r = await page.evaluate(async () => {
      const { openCapture } = window.sixdof;
      // About 64 MB, made in the page: a 6D header and one row repeated.
      const head = 'NO_OF_FRAMES\t1\nFREQUENCY\t100\nFrame\tTime\tB X\tY\tZ\tRoll\tPitch\tYaw\tResidual' +
        '\tRot[0]\tRot[1]\tRot[2]\tRot[3]\tRot[4]\tRot[5]\tRot[6]\tRot[7]\tRot[8]\n';
      const row = `1\t0.00000${'\t1.00000'.repeat(16)}\n`;
      const block = row.repeat(10_000);
      const blob = new Blob([head, ...Array.from({ length: 50 }, () => block)]);
      const controller = new AbortController();
      const progress = [];
      const started = performance.now();
      try {
        await openCapture(blob, {
          signal: controller.signal,
          onProgress: (p) => {
            progress.push(p);
            controller.abort(); // at the first report: the Worker is busy with a 69 MB parse
          },
        });
        return { resolved: true };
      } catch (err) {
        return { code: err.code, name: err.name, terminated: window.workers.at(-1).terminated,
          ms: performance.now() - started, bytesDone: progress.at(-1).bytesDone, size: blob.size };
      }
    });
    expect(r).toMatchObject({ code: 'CANCELLED', name: 'AbortError', terminated: true });
    expect(r.bytesDone).toBeLessThan(r.size);
  });

  it('opens a same-origin URL and a relative one, and fails on 404 with HTTP', async () => {
    const r = await page.evaluate(async () => {
      const { openCapture } = window.sixdof;
      const abs = await openCapture(new URL('/tests/data/samples/qtm-3d-2014-two-markers.tsv', location.href).href);
      const relative = await openCapture('../../data/samples/qtm-3d-2014-two-markers.tsv');
      let http;
      try {
        await openCapture('/no/such/file.tsv');
      } catch (err) {
        http = { code: err.code, status: err.status, message: err.message };
      }
      return { frames: [abs.frame.length, relative.frame.length], markers: abs.markers.map((m) => m.name), http };
    });
    expect(r.frames).toEqual([720, 720]);
    expect(r.markers).toEqual(['RIGHT_KNEE', 'right_ankle']);
    expect(r.http).toMatchObject({ code: 'HTTP', status: 404 });
    expect(r.http.message).toContain('HTTP 404');
  });

  it('a cross-origin URL without CORS headers fails with NETWORK; javascript: with BAD_URL', async () => {
    const r = await page.evaluate(async (url) => {
      const { openCapture } = window.sixdof;
      const out = {};
      for (const [key, u] of [['cors', url], ['js', 'javascript:alert(1)'], ['data', 'data:text/plain,x']]) {
        try {
          await openCapture(u);
          out[key] = 'resolved';
        } catch (err) {
          out[key] = { code: err.code, message: err.message };
        }
      }
      return out;
    }, otherOrigin.url('/sample.tsv'));
    expect(r.cors.code).toBe('NETWORK');
    expect(r.cors.message).toContain('cross-origin requests (CORS)');
    expect(r.js.code).toBe('BAD_URL');
    expect(r.data.code).toBe('BAD_URL');
  });

  it('parseCapture runs in the page too, and the page heap view is never handed out', async () => {
    const r = await page.evaluate(async () => {
      const { parseCapture } = window.sixdof;
      const bytes = await (await fetch('/tests/data/samples/qtm-3d-2024-file-version-2.tsv')).arrayBuffer();
      const c = await parseCapture(new Uint8Array(bytes));
      return { kind: c.kind, frames: c.frame.length, typeNames: c.typeNames, x0: c.markers[0].x[0],
        own: c.markers.every((m) => m.x.byteOffset === 0 && m.x.buffer.byteLength <= Math.ceil(m.x.byteLength * 1.04) + 128) };
    });
    expect(r).toEqual({ kind: '3D', frames: 6129, typeNames: ['Measured'], x0: -938.154, own: true });
  });
});
