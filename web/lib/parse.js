// Drives the wasm reader: chunks of bytes in, one capture out. Bytes go through one staging buffer in
// the heap (FEED_BYTES; the file is never copied whole nor made a string), and every DRAIN_BYTES of
// input the rows read so far leave the heap for the capture's arrays (assemble.js).
// A C3D (found by its first bytes, sixdof::starts_like_c3d) is binary, and its parameters say where
// its data is: it is copied whole into the heap and read by the C3D reader (cpp/wasm/js_c3d.h).
// Its capture is its markers' (3D), with `parts`: [{ suffix, capture }] for its ROTATION bodies
// ('_6D'), analog channels ('_a') and force plates ('_f_1', ...), the captures QTM's TSV exports of
// those kinds would give.

import { Assembler } from './assemble.js';
import { CaptureError, cancelledError, fatalError } from './errors.js';
import { dropModule } from './loader.js';

export const FEED_BYTES = 1 << 20; // the staging buffer: 1 MiB
const DRAIN_BYTES = 4 << 20; // the rows leave the heap after about this much input
const PROGRESS_MS = 50; // onProgress at most this often (and so at least every 100 ms)

// Runs fn against the module; anything it throws (out of memory, a trap) leaves the instance in an
// unknown state, so the instance is dropped and the error becomes a CaptureError.
function guarded(fn) {
  try {
    return fn();
  } catch (e) {
    if (e instanceof CaptureError) throw e;
    dropModule();
    throw fatalError(e);
  }
}

export class Feeder {
  // sizeHint: the input's exact size where it is certain (a Blob, a buffer), else 0. The
  // capture's arrays are sized once from it (the reader's row estimate); a claimed size
  // (Content-Length) must not be passed.
  // drainBytes: how much input between the rows' leaving the heap (tests make it small).
  constructor(module, sizeHint = 0, drainBytes = DRAIN_BYTES) {
    this.module = module;
    this.reader = guarded(() => new module._Reader(FEED_BYTES, sizeHint || 0));
    this.ptr = this.reader._buffer();
    this.size = this.reader._bufferSize();
    this.broken = false;
    this.assembler = new Assembler();
    this.undrained = 0; // bytes fed since the rows last left the heap
    // Where the time went (ms), for the benchmark: reading the input, the reader's feeds (with
    // the copies out), the copies out alone (the first write to fresh memory is most of it).
    // buildMs: the capture built after the last chunk (a C3D's whole parse and its copies out).
    this.stats = { readMs: 0, feedMs: 0, copyMs: 0, blocks: 0, buildMs: 0 };
    this.drainBytes = drainBytes;
  }

  // Feeds bytes of any length. Returns false once the reader has an error.
  feed(bytes) {
    const { module, reader, ptr, size } = this;
    return this.call(() => {
      for (let at = 0; at < bytes.length; at += size) {
        const piece = bytes.subarray(at, at + size);
        // HEAPU8 is read again for every piece: _feed allocates, and a memory growth replaces
        // the buffer behind the previous HEAPU8.
        module.HEAPU8.set(piece, ptr);
        if (!reader._feed(piece.length)) return false;
        this.undrained += piece.length;
        if (this.undrained >= this.drainBytes) this.drain();
      }
      return true;
    });
  }

  // Moves the rows read so far out of the heap into the assembler.
  drain() {
    this.undrained = 0;
    const { reader } = this;
    const t0 = performance.now();
    if (reader._drain() === 0) return;
    const estimate = reader._estimatedRows();
    // The views are used before the next call into the module (a growth would empty them).
    this.assembler.add(reader._blockArrays(), estimate);
    this.stats.copyMs += performance.now() - t0;
    this.stats.blocks++;
  }

  // Ends the input; throws the reader's error as a CaptureError.
  finish() {
    const ok = this.call(() => this.reader._finish());
    if (!ok) throw readerError(this.call(() => this.reader._error()));
  }

  // The capture: every typed array in it is a copy, none is a view into the heap.
  take() {
    return this.call(() => {
      const skeleton = this.reader._take();
      return this.assembler.finish(skeleton, this.reader._blockArrays(), this.reader._blockPaths());
    });
  }

  call(fn) {
    try {
      return guarded(fn);
    } catch (e) {
      this.broken = true;
      throw e;
    }
  }

  close() {
    // A module that threw is dropped whole; deleting into it could fail again.
    if (!this.broken) this.reader.delete();
  }
}

function readerError(e) {
  if (!e) return new CaptureError('INTERNAL', 'The reader failed without saying why.');
  return new CaptureError(e.code, e.message, e);
}

// Calls onProgress({ bytesDone, bytesTotal }) at most every PROGRESS_MS, and on force unless the
// same count was just reported.
export function progressReporter(onProgress, bytesTotal) {
  let last = -Infinity;
  let lastDone = -1;
  return (bytesDone, force = false) => {
    if (!onProgress) return;
    const now = performance.now();
    if (force ? bytesDone === lastDone : now - last < PROGRESS_MS) return;
    last = now;
    lastDone = bytesDone;
    onProgress({ bytesDone, bytesTotal });
  };
}

