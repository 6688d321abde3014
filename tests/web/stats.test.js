// seriesStatistics (web/lib/derive.js, the C++ statistics in the real wasm) against NumPy's numbers
// (tests/data/golden/analysis/stats.json, written by scripts/make-analysis-golden.py), and its
// answers for empty ranges and bad arguments.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { seriesStatistics } from '../../web/lib/index.js';
import { dataDir } from './helpers.js';

const golden = JSON.parse(readFileSync(join(dataDir, 'golden/analysis/stats.json'), 'utf8'));
const time = Float64Array.from(golden.time);
const series = Object.fromEntries(
  Object.entries(golden.series).map(([k, v]) => [k, Float64Array.from(v, (x) => x ?? NaN)]),
);
const KEYS = ['count', 'min', 'max', 'range', 'mean', 'sd', 'rms', 'timeOfMin', 'timeOfMax', 'trackedShare', 'longestGap', 'longestGapSeconds'];

function close(actual, expected, key) {
  if (expected === undefined) return expect(actual, key).toBeNaN();
  expect(Number.isFinite(actual), key).toBe(true);
  const tolerance = 1e-9 * Math.max(1, Math.abs(expected));
  expect(Math.abs(actual - expected), `${key}: ${actual} vs ${expected}`).toBeLessThanOrEqual(tolerance);
}

describe('seriesStatistics', () => {
  it('agrees with NumPy on every golden series and range', async () => {
    expect(golden.cases.length).toBeGreaterThan(10);
    for (const c of golden.cases) {
      const [s] = await seriesStatistics(series[c.series], time, { begin: c.begin, end: c.end });
      for (const key of KEYS) close(s[key], c.stats[key], `${c.series}[${c.begin}, ${c.end}) ${key}`);
    }
  });

  it('answers every column of one call, and the whole series by default', async () => {
    const all = await seriesStatistics([series.a, series.b, series.c], time);
    const whole = golden.cases.filter((c) => c.begin === 0 && c.end === time.length);
    expect(all).toHaveLength(3);
    for (const [i, name] of ['a', 'b', 'c'].entries()) {
      const c = whole.find((w) => w.series === name);
      for (const key of KEYS) close(all[i][key], c.stats[key], `${name} ${key}`);
    }
  });

  it('gives NaN times without a time base, and nothing defined for an empty or reversed range', async () => {
    const [s] = await seriesStatistics(series.a, null, { begin: 0, end: 50 });
    expect(s.count).toBe(50);
    expect(s.timeOfMin).toBeNaN();
    const [empty] = await seriesStatistics(series.a, time, { begin: 70, end: 20 });
    expect(empty.count).toBe(0);
    expect(empty.mean).toBeNaN();
    expect(empty.trackedShare).toBe(0);
    const [clamped] = await seriesStatistics(series.a, time, { begin: -5, end: 1e12 });
    expect(clamped.count).toBe(golden.cases.find((c) => c.series === 'a' && c.end === time.length).stats.count);
  });

  it('rejects columns that are not Float64Arrays of one length', async () => {
    await expect(seriesStatistics([series.a, new Float64Array(3)], time)).rejects.toThrow(TypeError);
    await expect(seriesStatistics([[1, 2, 3]], null)).rejects.toThrow(TypeError);
    await expect(seriesStatistics(series.a, new Float64Array(2))).rejects.toThrow(TypeError);
  });
});
