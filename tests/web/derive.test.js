// deriveSeries (web/lib/derive.js) on the real wasm equals `sixdof derive` (build/native/sixdof)
// value for value, for every SPEC kind; bad SPECs reject with BAD_SPEC and the CLI's sentence;
// the heap keeps no input after a derive.
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { CaptureError, deriveSeries, parseCapture } from '../../web/lib/index.js';
import { deriveOn } from '../../web/lib/derive.js';
import { loadModule } from '../../web/lib/loader.js';
import { cliPath, dataDir, parseCsv, readBytes, root } from './helpers.js';

const demo = join(root, 'public/demo/gimbal-aircraft_6D.tsv');
const sample6d = join(dataDir, 'samples/synthetic-6d-two-bodies.tsv');
const fixture3d = join(dataDir, 'fixtures/3d-gaps.tsv');

function cliDerive(path, specs) {
  const r = spawnSync(cliPath, ['derive', path, ...specs], { encoding: 'utf8', maxBuffer: 1 << 30 });
  if (r.status === 0) return { ok: true, rows: parseCsv(r.stdout) };
  const line = r.stderr.trim().split('\n').pop();
  return { ok: false, status: r.status, message: line.replace(/^sixdof derive: /, '') };
}

function specs6d(c) {
  const [a, b] = c.bodies.map((x) => x.name);
  return [
    `angles:${a}`,
    `angles:${b}`,
    `angles:${a}:ZXZ`,
    `angles:${b}:zyx`,
    `relative:${a}:${b}`,
    `relative:${a}:${b}:ZYX`,
    `joint:${a}:${b}`,
    `joint:${a}:${b}:XYZ`,
    `velocity:${b}`,
    `velocity:${b}:6`,
    `speed:${b}`,
    `speed:${b}:6`,
    `acceleration:${b}`,
    `acceleration:${b}:6`,
    `angvel:${b}`,
    `angvel:${b}:global`,
    `angvel:${b}:local`,
    `distance:${a}:${b}`,
    `angle3:${a}:${b}:${a}`,
    `filled:${b}`,
    `filled:${b}:cubic:0.3`,
  ];
}

function specs3d(c) {
  const [p, q, r] = c.markers.map((x) => x.name);
  return [
    `velocity:${p}`,
    `velocity:${q}:10`,
    `speed:${r}`,
    `speed:${p}:10`,
    `acceleration:${q}`,
    `acceleration:${r}:10`,
    `distance:${p}:${q}`,
    `angle3:${p}:${q}:${r}`,
    `filled:${p}:cubic:1`,
  ];
}

// Same compiler-independent arithmetic gives the same bits; where the value goes through
// trigonometry or Eigen's SVD (angles, relative pose, angular velocity, the angle at a point) the
// wasm and native builds may differ in the last bits (libm and vectorization): relative 1e-11.
const EXACT = /^(velocity|speed|acceleration|distance):/;
const ROUNDING = 1e-11;

// Each column of the results against the CLI's CSV (after frame and time), empty = NaN: the same
// frames defined, and the same values (exact or to rounding, above).
function expectSameAsCli(results, rows) {
  const header = rows[0];
  const names = results.flatMap((r) => r.columns);
  expect(header.slice(2)).toEqual(names);
  const values = results.flatMap((r) => r.values);
  const exact = results.flatMap((r) => r.columns.map(() => EXACT.test(r.spec)));
  const bad = [];
  for (let i = 0; i < values.length; i++) {
    const col = values[i];
    expect(col).toBeInstanceOf(Float64Array);
    expect(col.length).toBe(rows.length - 1);
    let definedDiffer = 0, differ = 0, worst = 0;
    for (let k = 0; k < col.length; k++) {
      const text = rows[k + 1][i + 2];
      const want = text === '' ? NaN : Number(text);
      if (Number.isNaN(want) !== Number.isNaN(col[k])) definedDiffer += 1;
      else if (!Object.is(col[k], want)) {
        differ += 1;
        worst = Math.max(worst, Math.abs(col[k] - want) / Math.max(1, Math.abs(want)));
      }
    }
    if (definedDiffer || (exact[i] ? differ : worst > ROUNDING)) {
      bad.push(`${names[i]}: ${definedDiffer} defined on one side only, ${differ} differ, worst ${worst}`);
    }
  }
  expect(bad).toEqual([]);
}

