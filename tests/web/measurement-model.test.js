// The viewer's model of a measurement (web/app/state/model.js measurementModel) over openCaptures on the
// walk_01 fixtures: files in the order given, the camera-rate time base, unique ids, and each
// file's sample at a time-base frame as expected.json's mapping (the generator's) says.
// Real wasm, in the calling thread.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { openCaptures, parseCapture } from '../../web/lib/index.js';
import { buildModel, measurementModel } from '../../web/app/state/model.js';
import { specFile } from '../../web/app/state/derived.js';
import { gapStarts, itemGaps } from '../../web/app/state/gaps.js';
import { dataDir } from './helpers.js';

const dir = join(dataDir, 'measurement');
const expected = JSON.parse(readFileSync(join(dir, 'expected.json'), 'utf8'));
// The analog file first: the time base is still the first camera-rate file (3D, 6D, skeleton).
const ORDER = ['walk_01_a.tsv', 'walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_f_1.tsv'];
const file = (name) => new File([readFileSync(join(dir, name))], name);

describe('buildModel on a measurement', () => {
  let set;
  let model;
  beforeAll(async () => {
    set = await openCaptures(ORDER.map(file));
    model = measurementModel(set, { name: set.name, source: null, sources: [] });
  });

  it('keeps the files in the order given, with the 3D file as the time base', () => {
    expect(model.files.map((f) => [f.name, f.kind, f.frequency, f.frames])).toEqual(
      ORDER.map((n) => [n, expected.files[n].kind, expected.files[n].frequency, expected.files[n].frames]),
    );
    expect(model.base).toBe(1);
    expect(model.capture).toBe(set.files[1].capture);
    expect(model.frames).toBe(expected.files['walk_01.tsv'].frames);
  });

  it('gives every item its file and a unique id; the time base keeps the ids of a single file', () => {
    const ids = model.items.map((it) => it.id);
    expect(new Set(ids).size).toBe(ids.length);
    const groupIds = model.groups.map((g) => g.id);
    expect(new Set(groupIds).size).toBe(groupIds.length);
    const names = (k) => model.items.filter((it) => it.file === k).map((it) => it.name);
    // A force file's one item is its plate (FORCE_PLATE_NAME); a skeleton's are its segments.
    const plateName = (n) => readFileSync(join(dir, n), 'utf8').match(/^FORCE_PLATE_NAME\t(.*)$/m)[1];
    ORDER.forEach((n, k) => expect(names(k)).toEqual(expected.files[n].kind === 'force' ? [plateName(n)] : expected.files[n].items));
    expect(model.items.find((it) => it.name === 'HeadFront').id).toBe('m0');
    expect(model.items.find((it) => it.name === 'Pelvis cluster').id).toBe('f2.b0');
    expect(model.items.find((it) => it.name === 'FP1 Fz').id).toBe('f0.c0');
    expect(model.items.find((it) => it.name === plateName(ORDER[3])).id).toBe('f3.p0');
    expect(model.groups.find((g) => g.item.name === 'FP1 Fz').id).toBe('f0.c0:values');
  });

  it("maps a time-base frame to each file's nearest sample as the generator does", () => {
    // Probe times that are camera frame times: the frame is the probe's camera index.
    const probes = expected.mapping.filter((p) => p.camera.clamped === null && Math.abs(p.time * 50 - Math.round(p.time * 50)) < 1e-9);
    expect(probes.length).toBeGreaterThanOrEqual(3);
    for (const p of probes) {
      const i = p.camera.index;
      expect(model.indexIn(1, i)).toBe(i);
      expect(model.indexIn(2, i)).toBe(i); // 6D: the same 50 Hz frames
      expect(model.indexIn(0, i)).toBe(p.analog.index);
      expect(model.indexIn(3, i)).toBe(p.analog.index); // force: 500 Hz as the analog file
    }
    // sampleAt: any time, nearest sample (expected.json's probes between frames too).
    for (const p of expected.mapping) expect(model.sampleAt(0, p.time)).toBe(p.analog.index);
  });

  it("finds the gaps of every file's items, in the time base's rows and in their own", () => {
    // The generator's gaps (make_measurement.py): LWristOut (3D, the time base) hidden at frames
    // 20-23, the Headband (6D, file 2) untracked at frames 33-34: each found in its own file.
    const gaps = itemGaps(model);
    const id = (name) => model.items.find((it) => it.name === name).id;
    expect(gaps.get(id('LWristOut'))).toEqual([{ start: 19, frames: 4 }]);
    expect(id('Headband')).toBe('f2.b1');
    expect(gaps.get('f2.b1')).toEqual([{ start: 32, frames: 2, own: { start: 32, frames: 2 } }]);
    expect(gaps.get(id('Pelvis cluster'))).toEqual([]);
    expect(gapStarts(model, model.items)).toEqual([19, 32]);
  });
});

