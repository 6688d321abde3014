// EMG through the real wasm: the emg SPEC of deriveSeries on the synthetic analog export
// (tests/data/emg/emg_01_a.tsv) against SciPy's envelope and RMS (golden/analysis/emg.json,
// scripts/make-emg-golden.py) within 1e-9 of the peak, as the C++ tests hold them; emgOnsets
// against numpy's onsets, of the side the channel's name says; welchSpectrum against scipy.signal.welch; the sentences for a channel
// that is not there and a cutoff above Nyquist.
import { join } from 'node:path';
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { deriveSeries, emgOnsets, parseCapture, welchSpectrum } from '../../web/lib/index.js';
import { deriveOn } from '../../web/lib/derive.js';
import { dataDir, readBytes } from './helpers.js';

const golden = JSON.parse(readFileSync(join(dataDir, 'golden/analysis/emg.json'), 'utf8'));
let capture;
beforeAll(async () => {
  capture = await parseCapture(readBytes(join(dataDir, 'emg/emg_01_a.tsv')));
}, 60_000);

function expectClose(got, want, what) {
  expect(got.length, what).toBe(want.length);
  const peak = Math.max(...want.map(Math.abs));
  let worst = 0;
  for (let i = 0; i < want.length; i++) worst = Math.max(worst, Math.abs(got[i] - want[i]));
  expect(worst, what).toBeLessThanOrEqual(1e-9 * peak);
}

describe('emg SPEC', () => {
  it("gives SciPy's envelope and numpy's RMS of an analog channel, the channel named as an item", async () => {
    const [env, rms] = await deriveSeries(capture, ['emg:EMG R VL', { kind: 'emg', items: ['EMG R VL'], options: { signal: 'rms', norm: 'peak' } }]);
    expect(env.kind).toBe('emg');
    expect(env.items).toEqual([{ role: 'channel', name: 'EMG R VL', type: 'channel' }]);
    expect(env.label).toBe('EMG R VL envelope, band-pass 20\u2013450 Hz, low-pass 6 Hz');
    expect(env.columnInfo).toEqual([{ component: 'envelope', part: 'emg', unit: '' }]);
    expectClose(env.values[0], golden.channels['EMG R VL'].envelope, 'envelope');
    expect(rms.spec).toBe('emg:EMG R VL:rms:norm=peak');
    expect(rms.columnInfo[0].unit).toBe('%');
    const r = golden.channels['EMG R VL'].rms;
    const peak = Math.max(...r);
    expectClose(rms.values[0], r.map((v) => (v / peak) * 100), 'rms % of peak');
  });

  // The SIMD module once gave a wrong band-pass (clang's SLP vectorizer, emg.cpp run2): both
  // builds, to the bit.
  it('gives the same bits in the scalar build as in the SIMD build', async () => {
    const validate = WebAssembly.validate;
    let scalar;
    WebAssembly.validate = () => false; // a browser that cannot compile SIMD
    try {
      const fresh = await import('../../web/lib/loader.js?emg-without-simd');
      expect(fresh.wasmBuild()).toMatchObject({ simd: false });
      scalar = await fresh.loadModule();
    } finally {
      WebAssembly.validate = validate;
    }
    for (const spec of ['emg:EMG R VL', 'emg:EMG R VL:rms', 'emg:EMG R BF:filtered:band=10-300']) {
      const [a] = await deriveSeries(capture, [spec]);
      const b = deriveOn(scalar, capture, spec);
      expect(Buffer.compare(Buffer.from(b.values[0].buffer), Buffer.from(a.values[0].buffer)), spec).toBe(0);
    }
  });

  it('says which channel is not there, and a band-pass edge above Nyquist', async () => {
    await expect(deriveSeries(capture, 'emg:EMG L TA')).rejects.toMatchObject({
      code: 'BAD_SPEC',
      reason: 'UNKNOWN_CHANNEL',
      message: "The SPEC 'emg:EMG L TA' names the channel 'EMG L TA', which this file does not have; its channels are 'EMG R VL', 'EMG R BF', 'Sync'.",
    });
    await expect(deriveSeries(capture, 'emg:EMG R VL:band=20-1200')).rejects.toMatchObject({ reason: 'CUTOFF_TOO_HIGH' });
  });
});

describe('emgOnsets', () => {
  it("finds numpy's onsets and offsets on each channel's envelope", async () => {
    for (const [name, g] of Object.entries(golden.channels)) {
      const [env] = await deriveSeries(capture, [`emg:${name}`]);
      const r = await emgOnsets(env.values[0], capture.time, { name });
      expect(r.error).toBeNull();
      expect(Math.abs(r.threshold - g.onsets.threshold)).toBeLessThan(1e-9 * g.onsets.threshold);
      expect(r.baselineFrom).toBe(g.onsets.baseline[0]);
      expect(r.events.map((e) => [e.name, e.frame, e.source])).toEqual(g.onsets.events.map(([kind, k]) => [`${name} ${kind}`, k + 1, 'detected']));
      expect(r.events.every((e) => e.context === 'Right'), `${name}: the side its name says`).toBe(true);
    }
    await expect(emgOnsets(new Float64Array(3), new Float64Array(2))).rejects.toThrow(TypeError);
  });
});

describe('welchSpectrum', () => {
  it('is scipy.signal.welch with its defaults, with the mean and median frequency', async () => {
    const values = capture.channels.find((c) => c.name === 'EMG R VL').values;
    for (const g of [golden.welch, golden.welch_short]) {
      const [begin, end] = g.range;
      const s = await welchSpectrum(values, { rate: capture.metadata.frequency, begin, end });
      expect(s.error).toBeNull();
      expect(Array.from(s.frequency)).toEqual(g.frequency);
      expectClose(s.power, g.power, 'power');
      expect(Math.abs(s.meanFrequency - g.mean)).toBeLessThan(1e-9);
      expect(s.medianFrequency).toBe(g.median);
    }
    const gap = values.slice(0, 600);
    gap[300] = NaN;
    const bad = await welchSpectrum(gap, { rate: 2000 });
    expect(bad.error).toBe('The range holds a gap (a sample with no value): choose a range without one for the spectrum.');
    expect(bad.power).toHaveLength(0);
  });
});
