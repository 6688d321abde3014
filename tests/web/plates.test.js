// plateContacts on the real wasm against numpy (tests/data/golden/analysis/plates.json, written by
// scripts/make-plates-golden.py) and the native CLI (`sixdof contacts`): the running trial's two
// plates in lab coordinates (the Right one's 29 contacts, their figures, free moment and the
// resultant), the SPECs grf and freemoment on the same numbers (and the file of a measurement they
// run on), the synthetic plate in local coordinates (z down) giving back the foot's free
// moment and load with their signs, a standing body weight, and the sentences for bad input.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { deriveSeries, openCaptures, parseCapture, plateContacts } from '../../web/lib/index.js';
import { measurementModel } from '../../web/app/state/model.js';
import { specFile } from '../../web/app/state/derived.js';
import { cliPath, dataDir, readBytes } from './helpers.js';

const golden = JSON.parse(readFileSync(join(dataDir, 'golden/analysis/plates.json'), 'utf8'));
const base = join(dataDir, 'samples/qtm-running-JDX_S999_run_0021');
const files = [`${base}_f_1.tsv`, `${base}_f_2.tsv`];
const localFile = join(dataDir, 'plates/synthetic-local-plate_f_1.tsv');
let running;
let local;
beforeAll(async () => {
  running = await Promise.all(files.map((f) => parseCapture(readBytes(f))));
  local = await parseCapture(readBytes(localFile));
}, 60_000);

const near = (got, want, what) => {
  if (want === null) expect(Number.isNaN(got), what).toBe(true);
  else expect(Math.abs(got - want), `${what}: ${got} vs ${want}`).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(want)));
};
const FIGURES = [
  ['start', 'start'], ['end', 'end'], ['duration', 'duration'], ['peak', 'peak'], ['peakBW', 'peak_bw'],
  ['timeToPeak', 'time_to_peak'], ['impulse', 'impulse'], ['firstPeak', 'first_peak'], ['firstPeakTime', 'first_peak_time'],
  ['loadingRate', 'loading_rate'], ['loadingRateMax', 'loading_rate_max'], ['loadingRateBW', 'loading_rate_bw'],
  ['loadingRateMaxBW', 'loading_rate_max_bw'],
];

function expectGolden(r, g) {
  const every = golden.every;
  r.plates.forEach((p, i) => {
    const w = g.plates[i];
    expect(p.name).toBe(w.name);
    expect(p.sign).toBe(w.sign);
    w.baseline.force.forEach((v, k) => near(p.baseline.force[k], v, `${p.name} baseline F${k}`));
    w.baseline.moment.forEach((v, k) => near(p.baseline.moment[k], v, `${p.name} baseline M${k}`));
    expect(p.contacts.length).toBe(w.contacts.length);
    p.contacts.forEach((c, j) => {
      expect([c.on, c.off]).toEqual([w.contacts[j].on, w.contacts[j].off]);
      for (const [js, py] of FIGURES) near(c[js], w.contacts[j][py] ?? null, `${p.name} contact ${j} ${js}`);
    });
    const tz = p.freeMoment.values;
    expect(Math.ceil(tz.length / every)).toBe(w.free_moment.tz.length);
    w.free_moment.tz.forEach((v, k) => {
      if (v === null) expect(Number.isNaN(tz[k * every]), `Tz ${k * every}`).toBe(true);
      else expect(Math.abs(tz[k * every] - v), `Tz ${k * every}`).toBeLessThan(1e-6);
    });
  });
  for (let j = 0; j < 3; j++) g.resultant.force[j].forEach((v, k) => near(r.resultant.force[j][k * every], v, `resultant F${j}`));
  for (let j = 0; j < 2; j++) g.resultant.cop[j].forEach((v, k) => near(r.resultant.cop[j][k * every], v, `resultant COP${j}`));
}

