// Chunk boundaries may fall anywhere (inside a number, between CR and LF, inside a UTF-8
// character): the capture is the same as from one call with the whole file.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { openCapture, parseCapture } from '../../web/lib/index.js';
import { loadModule } from '../../web/lib/loader.js';
import { FEED_BYTES, parseChunks } from '../../web/lib/parse.js';
import { dataDir, digest, readBytes, synth6d } from './helpers.js';

function* fixedChunks(bytes, size) {
  for (let at = 0; at < bytes.length; at += size) yield bytes.subarray(at, at + size);
}

// A small deterministic PRNG (mulberry32), so a failure names its seed.
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function* randomChunks(bytes, seed, max) {
  const r = random(seed);
  let at = 0;
  while (at < bytes.length) {
    const n = r() < 0.1 ? 0 : 1 + Math.floor(r() * max); // empty chunks too
    yield bytes.subarray(at, at + n);
    at += n;
  }
}

async function parseIn(chunks) {
  return digest(await parseChunks(await loadModule(), chunks));
}

async function outcome(promise) {
  try {
    return { capture: digest(await promise) };
  } catch (e) {
    return { error: { code: e.code, line: e.line, column: e.column, offset: e.offset, message: e.message } };
  }
}

const files = [
  'samples/synthetic-6d-two-bodies.tsv',
  'samples/qtm-3d-2024-file-version-2.tsv',
  'fixtures/3d-cr-only.tsv',
  'fixtures/3d-utf8-names.tsv',
  'fixtures/6d-trimmed-events.tsv',
  'fixtures/analog.tsv',
  'malformed/cut-mid-number.tsv',
  'malformed/garbage-token.tsv',
  'malformed/cr-only.tsv',
  'malformed/utf16le.tsv',
];

describe('chunked parsing equals one-shot parsing', () => {
  for (const name of files) {
    it(name, async () => {
      const bytes = readBytes(join(dataDir, name));
      const whole = await outcome(parseIn([bytes]));
      const sizes = bytes.length > 100_000 ? [7, 1000, 4093, 65536] : [1, 2, 3, 5, 7, 16, 64, 333, 4096];
      for (const size of sizes) {
        expect(await outcome(parseIn(fixedChunks(bytes, size))), `chunks of ${size}`).toEqual(whole);
      }
      for (const seed of [1, 2, 3]) {
        const max = bytes.length > 100_000 ? 50_000 : 40;
        expect(await outcome(parseIn(randomChunks(bytes, seed, max))), `random chunks, seed ${seed}`).toEqual(whole);
      }
    });
  }

  // The rows leave the heap in blocks (web/lib/assemble.js): after every few bytes here, with the
  // arrays sized from a right, a far too large and a far too small size, or none.
  for (const name of files) {
    it(`${name} with the rows leaving the heap in small blocks`, async () => {
      const module = await loadModule();
      const bytes = readBytes(join(dataDir, name));
      const whole = await outcome(parseIn([bytes]));
      const r = random(11);
      for (const total of [bytes.length, bytes.length * 5, Math.ceil(bytes.length / 5), null]) {
        for (let k = 0; k < 2; k++) {
          const drainBytes = 1 + Math.floor(r() * (bytes.length > 100_000 ? 20_000 : 300));
          const options = { bytesTotal: total, exactSize: total !== null, drainBytes };
          const got = await outcome(parseChunks(module, randomChunks(bytes, 5 + k, 600), options));
          expect(got, `size ${total}, drain every ${drainBytes} bytes`).toEqual(whole);
        }
      }
    });
  }

  it('across the staging buffer: chunks larger than it, and every split of a CRLF', async () => {
    // Over 2 staging buffers, so one chunk is fed in several pieces.
    const text = synth6d({ bodies: 2, frames: 12_000 });
    const bytes = new TextEncoder().encode(text);
    expect(bytes.length).toBeGreaterThan(2 * FEED_BYTES);
    const parsed = await parseCapture(bytes);
    expect(parsed.frame.length).toBe(12_000);
    const whole = digest(parsed);
    expect(await parseIn([bytes.subarray(0, FEED_BYTES + 1), bytes.subarray(FEED_BYTES + 1)])).toEqual(whole);
    expect(await parseIn(fixedChunks(bytes, 3 * FEED_BYTES - 7))).toEqual(whole);
    const crlf = text.indexOf('\r\n', 5000);
    expect(await parseIn([bytes.subarray(0, crlf + 1), bytes.subarray(crlf + 1)])).toEqual(whole);
  });

  it('through openCapture(Blob) in the calling thread', async () => {
    const bytes = readBytes(join(dataDir, 'samples/qtm-3d-2016-dynamic.tsv'));
    const whole = digest(await parseCapture(bytes));
    expect(digest(await openCapture(new Blob([bytes]), { worker: false }))).toEqual(whole);
    // A Blob made of many small parts streams in many chunks.
    const parts = [...fixedChunks(bytes, 777)].map((p) => p.slice());
    expect(digest(await openCapture(new Blob(parts)))).toEqual(whole);
  });
});
