// Sixdof Viewer's JS API: QTM TSV exports and C3D files in, captures (plain JS data, typed arrays) out, with
// parseCapture(bytes) in this thread, openCapture(file, blob or URL) in a Worker, openCaptures(files)
// for a QTM export set, deriveSeries(capture, spec) for derived series, and plateContacts(captures)
// for the force plates' per-contact figures. Every failure rejects with a CaptureError; the types
// are in index.d.ts.

import { CaptureError, cancelledError } from './errors.js';
import { compileWasm, isSimdModule, loadModule } from './loader.js';
import { bufferChunks, parseChunks } from './parse.js';
import { captureSet, openSet } from './measurement.js';
import { DEFAULT_MAX_BYTES, checkBlobSize, normalizeSource, openSource } from './source.js';

export { CaptureError };
export { baseName } from './measurement.js';
export { c3dAgreement } from './agreement.js';
export { deriveSeries, parseSpec, seriesStatistics, specGrammar } from './derive.js';
export { detectCrossings, detectEvents, eventMeaning, findCycles, normaliseCycles } from './events.js';
export { emgOnsets, welchSpectrum } from './emg.js';
export { deriveWithSegments, lowerBodyTemplate, segmentsFromMarkers } from './segments.js';
export { plateContacts } from './plates.js';

// Opens the files of a QTM measurement (name.tsv, name_6D.tsv, ...) with openCapture, one after
// another, grouped and on one timeline: see measurement.js. A C3D among them is several files.
export function openCaptures(files, options) {
  return openSet(files, options, openCapture);
}

// The measurement of one capture openCapture gave: a C3D's parts as its files (measurement.js).
export function measurementOf(name, capture) {
  return captureSet(name, capture);
}

function asBytes(input) {
  if (input instanceof ArrayBuffer) return new Uint8Array(input);
  if (ArrayBuffer.isView(input)) return new Uint8Array(input.buffer, input.byteOffset, input.byteLength);
  throw new TypeError('parseCapture() takes a Uint8Array or an ArrayBuffer.');
}

async function loadHere() {
  try {
    return await loadModule();
  } catch (e) {
    throw new CaptureError('LOAD', `The WebAssembly parser could not be loaded (${e.message}).`, {
      cause: e,
    });
  }
}

// Parses bytes already in memory, in the calling thread, yielding to the event loop between
// chunks (so onProgress can paint and signal can cancel).
export async function parseCapture(bytes, { onProgress, signal } = {}) {
  const data = asBytes(bytes);
  if (signal && signal.aborted) throw cancelledError(signal);
  const module = await loadHere();
  return parseChunks(module, bufferChunks(data), { bytesTotal: data.byteLength, exactSize: true, onProgress, signal });
}

function pageBase() {
  return typeof location === 'object' && location ? location.href : undefined;
}

// Opens a File, a Blob or an http(s) URL, streaming it in chunks.
// Streams the source through the wasm reader in a module Worker and receives the typed arrays
// transferred. The Worker is terminated when cancelled or after a big file (its memory goes back);
// after a small one it is kept, idle, for the next call. Without Worker (Node), or with
// { worker: false }, it streams in the calling thread.
export async function openCapture(source, options = {}) {
  const { onProgress, signal, maxBytes = DEFAULT_MAX_BYTES, worker = true, onStats } = options;
  if (signal && signal.aborted) throw cancelledError(signal);
  const input = normalizeSource(source, pageBase());
  if (typeof input !== 'string') checkBlobSize(input, maxBytes);
  if (worker && typeof Worker === 'function') {
    return openInWorker(input, { onProgress, signal, maxBytes, onStats });
  }
  const module = await loadHere();
  const { chunks, bytesTotal, exactSize } = await openSource(input, { maxBytes, signal });
  return parseChunks(module, chunks, { bytesTotal, exactSize, onProgress, signal, onStats });
}

// One idle Worker is kept for the next openCapture (its wasm instance and JS warm: a fresh Worker
// adds 100-250 ms to a 10 MB open), but only while its wasm memory is at most KEEP_HEAP_BYTES
// (wasm memory never shrinks; rows leave the heap block by block, so it is about 17 MB for any
// file with lines of usual length, but a C3D is read whole in the heap: after a larger heap the
// Worker is terminated to give the memory back, and a fresh one started and warmed in its place)
// and for IDLE_MS at most (people look at a capture for minutes before opening the next).
const KEEP_HEAP_BYTES = 64 * 1024 * 1024;
const IDLE_MS = 5 * 60_000;
let idle = null; // { worker, timer }