describe('plateContacts', () => {
  it("gives numpy's figures, free moment and resultant for the running trial, and the CLI's table", async () => {
    const r = await plateContacts(running, { mass: 70 });
    expect(r.weight).toBeCloseTo(70 * 9.80665, 9);
    expect(r.plates.map((p) => [p.file, p.name, p.contacts.length])).toEqual([[0, 'Left', 0], [1, 'Right', 29]]);
    expect(r.plates[0].error).toMatch(/^The plate 'Left': no load exceeds the threshold of 20 N above its baseline/);
    expect(r.resultant.error).toBe(null);
    expectGolden(r, golden.running);
    const csv = execFileSync(cliPath, ['contacts', ...files, '--mass', '70'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] })
      .trim().split('\n').slice(1).map((l) => l.split(','));
    expect(csv.length).toBe(29);
    r.plates[1].contacts.forEach((c, i) => {
      expect([c.start, c.end, c.peak, c.impulse, c.loadingRate, c.loadingRateMax]).toEqual(
        [3, 4, 6, 9, 12, 13].map((k) => Number(csv[i][k])),
      );
    });
  });

  it("gives the foot's free moment, load and COP back from a local plate with z down, and a standing weight", async () => {
    const r = await plateContacts(local, { standing: golden.synthetic.truth.standing });
    expect(r.weight).toBeCloseTo(700, 6);
    expect(r.plates[0].sign).toBe(1); // a load reads positive in local axes
    expectGolden(r, golden.synthetic);
    const truth = golden.synthetic.truth;
    const tz = r.plates[0].freeMoment.values;
    let loaded = 0;
    truth.tz.forEach((v, k) => {
      const i = k * golden.every;
      if (Number.isNaN(tz[i])) return;
      loaded++;
      expect(tz[i]).toBeCloseTo(v, 6);
      expect(r.resultant.force[2][i]).toBeCloseTo(truth.grf[2][i / golden.every], 6);
      expect(r.resultant.cop[1][i]).toBeCloseTo(truth.cop[1][i / golden.every], 6);
    });
    expect(loaded).toBeGreaterThan(100);
    r.plates[0].freeMoment.origin.forEach((v, k) => expect(v).toBeCloseTo(truth.origin[k], 6));
  });

  it('says what is wrong: a threshold above every load, a plate without moments, bad options', async () => {
    const high = await plateContacts(running[1], { threshold: 5000 });
    expect(high.plates[0].contacts).toEqual([]);
    expect(high.plates[0].error).toMatch(/no sample rises more than the threshold of 5000 N above its baseline \(15\.5 N\); the highest load is 20\d\d\.\d N/);
    const noMoments = { ...running[1], forcePlates: running[1].forcePlates.map((p) => ({ ...p, moment: [-1, -1, -1] })) };
    const m = await plateContacts(noMoments);
    expect(m.plates[0].contacts.length).toBe(29);
    expect(m.plates[0].freeMoment.values).toBe(null);
    expect(m.plates[0].freeMoment.error).toMatch(/has no Moment_X, Moment_Y, Moment_Z column: the free moment needs/);
    const windowed = await plateContacts(running[1], { baseline: [100, 101] });
    expect(windowed.plates[0].error).toBe("The plate 'Right' has no sample in the baseline window 100 to 101 s.");
    await expect(plateContacts(running, { baseline: [2, 1] })).rejects.toThrow(TypeError);
    await expect(plateContacts(running, { mass: 70, standing: [0, 1] })).rejects.toThrow(TypeError);
    const apart = await plateContacts([running[1], local]);
    expect(apart.resultant.error).toMatch(/do not share one time base \(23840 and 4000 samples\)/);
  });

  it('derives grf:PLATE and freemoment:PLATE on the file of a measurement that holds the plate, as plateContacts and the CLI', async () => {
    const names = ['qtm-running-JDX_S999_run_0021.tsv', 'qtm-running-JDX_S999_run_0021_f_1.tsv', 'qtm-running-JDX_S999_run_0021_f_2.tsv'];
    const set = await openCaptures(names.map((n) => new File([readFileSync(join(dataDir, 'samples', n))], n)));
    const model = measurementModel(set, { name: set.name, source: null, sources: [] });
    const at = await specFile(model, 'freemoment:Right');
    expect(model.files[at].name).toBe(names[2]);
    expect(model.files[await specFile(model, 'grf:Left:70')].name).toBe(names[1]);
    const [tz, grf] = await deriveSeries(model.files[at].capture, ['freemoment:Right', 'grf:Right:70']);
    expect(tz.items).toEqual([{ role: 'plate', name: 'Right', type: 'plate' }]);
    expect(tz.columnInfo?.[0]?.unit ?? tz.parts[0].unit).toBe('N\u00b7m');
    const r = await plateContacts(model.files[at].capture);
    expect(Buffer.from(tz.values[0].buffer).equals(Buffer.from(r.plates[0].freeMoment.values.buffer))).toBe(true);
    expect(grf.parts[0].unit).toBe('BW');
    const csv = execFileSync(cliPath, ['derive', files[1], 'grf:Right:70'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'], maxBuffer: 1 << 26 })
      .trim().split('\n').slice(1);
    for (let k = 0; k < csv.length; k += 101) expect(grf.values[2][k]).toBe(Number(csv[k].split(',')[4]));
    const bad = await deriveSeries(model.files[at].capture, 'freemoment:Left').catch((e) => e);
    expect([bad.code, bad.reason]).toEqual(['BAD_SPEC', 'UNKNOWN_PLATE']);
  });
});
