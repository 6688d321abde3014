// The reader is built with wasm SIMD128; the loader says so where a browser lacks it.
import { describe, expect, it } from 'vitest';
import { hasWasmSimd } from '../../web/lib/loader.js';

describe('the WebAssembly loader', () => {
  it('finds SIMD128 in Node 20 (as in every browser since 2023)', () => {
    expect(hasWasmSimd()).toBe(true);
  });

  it('without SIMD128 fails with a sentence that names what is missing', async () => {
    const validate = WebAssembly.validate;
    WebAssembly.validate = () => false; // a browser that cannot compile SIMD
    try {
      const fresh = await import('../../web/lib/loader.js?without-simd'); // its own compile cache
      await expect(fresh.compileWasm()).rejects.toThrow(/lacks WebAssembly SIMD.*Safari 16\.4/);
    } finally {
      WebAssembly.validate = validate;
    }
  });
});
