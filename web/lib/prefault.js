// Page faults ahead of the copy, on another thread.
//
// The capture's arrays are fresh memory, and the first write to each 4 KiB page of it is a page
// fault: on the machines we measure on, about 4 ms per MB, as long as the parse itself. The
// Assembler (assemble.js) therefore sends its arrays, between blocks, to a second Worker
// (faulter.js) that writes one byte per page into the rows about to be filled, and gets them
// back (transferred both ways, not copied); meanwhile the reader parses on into its heap. The
// two cores then fault and parse at the same time.
//
// The faulter only ever writes into rows no block has reached (the Assembler sends the range),
// and those rows are overwritten by the copy; while the arrays are away the Assembler writes
// nothing.

const PAGE = 4096;

// Writes a zero into every page of rows [from, to) of each array (strides: values per row).
export function touch(arrays, strides, from, to) {
  for (let i = 0; i < arrays.length; i++) {
    const a = arrays[i];
    const bytes = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
    const perRow = strides[i] * a.BYTES_PER_ELEMENT;
    const start = from * perRow;
    const end = Math.min(to * perRow, bytes.length);
    for (let b = start; b < end; b += PAGE) bytes[b] = 0;
    if (end > start) bytes[end - 1] = 0;
  }
}

// The faulter's side of a MessagePort: { arrays, strides, from, to } in, { arrays } back.
export function serveFaults(port) {
  port.onmessage = ({ data }) => {
    touch(data.arrays, data.strides, data.from, data.to);
    port.postMessage({ arrays: data.arrays }, data.arrays.map((a) => a.buffer));
  };
  port.postMessage({ ready: true });
}

// The parser's side: a function (arrays, strides, from, to) => Promise of the arrays back, once
// the faulter has said it is ready (until then, and if it never does, null: no prefaulting).
export function portPrefaulter(port) {
  let ready = false;
  let waiting = null;
  port.onmessage = ({ data }) => {
    if (data.ready) {
      ready = true;
    } else if (waiting) {
      const resolve = waiting;
      waiting = null;
      resolve(data.arrays);
    }
  };
  return (arrays, strides, from, to) => {
    if (!ready || waiting) return null;
    return new Promise((resolve) => {
      waiting = resolve;
      port.postMessage({ arrays, strides, from, to }, arrays.map((a) => a.buffer));
    });
  };
}
