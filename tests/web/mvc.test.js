// The MVC normalisation (web/app/state/mvc.js, the emg SPEC's peak= and mvc=) on the real wasm:
// an MVC trial's peak of the same signal (here the synthetic trial itself, whose envelope is
// SciPy's: tests/data/golden/analysis/emg.json), the trial in % of it with "% MVC" and the file in
// its label and unit, and the sentences for an MVC file without the channel and an mvc= without
// its peak.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { deriveSeries, parseCapture } from '../../web/lib/index.js';
import { mvcPeak } from '../../web/app/state/mvc.js';
import { dataDir, readBytes } from './helpers.js';

const golden = JSON.parse(readFileSync(join(dataDir, 'golden/analysis/emg.json'), 'utf8'));
const file = (name) => new File([readFileSync(join(dataDir, 'emg', name))], name);

describe('% MVC from another file', () => {
  it("takes the MVC trial's peak of the same envelope and gives the trial in % of it, naming the file", async () => {
    const { peak, name } = await mvcPeak(file('emg_01_a.tsv'), 'emg:EMG R VL');
    expect(name).toBe('emg_01_a.tsv');
    expect(Math.abs(peak - Math.max(...golden.channels['EMG R VL'].envelope))).toBeLessThan(1e-9 * peak);
    const trial = await parseCapture(readBytes(join(dataDir, 'emg/emg_01_a.tsv')));
    const r = await deriveSeries(trial, `emg:EMG R VL:peak=${peak}:mvc=${name}`);
    expect(r.columnInfo[0].unit).toBe('% MVC');
    expect(r.label).toMatch(/^EMG R VL envelope, band-pass 20\u2013450 Hz, low-pass 6 Hz, % MVC \(peak 0\.\d+ in emg_01_a\.tsv\)$/);
    expect(Math.abs(Math.max(...r.values[0]) - 100)).toBeLessThan(1e-9);
  });

  it('says the MVC file has no such channel, and that mvc= needs its peak', async () => {
    await expect(mvcPeak(file('emg_02_a.tsv'), 'emg:EMG R VL')).rejects.toMatchObject({ reason: 'UNKNOWN_CHANNEL', message: expect.stringMatching(/'EMG R VL'.*emg_02_a\.tsv|emg_02_a\.tsv.*'EMG R VL'/) });
    const trial = await parseCapture(readBytes(join(dataDir, 'emg/emg_01_a.tsv')));
    await expect(deriveSeries(trial, 'emg:EMG R VL:mvc=mvc.tsv')).rejects.toMatchObject({
      reason: 'BAD_FORM',
      message: "The SPEC 'emg:EMG R VL:mvc=mvc.tsv' names an MVC trial (mvc=) but not its peak: give peak= with it.",
    });
  });
});
