// The faulter's side of the protocol (web/lib/prefault.js): it writes only into the rows it was
// given, and the arrays come back over a real MessageChannel, transferred.
import { describe, expect, it } from 'vitest';
import { portPrefaulter, serveFaults, touch } from '../../web/lib/prefault.js';

// Arrays whose every byte is 7.
function filled() {
  const arrays = [new Int32Array(5000), new Float64Array(5000), new Float64Array(9 * 5000), new Uint8Array(5000)];
  for (const a of arrays) new Uint8Array(a.buffer).fill(7);
  return { arrays, strides: [1, 1, 9, 1] };
}

// The rows of each array with a byte that is no longer 7.
function written(arrays, strides) {
  return arrays.map((a, i) => {
    const bytes = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
    const perRow = strides[i] * a.BYTES_PER_ELEMENT;
    const rows = new Set();
    for (let k = 0; k < bytes.length; k++) if (bytes[k] !== 7) rows.add(Math.floor(k / perRow));
    return [...rows].sort((p, q) => p - q);
  });
}

describe('prefaulting', () => {
  it('touch() writes into every page of the rows given and nowhere else', () => {
    const { arrays, strides } = filled();
    touch(arrays, strides, 1000, 3001);
    for (const [i, rows] of written(arrays, strides).entries()) {
      expect(rows.length).toBeGreaterThan(0);
      expect(rows[0]).toBeGreaterThanOrEqual(1000);
      expect(rows.at(-1)).toBe(3000); // the last byte of the range
      // One write per 4 KiB page at least.
      const perRow = strides[i] * arrays[i].BYTES_PER_ELEMENT;
      expect(rows.length).toBeGreaterThanOrEqual(Math.floor((2001 * perRow) / 4096));
    }
    touch(arrays, strides, 4000, 4000); // an empty range writes nothing
    expect(written(arrays, strides).every((rows) => rows.every((r) => r <= 3000))).toBe(true);
  });

  it('sends the arrays to the faulter and gets them back over a MessageChannel', async () => {
    const { port1, port2 } = new MessageChannel();
    const prefault = portPrefaulter(port2);
    const { arrays, strides } = filled();
    expect(prefault(arrays, strides, 0, 10)).toBeNull(); // the faulter has not said it is ready
    serveFaults(port1);
    await new Promise((resolve) => setTimeout(resolve, 20));
    const back = await prefault(arrays, strides, 2000, 2500);
    expect(arrays[1].byteLength).toBe(0); // transferred away, detached here
    expect(back.map((a) => a.constructor.name)).toEqual(['Int32Array', 'Float64Array', 'Float64Array', 'Uint8Array']);
    for (const rows of written(back, strides)) {
      expect(rows[0]).toBeGreaterThanOrEqual(2000);
      expect(rows.at(-1)).toBe(2499);
    }
    port1.close();
    port2.close();
  });
});