// Whether a first chunk is a C3D's, by the C3D reader's own test (its first 512 bytes are put in
// the staging buffer of the TSV reader, which is not fed them).
function startsLikeC3d(module, feeder, chunk) {
  const head = chunk.subarray(0, Math.min(512, chunk.length));
  return feeder.call(() => {
    module.HEAPU8.set(head, feeder.ptr);
    return module._startsLikeC3d(feeder.ptr, head.length);
  });
}

// A whole C3D in the heap, chunk by chunk: straight into the reader's buffer where the size is
// certain, else collected (each chunk copied: a stream's chunk is valid until the next) first.
class C3dCollector {
  constructor(module, bytesTotal) {
    this.module = module;
    this.size = bytesTotal || 0;
    this.reader = bytesTotal ? guarded(() => new module._C3d(bytesTotal)) : null;
    this.pieces = [];
    this.bytes = 0;
  }

  add(chunk) {
    const end = this.bytes + chunk.byteLength;
    if (this.reader && end <= this.size) {
      guarded(() => this.module.HEAPU8.set(chunk, this.reader._buffer() + this.bytes));
    } else {
      if (this.reader) this.spill();
      this.pieces.push(chunk.slice());
    }
    this.bytes = end;
  }

  // The bytes so far into collected pieces (the input is longer than its stated size).
  spill() {
    const { module, reader } = this;
    this.pieces.push(guarded(() => module.HEAPU8.slice(reader._buffer(), reader._buffer() + this.bytes)));
    reader.delete();
    this.reader = null;
  }

  // Parses the bytes; the capture of the markers with the other parts in `parts`.
  read() {
    const { module } = this;
    if (!this.reader) {
      this.reader = guarded(() => new module._C3d(this.bytes));
      let at = 0;
      for (const piece of this.pieces) {
        guarded(() => module.HEAPU8.set(piece, this.reader._buffer() + at));
        at += piece.byteLength;
      }
      this.pieces = [];
    } else if (this.bytes < this.size) {
      this.spill();
      return this.read();
    }
    const { reader } = this;
    try {
      if (!guarded(() => reader._parse())) throw readerError(guarded(() => reader._error()));
      const parts = guarded(() => reader._suffixes()).map((suffix, i) => {
        const capture = guarded(() => {
          const skeleton = reader._take(i);
          return new Assembler().finish(skeleton, reader._blockArrays(), reader._blockPaths());
        });
        return { suffix, capture };
      });
      const capture = parts[0].capture;
      capture.parts = parts.slice(1);
      return capture;
    } finally {
      this.close();
    }
  }

  close() {
    if (this.reader) this.reader.delete();
    this.reader = null;
  }
}

// Parses an (async) iterable of Uint8Array chunks. bytesTotal: the expected size, or null.
// drainBytes: see Feeder. onStats(Feeder.stats) after a parse that succeeded.
export async function parseChunks(module, chunks, options = {}) {
  const { bytesTotal = null, exactSize = false, onProgress, signal, drainBytes, onStats } = options;
  if (signal && signal.aborted) throw cancelledError(signal);
  const report = progressReporter(onProgress, bytesTotal);
  const feeder = new Feeder(module, exactSize ? bytesTotal : 0, drainBytes);
  let c3d = null;
  try {
    report(0, true);
    let bytesDone = 0;
    const { stats } = feeder;
    let t = performance.now();
    for await (const chunk of chunks) {
      const read = performance.now();
      stats.readMs += read - t;
      if (signal && signal.aborted) throw cancelledError(signal);
      if (bytesDone === 0 && chunk.byteLength > 0 && startsLikeC3d(module, feeder, chunk)) {
        c3d = new C3dCollector(module, exactSize ? bytesTotal : 0);
      }
      bytesDone += chunk.byteLength;
      const ok = c3d ? (c3d.add(chunk), true) : feeder.feed(chunk);
      report(bytesDone);
      t = performance.now();
      stats.feedMs += t - read;
      if (!ok) break; // the source is cancelled by the loop's return()
    }
    if (signal && signal.aborted) throw cancelledError(signal);
    let capture;
    const built = performance.now();
    if (c3d) {
      capture = c3d.read();
    } else {
      feeder.finish();
      capture = feeder.take();
    }
    stats.buildMs = performance.now() - built;
    report(bytesDone, true);
    if (onStats) onStats(stats);
    return capture;
  } finally {
    if (c3d) c3d.close();
    feeder.close();
  }
}

// Gives the event loop a turn (progress to paint, an abort to arrive) without the 4 ms clamp of
// nested setTimeout.
function nextTask() {
  if (typeof setImmediate === 'function') return new Promise((resolve) => setImmediate(resolve));
  if (typeof MessageChannel === 'function') {
    return new Promise((resolve) => {
      const { port1, port2 } = new MessageChannel();
      port1.onmessage = () => {
        port1.close();
        resolve();
      };
      port2.postMessage(null);
    });
  }
  return new Promise((resolve) => setTimeout(resolve, 0));
}

// An in-memory buffer as chunks of FEED_BYTES, giving the event loop a turn every PROGRESS_MS.
export async function* bufferChunks(bytes) {
  let last = performance.now();
  for (let at = 0; at < bytes.byteLength; at += FEED_BYTES) {
    yield bytes.subarray(at, at + FEED_BYTES);
    if (performance.now() - last >= PROGRESS_MS) {
      await nextTask();
      last = performance.now();
    }
  }
}