describe('deriveSeries against sixdof derive', () => {
  for (const [name, path, specsOf] of [
    ['the demo', demo, specs6d],
    ['a 6D sample', sample6d, specs6d],
    ['a 3D fixture', fixture3d, specs3d],
  ]) {
    it(`gives the CLI's numbers for every SPEC kind on ${name}`, async () => {
      const c = await parseCapture(readBytes(path));
      const specs = specsOf(c);
      const results = [];
      for (const spec of specs) {
        const r = await deriveSeries(c, spec);
        expect(r.spec).toBe(spec);
        expect(typeof r.label).toBe('string');
        expect(r.label.length).toBeGreaterThan(0);
        expect(Array.isArray(r.warnings)).toBe(true);
        results.push(r);
      }
      const cli = cliDerive(path, specs);
      expect(cli.ok).toBe(true);
      expectSameAsCli(results, cli.rows);
      // A defined value somewhere in every column: the comparison is not of NaN with NaN only.
      for (const r of results) for (const v of r.values) expect(v.some((x) => !Number.isNaN(x))).toBe(true);
    });
  }

  it('labels the demo\'s angles with the file\'s own convention, as the CLI does', async () => {
    const c = await parseCapture(readBytes(demo));
    const r = await deriveSeries(c, 'angles:aircraft');
    expect(r.label).toMatch(/^aircraft angles, [XYZxyz]{3} \(the file's own\), deg$/);
    expect(r.columns).toHaveLength(3);
  });
});

describe('deriveSeries of a list of SPECs', () => {
  const same = (a, b) => Buffer.compare(Buffer.from(a.buffer, a.byteOffset, a.byteLength), Buffer.from(b.buffer, b.byteOffset, b.byteLength)) === 0;
  const skeleton = join(dataDir, 'measurement/walk_01_s_Walker.tsv');
  const skeletonSpecs = (c) => {
    const [hips, spine] = c.segments.map((s) => s.name);
    return [`velocity:${hips}`, `angvel:${hips}`, `acceleration:${hips}`, `relative:${hips}:${spine}`, `speed:${spine}:6`, `velocity:${hips}`];
  };
  for (const [name, path, specsOf] of [
    ['the demo', demo, specs6d],
    ['a 3D fixture', fixture3d, specs3d],
    ['a skeleton export', skeleton, skeletonSpecs],
  ]) {
    it(`gives, in order, each SPEC's own result to the bit, and the CLI's numbers, on ${name}`, async () => {
      const c = await parseCapture(readBytes(path));
      // Shuffled, with kinds of one point apart and a SPEC twice: what is shared is still each one's.
      const specs = specsOf(c);
      const list = [...specs.slice(1), specs[0], specs[2]].reverse();
      const results = await deriveSeries(c, list);
      expect(results.map((r) => r.spec)).toEqual(list);
      for (let i = 0; i < list.length; i++) {
        const alone = await deriveSeries(c, list[i]);
        expect(results[i].label).toBe(alone.label);
        expect(results[i].columns).toEqual(alone.columns);
        expect(results[i].warnings).toEqual(alone.warnings);
        expect(results[i].values.map((v, k) => same(v, alone.values[k]))).toEqual(alone.values.map(() => true));
      }
      if (path !== skeleton) {
        const cli = cliDerive(path, list);
        expect(cli.ok).toBe(true);
        expectSameAsCli(results, cli.rows);
      }
    });
  }

  it('rejects with BAD_SPEC naming the bad SPEC, and a TypeError for an entry that is not a string', async () => {
    const c = await parseCapture(readBytes(demo));
    await expect(deriveSeries(c, ['velocity:aircraft', 'angvel:nobody'])).rejects.toMatchObject({ code: 'BAD_SPEC', message: expect.stringContaining("'angvel:nobody'") });
    await expect(deriveSeries(c, ['velocity:aircraft', 'velocity:aircraft:200'])).rejects.toMatchObject({ code: 'BAD_SPEC', message: expect.stringContaining('200 Hz') });
    await expect(deriveSeries(c, ['velocity:aircraft', 7])).rejects.toBeInstanceOf(TypeError);
    expect(await deriveSeries(c, [])).toEqual([]);
  });

  it('keeps no input in the heap after a list: ten lists do not grow it', async () => {
    const module = await loadModule();
    const c = await parseCapture(readBytes(demo));
    const specs = specs6d(c);
    await deriveSeries(c, specs);
    const heap = module._heapBytes();
    for (let i = 0; i < 10; i++) await deriveSeries(c, specs);
    expect(module._heapBytes()).toBe(heap);
  });
});

describe('deriveSeries on the scalar build', () => {
  it('gives the same bits as the SIMD build (the analysis is compiled the same in both)', async () => {
    const validate = WebAssembly.validate;
    let scalar;
    WebAssembly.validate = () => false; // a browser that cannot compile SIMD
    try {
      const fresh = await import('../../web/lib/loader.js?derive-without-simd');
      expect(fresh.wasmBuild()).toMatchObject({ simd: false });
      scalar = await fresh.loadModule();
    } finally {
      WebAssembly.validate = validate;
    }
    const c = await parseCapture(readBytes(demo));
    for (const spec of specs6d(c)) {
      const a = await deriveSeries(c, spec);
      const b = deriveOn(scalar, c, spec);
      expect(b.columns).toEqual(a.columns);
      for (let i = 0; i < a.values.length; i++) expect(Buffer.compare(Buffer.from(b.values[i].buffer), Buffer.from(a.values[i].buffer))).toBe(0);
    }
  });
});

describe('deriveSeries rejects a bad SPEC', () => {
  const bad = [
    ['an unknown body', (a) => `angles:no such body`],
    ['an unknown SEQ', (a) => `angles:${a}:ABC`],
    ['a cutoff above Nyquist', (a) => `velocity:${a}:200`],
    ['an unknown kind', (a) => `jerk:${a}`],
    ['a bad frame', (a) => `angvel:${a}:sideways`],
  ];
  for (const [what, specOf] of bad) {
    it(`with BAD_SPEC and the CLI's sentence for ${what}`, async () => {
      const c = await parseCapture(readBytes(demo));
      const spec = specOf(c.bodies[1].name);
      const cli = cliDerive(demo, [spec]);
      expect(cli.ok).toBe(false);
      expect(cli.status).toBe(2);
      let error;
      try {
        await deriveSeries(c, spec);
      } catch (e) {
        error = e;
      }
      expect(error).toBeInstanceOf(CaptureError);
      expect(error.code).toBe('BAD_SPEC');
      expect(error.message).toBe(cli.message);
      expect(error.message).toContain(spec);
    });
  }

  it('names the valid sequences and bodies', async () => {
    const c = await parseCapture(readBytes(demo));
    await expect(deriveSeries(c, 'angles:aircraft:ABC')).rejects.toThrow(/'ABC'.*XYZ.*zyz/);
    await expect(deriveSeries(c, 'angvel:nobody')).rejects.toThrow(/'nobody'.*'gimbal', 'aircraft'/);
  });

  it('with a TypeError for a SPEC that is not a string', async () => {
    const c = await parseCapture(readBytes(fixture3d));
    await expect(deriveSeries(c, 3)).rejects.toBeInstanceOf(TypeError);
  });
});

describe('deriveSeries and the heap', () => {
  it('keeps no input in the heap: 20 derives do not grow it', async () => {
    const module = await loadModule();
    const c = await parseCapture(readBytes(demo));
    const specs = ['relative:gimbal:aircraft', 'velocity:aircraft:6', 'angvel:aircraft:local', 'angles:aircraft'];
    for (const s of specs) await deriveSeries(c, s);
    const heap = module._heapBytes();
    for (let i = 0; i < 20; i++) await deriveSeries(c, specs[i % specs.length]);
    expect(module._heapBytes()).toBe(heap);
  });

  it('returns arrays of its own, not views into the heap', async () => {
    const module = await loadModule();
    const c = await parseCapture(readBytes(demo));
    const r = await deriveSeries(c, 'velocity:aircraft');
    for (const v of r.values) expect(v.buffer.byteLength).toBe(v.byteLength); // a slice, not the heap
    expect(module._heapBytes()).toBeGreaterThan(r.values[0].byteLength);
    const copy = Float64Array.from(r.values[0]);
    await deriveSeries(c, 'distance:gimbal:aircraft');
    expect(Array.from(r.values[0])).toEqual(Array.from(copy));
  });
});
