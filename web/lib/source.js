// What openCapture reads from: a File or Blob (Blob.stream()), or an http(s) URL (the fetch()
// body stream). Either way the bytes arrive as a stream of chunks and are never held whole.

import { CaptureError, cancelledError } from './errors.js';
import { formatBytes } from './sizes.js';

export const DEFAULT_MAX_BYTES = 1.5e9; // 1.5 GB

// A Blob stays a Blob (it crosses postMessage without copying its bytes); anything else must be
// an http(s) URL, resolved against the page. Returns a Blob or an absolute URL string.
export function normalizeSource(source, base) {
  if (typeof Blob !== 'undefined' && source instanceof Blob) return source;
  if (typeof source !== 'string' && !(source instanceof URL)) {
    throw new TypeError('openCapture() takes a File, a Blob, or an http(s) URL.');
  }
  let url;
  try {
    url = new URL(String(source), base);
  } catch {
    throw new CaptureError('BAD_URL', `'${String(source)}' is not a URL.`);
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:') {
    throw new CaptureError(
      'BAD_URL',
      `Only http and https URLs can be opened, not '${url.protocol}' (${shorten(url.href)}).`,
    );
  }
  return url.href;
}

function shorten(text, max = 80) {
  return text.length <= max ? text : `${text.slice(0, max - 3)}...`;
}

function tooLargeFile(size, maxBytes) {
  return new CaptureError(
    'TOO_LARGE',
    `The file is ${formatBytes(size)}, over the limit of ${formatBytes(maxBytes)} (maxBytes).`,
  );
}

function tooLargeStream(what, done, maxBytes) {
  return new CaptureError(
    'TOO_LARGE',
    `${what} is over the limit of ${formatBytes(maxBytes)} (maxBytes): ` +
      `stopped after reading ${formatBytes(done)}.`,
  );
}

export function checkBlobSize(blob, maxBytes) {
  if (blob.size > maxBytes) throw tooLargeFile(blob.size, maxBytes);
}

// A ReadableStream as an async iterable of Uint8Array chunks, counting against maxBytes; the
// stream is cancelled when the consumer stops early or the limit is passed. One read is always in
// flight: the next chunk arrives (Blob reads and the network run outside this thread) while the
// consumer parses the current one.
//
// Byte streams (Blob.stream(), fetch bodies) are read into two READ_BYTES buffers in turn (a
// "BYOB" reader), so reading allocates nothing: a fresh buffer per chunk costs a page fault per
// 4 KiB, and a 270 MB file then read about six times slower in Chromium. Each chunk is therefore
// valid only until the next is asked for. Other streams are read as they come.
const READ_BYTES = 1 << 20;

async function* streamChunks(stream, { maxBytes, what, readError, signal }) {
  let reader;
  let byob = true;
  try {
    reader = stream.getReader({ mode: 'byob' });
  } catch {
    byob = false; // not a byte stream
    reader = stream.getReader();
  }
  let spare = byob ? new ArrayBuffer(READ_BYTES) : null;
  const read = (buffer) =>
    (byob ? reader.read(new Uint8Array(buffer)) : reader.read()).then((result) => ({ result }), (error) => ({ error })); // never rejects
  let pending = read(byob ? new ArrayBuffer(READ_BYTES) : null);
  let done = 0;
  let finished = false;
  try {
    for (;;) {
      const { result, error } = await pending;
      if (error) {
        if (signal && signal.aborted) throw cancelledError(signal);
        throw readError(error);
      }
      if (result.done) {
        finished = true;
        return;
      }
      const chunk = result.value;
      pending = read(spare);
      done += chunk.byteLength;
      if (done > maxBytes) throw tooLargeStream(what, done, maxBytes);
      yield chunk;
      if (byob) spare = chunk.buffer; // the consumer is done with it
    }
  } finally {
    if (!finished) reader.cancel().catch(() => {});
  }
}

// Slices of a Blob without stream() (old browsers): 4 MB at a time.
async function* sliceChunks(blob) {
  const step = 4 << 20;
  for (let at = 0; at < blob.size; at += step) {
    yield new Uint8Array(await blob.slice(at, at + step).arrayBuffer());
  }
}

function blobSource(blob, { maxBytes, signal }) {
  checkBlobSize(blob, maxBytes);
  const name = typeof blob.name === 'string' && blob.name ? `'${blob.name}'` : 'The file';
  const readError = (e) =>
    new CaptureError('READ', `${name} could not be read (${e && e.message ? e.message : e}).`, {
      cause: e,
    });
  const chunks =
    typeof blob.stream === 'function'
      ? streamChunks(blob.stream(), { maxBytes, what: name, readError, signal })
      : sliceChunks(blob);
  return { chunks, bytesTotal: blob.size, exactSize: true };
}

async function urlSource(href, { maxBytes, signal }) {
  const host = new URL(href).host;
  let response;
  try {
    response = await fetch(href, { signal, credentials: 'same-origin' });
  } catch (e) {
    if (signal && signal.aborted) throw cancelledError(signal);
    // Offline, every fetch fails as a CORS refusal does: say which it is.
    if (typeof navigator !== 'undefined' && navigator.onLine === false) {
      throw new CaptureError('OFFLINE', `Could not fetch ${shorten(href)}: this device is offline.`, { cause: e });
    }
    throw new CaptureError(
      'NETWORK',
      `Could not fetch ${shorten(href)}: the network failed, or ${host} may not allow ` +
        'cross-origin requests (CORS).',
      { cause: e },
    );
  }
  if (!response.ok) {
    if (response.body) response.body.cancel().catch(() => {});
    const text = response.statusText ? ` ${response.statusText}` : '';
    throw new CaptureError(
      'HTTP',
      `${shorten(href)} answered HTTP ${response.status}${text}.`,
      { status: response.status },
    );
  }
  // Content-Length counts the bytes on the wire: compressed, it is a lower bound of the size.
  const length = Number(response.headers.get('content-length'));
  const encoding = (response.headers.get('content-encoding') || 'identity').toLowerCase();
  if (length > maxBytes) {
    if (response.body) response.body.cancel().catch(() => {});
    throw new CaptureError(
      'TOO_LARGE',
      `The response from ${host} is ${formatBytes(length)}, over the limit of ` +
        `${formatBytes(maxBytes)} (maxBytes).`,
    );
  }
  const bytesTotal = length > 0 && encoding === 'identity' ? length : null;
  if (!response.body) return { chunks: [new Uint8Array(await response.arrayBuffer())], bytesTotal };
  const readError = (e) =>
    new CaptureError('NETWORK', `The connection to ${host} failed while reading the file.`, {
      cause: e,
    });
  const what = `The response from ${host}`;
  return {
    chunks: streamChunks(response.body, { maxBytes, what, readError, signal }),
    bytesTotal,
  };
}

// source: a Blob or an absolute http(s) URL string (see normalizeSource).
export async function openSource(source, { maxBytes = DEFAULT_MAX_BYTES, signal } = {}) {
  if (signal && signal.aborted) throw cancelledError(signal);
  if (typeof source === 'string') return urlSource(source, { maxBytes, signal });
  return blobSource(source, { maxBytes, signal });
}
