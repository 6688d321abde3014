// The module Worker behind openCapture(): reads the File, Blob or URL as a stream, parses it in
// the wasm reader, and posts the capture back with every typed array transferred, not copied.

import { CaptureError } from './errors.js';
import { loadModule } from './loader.js';
import { parseChunks } from './parse.js';
import { openSource } from './source.js';
import { transferList } from './transfer.js';

function errorData(e) {
  if (e instanceof CaptureError) return e.toJSON();
  return { code: 'INTERNAL', message: `The parsing Worker failed (${e && e.message ? e.message : e}).` };
}

// A time both threads read alike (ms since the epoch), for the stages between them.
const clock = () => performance.timeOrigin + performance.now();

async function load(data) {
  try {
    return await loadModule(data.wasmModule, data.wasmSimd);
  } catch (e) {
    throw new CaptureError('LOAD', `The WebAssembly parser could not be loaded (${e.message}).`);
  }
}

// post(message, transfer) is postMessage of the Worker (or a test's stand-in).
export async function handleOpen(data, post) {
  try {
    const startedAt = clock();
    const module = await load(data);
    const loadMs = clock() - startedAt;
    const { chunks, bytesTotal, exactSize } = await openSource(data.source, { maxBytes: data.maxBytes });
    const onProgress = (p) => post({ type: 'progress', bytesDone: p.bytesDone, bytesTotal: p.bytesTotal });
    let stats = null;
    const onStats = (s) => (stats = s);
    const capture = await parseChunks(module, chunks, { bytesTotal, exactSize, onProgress, onStats });
    const transfer = transferList(capture);
    Object.assign(stats, { startedAt, loadMs, postedAt: clock() });
    post({ type: 'done', capture, heapBytes: module._heapBytes(), stats }, transfer);
  } catch (e) {
    post({ type: 'error', error: errorData(e) });
  }
}

// A spare Worker instantiates the module before its first 'open' (about 100-150 ms of a fresh
// Worker's start): a failure is left to that open to report.
export function handleWarm(data) {
  load(data).catch(() => {});
}

if (typeof self === 'object' && self && typeof self.postMessage === 'function' &&
    typeof window === 'undefined') {
  // In: { type: 'open', source: Blob | 'https://...', maxBytes, wasmModule, wasmSimd } (wasmSimd:
  // whether wasmModule is the SIMD128 build), or { type: 'warm', wasmModule, wasmSimd } ahead of it. Out: { type: 'progress', bytesDone, bytesTotal } at
  // most every 50 ms, then { type: 'done', capture, heapBytes, stats } (stats: Feeder.stats, for the
  // benchmark) or { type: 'error', error: CaptureError.toJSON() }. One parse at a time; the page
  // terminates the Worker to cancel, or afterwards when heapBytes (wasm memory never shrinks) is
  // large, else it may send the next 'open'.
  self.addEventListener('message', (event) => {
    if (event.data && event.data.type === 'open') {
      handleOpen(event.data, (message, transfer) => self.postMessage(message, transfer || []));
    } else if (event.data && event.data.type === 'warm') {
      handleWarm(event.data);
    }
  });
}