function newWorker() {
  return new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
}

function takeWorker() {
  if (idle) {
    const { worker, timer } = idle;
    clearTimeout(timer);
    idle = null;
    return worker;
  }
  return newWorker();
}

function keepIdle(worker) {
  const timer = setTimeout(() => {
    if (idle && idle.worker === worker) idle = null;
    worker.terminate();
  }, IDLE_MS);
  idle = { worker, timer };
}

// wasmModule: the compiled module, for a spare Worker to instantiate while the page shows the
// capture (the next open then starts at once).
function releaseWorker(worker, heapBytes, wasmModule) {
  worker.onmessage = null;
  worker.onerror = null;
  worker.onmessageerror = null;
  if (!idle && heapBytes <= KEEP_HEAP_BYTES) {
    keepIdle(worker);
    return;
  }
  worker.terminate();
  if (idle) return;
  let spare;
  try {
    spare = newWorker();
  } catch {
    return; // the next open starts its own, and says why it could not
  }
  spare.postMessage({ type: 'warm', wasmModule, wasmSimd: isSimdModule(wasmModule) });
  keepIdle(spare);
}

// Times both threads read alike (ms since the epoch): see worker.js.
const clock = () => performance.timeOrigin + performance.now();

// The Worker's stats with the stages between the threads: startMs from posting 'open' to the
// Worker taking it (a fresh Worker's start), receiptMs from its posting the capture to here.
function pageStages(stats, sentAt) {
  const { startedAt, postedAt, ...rest } = stats;
  return { ...rest, startMs: startedAt - sentAt, receiptMs: clock() - postedAt };
}

async function openInWorker(input, { onProgress, signal, maxBytes, onStats }) {
  let wasmModule;
  try {
    wasmModule = await compileWasm(); // once per page; each Worker only instantiates it
  } catch (e) {
    throw new CaptureError('LOAD', `The WebAssembly parser could not be loaded (${e.message}).`, {
      cause: e,
    });
  }
  if (signal && signal.aborted) throw cancelledError(signal);

  return new Promise((resolve, reject) => {
    let worker;
    try {
      worker = takeWorker();
    } catch (e) {
      reject(new CaptureError('WORKER', `The parsing Worker could not start (${e.message}).`));
      return;
    }
    let settled = false;
    const onAbort = () => settle(reject, cancelledError(signal));
    // keepHeap: the Worker's wasm memory after a parse that finished; otherwise the Worker is
    // terminated, which stops a parse in progress and frees all its memory.
    function settle(fn, value, keepHeap) {
      if (settled) return;
      settled = true;
      if (signal) signal.removeEventListener('abort', onAbort);
      if (keepHeap === undefined) worker.terminate();
      else releaseWorker(worker, keepHeap, wasmModule);
      fn(value);
    }
    if (signal) signal.addEventListener('abort', onAbort, { once: true });

    worker.onmessage = ({ data }) => {
      if (data.type === 'progress') {
        if (!onProgress) return;
        try {
          onProgress({ bytesDone: data.bytesDone, bytesTotal: data.bytesTotal });
        } catch (e) {
          settle(reject, e);
        }
      } else if (data.type === 'done') {
        if (onStats && data.stats) onStats(pageStages(data.stats, sentAt));
        settle(resolve, data.capture, data.heapBytes);
      } else if (data.type === 'error') {
        settle(reject, CaptureError.fromJSON(data.error));
      }
    };
    worker.onerror = (event) => {
      event.preventDefault();
      const why = event.message || 'the script failed to load';
      settle(reject, new CaptureError('WORKER', `The parsing Worker failed (${why}).`));
    };
    worker.onmessageerror = () => {
      settle(reject, new CaptureError('WORKER', 'A message from the parsing Worker could not be read.'));
    };
    const sentAt = clock();
    worker.postMessage({ type: 'open', source: input, maxBytes, wasmModule, wasmSimd: isSimdModule(wasmModule) });
  });
}
