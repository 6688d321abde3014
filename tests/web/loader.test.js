// The reader is built with wasm SIMD128 and without; the loader takes the scalar build where a
// browser lacks SIMD (Safari before 16.4), and both give the same captures and errors.
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { hasWasmSimd, loadModule, wasmBuild } from '../../web/lib/loader.js';
import { parseChunks } from '../../web/lib/parse.js';
import { dataDir, digest, readBytes } from './helpers.js';

async function outcome(module, bytes) {
  try {
    return { capture: digest(await parseChunks(module, [bytes], { bytesTotal: bytes.length, exactSize: true })) };
  } catch (e) {
    return { error: { code: e.code, line: e.line, column: e.column, offset: e.offset, message: e.message } };
  }
}

describe('the WebAssembly loader', () => {
  it('takes the SIMD128 build in Node 20 (as in every browser since 2023)', () => {
    expect(hasWasmSimd()).toBe(true);
    expect(wasmBuild()).toMatchObject({ simd: true });
    expect(wasmBuild().url).toMatch(/\/sixdof\.wasm$/);
  });

  it('without SIMD128 takes the scalar build, which reads every file the same', async () => {
    const validate = WebAssembly.validate;
    let scalar;
    WebAssembly.validate = () => false; // a browser that cannot compile SIMD
    try {
      const fresh = await import('../../web/lib/loader.js?without-simd'); // its own caches
      expect(fresh.wasmBuild()).toMatchObject({ simd: false });
      expect(fresh.wasmBuild().url).toMatch(/\/sixdof-scalar\.wasm$/);
      scalar = await fresh.loadModule();
    } finally {
      WebAssembly.validate = validate;
    }
    const simd = await loadModule();
    expect(scalar).not.toBe(simd);
    const files = ['fixtures', 'samples', 'malformed'].flatMap((dir) =>
      readdirSync(join(dataDir, dir)).filter((f) => f.endsWith('.tsv')).map((f) => join(dataDir, dir, f)));
    expect(files.length).toBeGreaterThan(40);
    for (const file of files) {
      const bytes = readBytes(file);
      expect(await outcome(scalar, bytes), file).toEqual(await outcome(simd, bytes));
    }
  });
});
