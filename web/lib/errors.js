// The one error type of the JS API: CaptureError, with what the C++ reader reports for a parse
// failure (code, 1-based line and column, byte offset, one sentence), and codes of its own around it.

// Codes besides the reader's (line, column and offset are 0 where they do not apply):
//   BAD_URL    the URL is not http(s)
//   HTTP       the server answered with a non-OK status (status has it)
//   OFFLINE    fetch() failed while the device is offline (navigator.onLine is false)
//   NETWORK    fetch() failed otherwise: DNS, a refused connection, or a host that does not allow CORS
//   TOO_LARGE  the file or response is over options.maxBytes
//   CANCELLED  options.signal aborted (name is 'AbortError', as fetch() does)
//   READ       reading the File/Blob or the response body failed
//   LOAD       the WebAssembly module could not be loaded
//   WORKER     the parsing Worker could not start or died
//   OUT_OF_MEMORY  the capture does not fit in WebAssembly memory
//   BAD_SPEC   deriveSeries: the SPEC names no item, sequence or option of the capture
//   INTERNAL   the parser stopped unexpectedly (a bug: please report it)
// The C3D reader's own: CORRUPT (its structure points outside the file) and TOO_LARGE (its arrays
// over the reader's limit), with the byte offset.
export class CaptureError extends Error {
  constructor(code, message, { line = 0, column = 0, offset = 0, status = 0, reason, fields, cause } = {}) {
    super(message, cause === undefined ? undefined : { cause });
    this.name = code === 'CANCELLED' ? 'AbortError' : 'CaptureError';
    this.code = code;
    this.line = line;
    this.column = column;
    this.offset = offset;
    if (status) this.status = status;
    if (reason) this.reason = reason; // BAD_SPEC: the C++'s code (UNKNOWN_ITEM, BAD_CUTOFF, ...)
    if (fields) this.fields = fields; // BAD_SPEC: what it names ({ name: 'nose' }, { value: 'fast' })
  }

  // What crosses postMessage (an Error subclass would arrive as a plain Error).
  toJSON() {
    const { code, message, line, column, offset, status, reason, fields } = this;
    return { code, message, line, column, offset, status, reason, fields };
  }

  static fromJSON(data) {
    return new CaptureError(data.code, data.message, data);
  }
}

export function cancelledError(signal) {
  const reason = signal && signal.reason;
  return new CaptureError('CANCELLED', 'The parse was cancelled.', { cause: reason });
}

// Any value thrown from inside the wasm module. With C++ exceptions disabled, std::bad_alloc
// arrives as a bare number (the exception's address); a JS allocation that fails is a RangeError.
// Anything else is a trap or a bug. The module instance is unusable after either.
export function fatalError(thrown) {
  if (typeof thrown === 'number' || thrown instanceof RangeError) {
    return new CaptureError(
      'OUT_OF_MEMORY',
      'The capture does not fit in memory: WebAssembly memory is limited to 4 GB per parse.',
      { cause: thrown },
    );
  }
  const text = thrown instanceof Error ? `${thrown.name}: ${thrown.message}` : String(thrown);
  return new CaptureError('INTERNAL', `The parser stopped unexpectedly (${text}).`, {
    cause: thrown,
  });
}
