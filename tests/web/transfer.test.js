// The capture crosses from the Worker to the page by transfer, not by copy: every typed array's
// buffer is in the transfer list and is detached (byteLength 0) on the sending side afterwards.
import { join } from 'node:path';
import { Worker } from 'node:worker_threads';
import { describe, expect, it } from 'vitest';
import { parseCapture } from '../../web/lib/index.js';
import { compileWasm } from '../../web/lib/loader.js';
import { transferList } from '../../web/lib/transfer.js';
import { dataDir, digest, readBytes } from './helpers.js';

function typedArrays(value, out = []) {
  if (ArrayBuffer.isView(value)) out.push(value);
  else if (Array.isArray(value)) value.forEach((v) => typedArrays(v, out));
  else if (value && typeof value === 'object') Object.values(value).forEach((v) => typedArrays(v, out));
  return out;
}

const sixD = join(dataDir, 'samples/synthetic-6d-two-bodies.tsv');
const threeD = join(dataDir, 'fixtures/3d-type-columns.tsv');

describe('transfer', () => {
  it('lists the buffer of every typed array, each once, each owned by one array', async () => {
    for (const path of [sixD, threeD, join(dataDir, 'fixtures/analog.tsv')]) {
      const c = await parseCapture(readBytes(path));
      const arrays = typedArrays(c);
      const list = transferList(c);
      expect(arrays.length).toBeGreaterThan(0);
      expect(list.length).toBe(arrays.length); // one buffer per array: each was made alone
      for (const a of arrays) {
        expect(list).toContain(a.buffer);
        expect(a.byteOffset).toBe(0);
        // No heap behind it: its own bytes, and the few spare rows sized from the estimate.
        expect(a.buffer.byteLength).toBeGreaterThanOrEqual(a.byteLength);
        expect(a.buffer.byteLength).toBeLessThanOrEqual(Math.ceil(a.byteLength * 1.04) + 16 * 9 * 8);
      }
    }
  });

  it('detaches the buffers on the sender when posted with that list', async () => {
    const c = await parseCapture(readBytes(sixD));
    const want = digest(c);
    const { port1, port2 } = new MessageChannel();
    const received = new Promise((resolve) => {
      port2.onmessage = (e) => resolve(e.data);
    });
    port1.postMessage(c, transferList(c));
    for (const a of typedArrays(c)) {
      expect(a.buffer.byteLength).toBe(0);
      expect(a.length).toBe(0);
    }
    expect(digest(await received)).toEqual(want);
    port1.close();
    port2.close();
  });

  it('the real worker.js posts the capture with its buffers transferred', async () => {
    const worker = new Worker(new URL('./worker-shim.js', import.meta.url));
    try {
      const messages = [];
      const done = new Promise((resolve, reject) => {
        worker.on('error', reject);
        worker.on('message', (m) => {
          messages.push(m);
          if (m.type === 'ready') {
            worker.postMessage({ type: 'open', source: new Blob([readBytes(sixD)]), maxBytes: 1e9, wasmModule });
          }
          if (m.type === 'sender-side' || m.type === 'error') resolve();
        });
      });
      const wasmModule = await compileWasm();
      await done;
      const result = messages.find((m) => m.type === 'done');
      expect(result, JSON.stringify(messages.find((m) => m.type === 'error'))).toBeDefined();
      expect(digest(result.capture)).toEqual(digest(await parseCapture(readBytes(sixD))));
      const sender = messages.find((m) => m.type === 'sender-side');
      expect(sender.transferred).toBe(typedArrays(result.capture).length);
      expect(sender.detached).toBe(sender.transferred);
      expect(sender.frameLength).toBe(0);
      const progress = messages.filter((m) => m.type === 'progress');
      expect(progress.length).toBeGreaterThan(0);
      expect(progress.at(-1)).toEqual({ type: 'progress', bytesDone: 904891, bytesTotal: 904891 });
    } finally {
      await worker.terminate();
    }
  });

  it('the real worker.js posts a CaptureError as data', async () => {
    const worker = new Worker(new URL('./worker-shim.js', import.meta.url));
    try {
      const error = new Promise((resolve, reject) => {
        worker.on('error', reject);
        worker.on('message', (m) => {
          if (m.type === 'ready') {
            const bad = new Blob(['NO_OF_FRAMES\t1\nFrame\tTime\tA X\tA Y\tA Z\n1\t0\tabc\t1\t2\n']);
            worker.postMessage({ type: 'open', source: bad, maxBytes: 1e9 });
          }
          if (m.type === 'error' || m.type === 'done') resolve(m);
        });
      });
      const m = await error;
      expect(m.type).toBe('error');
      expect(m.error).toMatchObject({ code: 'BAD_NUMBER', line: 3, column: 3 });
    } finally {
      await worker.terminate();
    }
  });
});
