// The rows leave the wasm heap block by block, so the heap stays small however large the capture.
// It still grows for other reasons (a long line is held whole), and nothing the JS API returns
// may be a view into the heap: a view would read zeros (or garbage) after the next growth.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { CaptureError, parseCapture } from '../../web/lib/index.js';
import { loadModule } from '../../web/lib/loader.js';
import { dataDir, digest, readBytes, synth6d, synthValue } from './helpers.js';

describe('memory growth', () => {
  it('keeps the heap small while a large capture leaves it block by block', async () => {
    const module = await loadModule();
    await parseCapture(readBytes(join(dataDir, 'samples/synthetic-6d-two-bodies.tsv')));
    const heapBefore = module._heapBytes();

    const frames = 120_000; // 3 bodies: about 57 MB of text, 46 MB of arrays
    const capture = await parseCapture(new TextEncoder().encode(synth6d({ bodies: 3, frames })));
    expect(module._heapBytes()).toBeLessThan(heapBefore + 16e6); // not the 46 MB of arrays

    expect(capture.frame.length).toBe(frames);
    for (const f of [1, 2, 777, 65_536, frames - 1, frames]) {
      const i = f - 1;
      expect(capture.frame[i]).toBe(f);
      for (const b of [0, 2]) {
        const body = capture.bodies[b];
        expect(body.tracked[i]).toBe(1);
        expect(body.x[i]).toBe(Number(synthValue(f, b, 0).toFixed(3)));
        expect(body.angles.values[2][i]).toBe(Number(synthValue(f, b, 5).toFixed(3)));
        expect(body.rotation[9 * i + 8]).toBe(Number(synthValue(f, b, 15).toFixed(3)));
      }
      expect(capture.bodies[1].tracked[i]).toBe(f % 10 === 0 ? 0 : 1);
    }
    for (const a of [capture.frame, capture.time, capture.bodies[2].rotation, capture.bodies[1].tracked]) {
      expect(a.buffer).not.toBe(module.HEAPU8.buffer);
      expect(a.byteOffset).toBe(0);
    }
  });

  it('leaves earlier captures intact when the heap grows', async () => {
    const module = await loadModule();
    const sample = readBytes(join(dataDir, 'samples/synthetic-6d-two-bodies.tsv'));
    const first = await parseCapture(sample);
    const before = digest(first);
    const heapBefore = module._heapBytes();

    // A 12 MB DESCRIPTION: the reader holds a line whole, so the heap must grow for it.
    const text = new TextDecoder().decode(sample).replace('DESCRIPTION\t--', `DESCRIPTION\t${'x'.repeat(12e6)}`);
    const second = await parseCapture(new TextEncoder().encode(text));
    expect(module._heapBytes()).toBeGreaterThan(heapBefore + 10e6); // it did grow
    expect(second.metadata.description.length).toBe(12e6);

    expect(digest(first)).toEqual(before);
    const arrays = (c) => digest({ frame: c.frame, time: c.time, bodies: c.bodies });
    expect(arrays(second)).toEqual(arrays(first));
    for (const a of [first.frame, first.bodies[0].x, first.bodies[1].rotation, second.time]) {
      expect(a.buffer).not.toBe(module.HEAPU8.buffer);
    }
  });
});

describe('a throw from inside the module', () => {
  it('becomes a CaptureError, and the next parse gets a fresh instance', async () => {
    const { Feeder } = await import('../../web/lib/parse.js');
    const module = await loadModule();
    const feeder = new Feeder(module);
    feeder.reader.delete(); // any later call into it throws inside Embind
    let error;
    try {
      feeder.feed(new Uint8Array([70, 114]));
    } catch (e) {
      error = e;
    }
    feeder.close(); // must not throw again
    expect(error).toBeInstanceOf(CaptureError);
    expect(error.code).toBe('INTERNAL');
    expect(error.cause).toBeDefined();
    const fresh = await loadModule();
    expect(fresh).not.toBe(module);
    const c = await parseCapture(readBytes(join(dataDir, 'samples/qtm-3d-2014-two-markers.tsv')));
    expect(c.frame.length).toBe(720);
  });
});