describe('specFile: an emg SPEC of a measurement runs on its analog file', () => {
  it("finds the channel's file, not the time base, and derives there (500 Hz: the 450 Hz edge lowered)", async () => {
    const set = await openCaptures(ORDER.map(file));
    const model = measurementModel(set, { name: set.name, source: null, sources: [] });
    expect(model.base).toBe(1);
    expect(await specFile(model, 'emg:EMG L TA')).toBe(0);
    expect(await specFile(model, 'emg:EMG L GAS:rms:norm=peak')).toBe(0);
    const { deriveSeries } = await import('../../web/lib/index.js');
    const r = await deriveSeries(model.files[0].capture, 'emg:EMG L TA');
    expect(r.values[0]).toHaveLength(expected.files['walk_01_a.tsv'].frames);
    expect(r.warnings).toEqual(["EMG L TA: The band-pass's high edge 450 Hz is not below half the sampling rate (250 Hz): it was lowered to 237.5 Hz."]);
  });
});

describe('specFile: the file of a measurement a derived SPEC runs on', () => {
  let model;
  beforeAll(async () => {
    const names = ['walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_s_Walker.tsv'];
    const set = await openCaptures(names.map(file));
    model = measurementModel(set, { name: set.name, source: null, sources: [] });
  });

  it('is the file holding every item the SPEC names; other parts are options', async () => {
    expect(await specFile(model, 'velocity:HeadFront:6')).toBe(0);
    expect(await specFile(model, 'distance:HeadFront:Chest')).toBe(0);
    expect(await specFile(model, 'angvel:Headband:local')).toBe(1);
    expect(await specFile(model, 'relative:Pelvis cluster:Headband:ZYX')).toBe(1);
    expect(await specFile(model, 'velocity:LeftFoot')).toBe(2);
    // No name at all: the time base (deriveSeries then names what is unknown).
    expect(await specFile(model, 'velocity:Nobody')).toBe(0);
  });

  it("names, for an unknown item, the file the SPEC ran on and what the measurement's other files hold", async () => {
    const { deriveSeries } = await import('../../web/lib/index.js');
    const { inMeasurement } = await import('../../web/app/state/derived.js');
    const err = await deriveSeries(model.files[0].capture, 'velocity:FP1 Fz').catch((e) => e);
    expect(err.code).toBe('BAD_SPEC');
    expect(err.message).toMatch(/neither a body nor a marker of this file; its bodies are none/);
    const said = await inMeasurement(model, 0, err);
    expect(said.code).toBe('BAD_SPEC');
    expect(said.message).toMatch(/of this file \(walk_01\.tsv\); its bodies are none/);
    expect(said.message).toMatch(/ In this measurement, walk_01_6D\.tsv has the bodies 'Pelvis cluster', 'Headband'; walk_01_s_Walker\.tsv has the segments 'Hips', '[^']+', '[^']+', '[^']+', '[^']+', … \(21\)\.$/);
    // Another error, or a single file: unchanged.
    const other = new Error('x');
    expect(await inMeasurement(model, 0, other)).toBe(other);
  });

  it('refuses items of two files with a sentence naming them', async () => {
    await expect(specFile(model, 'distance:HeadFront:LeftFoot')).rejects.toThrow(/HeadFront \(walk_01\.tsv\), LeftFoot \(walk_01_s_Walker\.tsv\)/);
  });
});

describe('buildModel on one file', () => {
  it('is one file whose items keep their ids', async () => {
    const capture = await parseCapture(readFileSync(join(dir, 'walk_01_6D.tsv')));
    const model = buildModel(capture, { name: 'walk_01_6D.tsv', source: null });
    expect(model.files.map((f) => [f.name, f.kind, f.frames])).toEqual([['walk_01_6D.tsv', '6D', 50]]);
    expect(model.base).toBe(0);
    expect(model.items.map((it) => [it.id, it.file])).toEqual([['b0', 0], ['b1', 0]]);
    expect(model.indexIn(0, 17)).toBe(17);
  });
});

describe('derived series take the colour of the item they are about', () => {
  it('velocity:B and relative:A:B are drawn in B’s colour, distance:P:Q in the palette’s', async () => {
    const { deriveSeries } = await import('../../web/lib/index.js');
    const { derivedGroup, subjectColor } = await import('../../web/app/state/derived.js');
    const capture = await parseCapture(readFileSync(join(dir, 'walk_01_6D.tsv')));
    const model = buildModel(capture, { name: 'walk_01_6D.tsv', source: null });
    const [a, b] = model.items;
    expect(a.color).not.toBe(b.color);
    for (const spec of [`speed:${b.name}`, `velocity:${b.name}`, `relative:${a.name}:${b.name}`, `angles:${b.name}:ZYX`]) {
      expect(await subjectColor(model, 0, spec), spec).toBe(b.color);
      const r = Object.assign(await deriveSeries(capture, spec), { file: 0, color: await subjectColor(model, 0, spec) });
      // The first derived series (index 0) would be the palette's first colour, a's.
      expect(derivedGroup(r, 0).item.color, spec).toBe(b.color);
    }
    expect(derivedGroup(Object.assign(await deriveSeries(capture, `speed:${b.name}`), { color: b.color }), 0).series[0].color).toBe(b.color);
    expect(await subjectColor(model, 0, `distance:${a.name}:${b.name}`)).toBeUndefined();
    expect(await subjectColor(model, 0, 'velocity:nobody')).toBeUndefined();
  });
});
