// C3D files through the real wasm (web/lib parseCapture, openCaptures, measurementOf): found by
// their content, read into the markers' capture with the other parts (ROTATION bodies, analog,
// force plates) beside it, the same values from every processor type, one measurement with the
// parts named as QTM's TSV exports, the C3D reader's errors as CaptureErrors, and a C3D opened with
// the TSVs of the same trial: one measurement, and where the two disagree (c3dAgreement).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { CaptureError, c3dAgreement, measurementOf, openCaptures, parseCapture } from '../../web/lib/index.js';
import { dataDir } from './helpers.js';

const c3d = (rel) => new Uint8Array(readFileSync(join(dataDir, 'c3d', rel)));
const expected = JSON.parse(readFileSync(join(dataDir, 'c3d/generated/expected.json'), 'utf8'));
const key = (capture, name) => capture.metadata.keys.find((k) => k.key === name)?.values;

describe('parseCapture on a C3D', () => {
  it('gives the markers with the bodies, analog and force plates as parts', async () => {
    const c = await parseCapture(c3d('generated/gen-intel-int.c3d'));
    expect(c.kind).toBe('3D');
    expect(c.frame.length).toBe(20);
    expect(c.markers.map((m) => m.name)).toEqual(['LHEE', 'RHEE', 'SACR']);
    expect(c.markers[0].x[0]).toBe(100); // 40 counts of 0.25 cm
    expect(c.markers[1].tracked[3]).toBe(0);
    expect(Number.isNaN(c.markers[1].x[3])).toBe(true);
    expect(c.events.map((e) => [e.name, e.frame])).toEqual([['Left Foot Strike', 6], ['Right Foot Off', 13], ['Start', 16]]);
    expect(key(c, 'C3D_POINT_UNITS')).toEqual(['cm, converted to mm']);
    expect(key(c, 'SUBJECTS:NAMES')).toEqual(['Test Subject']);
    expect(c.parts.map((p) => p.suffix)).toEqual(['_6D', '_a', '_f_1', '_f_2', '_f_3']);
    const [bodies, analog, ...plates] = c.parts.map((p) => p.capture);
    expect(bodies.kind).toBe('6D');
    expect(bodies.bodies.map((b) => b.name)).toEqual(['pelvis', 'thigh']);
    expect(bodies.bodies[0].angles.values[2][10]).toBeCloseTo(10, 4); // yaw
    expect(bodies.bodies[1].tracked[5]).toBe(0);
    expect(analog.kind).toBe('analog');
    expect(analog.time.length).toBe(80);
    expect(analog.channels[20].values[3]).toBe(-11); // EMG: (3 - 25) x 0.5
    plates.forEach((p, i) => {
      const plate = p.forcePlates[0];
      expect(p.kind).toBe('force');
      expect(plate.coordinates).toBe('lab');
      const at = (k) => p.channels[k].values[7];
      expect(plate.force.map(at)).toEqual(expected.plates[i].force.map((v) => expect.closeTo(v, 4)));
      expect(plate.cop.map(at)).toEqual(expected.plates[i].cop.map((v) => expect.closeTo(v, 3)));
    });
  });

  it('reads the same values from the Intel, DEC and MIPS encodings of c3d.org sample_01', async () => {
    const [pi, vi, si] = await Promise.all(['Eb015pi.c3d', 'Eb015vi.c3d', 'Eb015si.c3d'].map((f) => parseCapture(c3d(`sample_01/${f}`))));
    expect(pi.markers.length).toBe(26);
    expect(pi.frame.length).toBe(450);
    for (const other of [vi, si]) {
      pi.markers.forEach((m, k) => {
        expect(other.markers[k].x).toEqual(m.x);
        expect(other.markers[k].z).toEqual(m.z);
      });
      const a = pi.parts.find((p) => p.suffix === '_a').capture;
      const b = other.parts.find((p) => p.suffix === '_a').capture;
      expect(b.channels.map((ch) => ch.values)).toEqual(a.channels.map((ch) => ch.values));
    }
  });

  it("gives the C3D reader's error with its byte offset", async () => {
    const bytes = c3d('generated/gen-intel-int.c3d');
    bytes[512 + 3] = 90; // the processor type
    const error = await parseCapture(bytes).catch((e) => e);
    expect(error).toBeInstanceOf(CaptureError);
    expect(error.code).toBe('CORRUPT');
    expect(error.offset).toBe(515);
    expect(error.message).toMatch(/processor type is 90/);
  });
});

describe('a C3D as a measurement', () => {
  it('opens as one measurement of its parts, named as QTM names its TSV exports', async () => {
    const m = await openCaptures([new File([c3d('generated/gen-mips-float.c3d')], 'gen-mips-float.c3d')]);
    expect(m.files.map((f) => f.name)).toEqual(['gen-mips-float.c3d', 'gen-mips-float_6D.c3d', 'gen-mips-float_a.c3d',
      'gen-mips-float_f_1.c3d', 'gen-mips-float_f_2.c3d', 'gen-mips-float_f_3.c3d']);
    expect(m.files.map((f) => f.kind)).toEqual(['3D', '6D', 'analog', 'force', 'force', 'force']);
    expect(m.files.every((f) => f.input === 0 && f.baseName === 'gen-mips-float')).toBe(true);
    expect(m.groups).toEqual([[0, 1, 2, 3, 4, 5]]);
    expect(m.files[0].capture.parts).toBeUndefined();
    // The analog part's sample nearest 0.1 s: frame 11's first sample.
    expect(m.samplesAt(0.1)[2]).toMatchObject({ index: 40, time: 0.1 });
  });

  it('measurementOf gives the same measurement from a capture already parsed', async () => {
    const capture = await parseCapture(c3d('generated/gen-dec-int.c3d'));
    const m = measurementOf('trial.c3d', capture);
    expect(m.name).toBe('trial');
    expect(m.files.map((f) => f.name)).toEqual(['trial.c3d', 'trial_6D.c3d', 'trial_a.c3d', 'trial_f_1.c3d', 'trial_f_2.c3d', 'trial_f_3.c3d']);
  });
});

// walk_01.c3d is written from tests/data/measurement's walk_01 TSVs (make_c3d.py): the pair of a
// trial exported both ways.
const walk = (name) => ({ name, source: new Uint8Array(readFileSync(join(dataDir, 'measurement', name))) });
const walkC3d = () => ({ name: 'walk_01.c3d', source: c3d('generated/walk_01.c3d') });
const text = (s) => new TextEncoder().encode(s);

describe('a C3D with the TSV exports of the same trial', () => {
  it('opens as one measurement; they agree but for the moments\' unit and the plates\' coordinates', async () => {
    const m = await openCaptures([walkC3d(), ...['walk_01.tsv', 'walk_01_a.tsv', 'walk_01_f_1.tsv', 'walk_01_f_2.tsv'].map(walk)]);
    expect(m.groups).toEqual([[0, 1, 2, 3, 4, 5, 6, 7]]);
    expect(m.notices).toEqual([]);
    // The same trial: plate 1's vertical force at 0.4 s, the C3D's in the lab (z up), the TSV's in
    // the plate's axes (z down).
    const [c3dPlate, tsvPlate] = ['walk_01_f_1.c3d', 'walk_01_f_1.tsv'].map((n) => m.files.find((f) => f.name === n).capture);
    expect(c3dPlate.channels[2].values[200]).toBeCloseTo(-tsvPlate.channels[2].values[200], 3);
    const force = [{ what: 'Moment unit', c3d: 'Nmm (read as N·m)', tsv: 'N·m' }, { what: 'Coordinates', c3d: 'lab', tsv: 'local' }];
    expect(c3dAgreement(m.files)).toEqual([
      { c3d: 'walk_01.c3d', tsv: 'walk_01.tsv', kind: '3D', rows: [] },
      { c3d: 'walk_01_a.c3d', tsv: 'walk_01_a.tsv', kind: 'analog', rows: [] },
      { c3d: 'walk_01_f_1.c3d', tsv: 'walk_01_f_1.tsv', kind: 'force', rows: force },
      { c3d: 'walk_01_f_2.c3d', tsv: 'walk_01_f_2.tsv', kind: 'force', rows: force },
    ]);
  });

  it('lists where they disagree: frames, time span, event times, events of one only, rates', async () => {
    // The TSVs of another export: the last 5 frames cut, RHS moved two frames, LTO added; plate 1
    // said at 1000 Hz.
    const lines = new TextDecoder().decode(walk('walk_01.tsv').source).split('\r\n');
    const cut = lines.slice(0, -6).concat(['']).join('\r\n').replace('NO_OF_FRAMES\t50', 'NO_OF_FRAMES\t45')
      .replace('EVENT\tRHS\t31\t0.60000', 'EVENT\tRHS\t33\t0.64000\r\nEVENT\tLTO\t20\t0.38000');
    const plate = new TextDecoder().decode(walk('walk_01_f_1.tsv').source).replace('FREQUENCY\t500.000000', 'FREQUENCY\t1000.000000');
    const m = await openCaptures([walkC3d(), { name: 'walk_01.tsv', source: text(cut) }, { name: 'walk_01_f_1.tsv', source: text(plate) }]);
    const [markers, force] = c3dAgreement(m.files);
    expect(markers.rows).toEqual([
      { what: 'Frames', c3d: '50', tsv: '45' },
      { what: 'Time', c3d: '0.000 – 0.980 s', tsv: '0.000 – 0.880 s' },
      { what: 'Event', c3d: 'not in the file', tsv: 'LTO at 0.380 s' },
      { what: 'Event time', c3d: 'Right Foot Strike at 0.600 s', tsv: 'RHS at 0.640 s' },
    ]);
    expect(force.rows[0]).toEqual({ what: 'Rate', c3d: '500 Hz', tsv: '1000 Hz' });
  });

  it("says a C3D's position unit, and its events the TSV does not have", async () => {
    // A 3D TSV of gen-intel-int's 20 frames at 100 Hz with one of its three events (the C3D: cm).
    const rows = Array.from({ length: 20 }, (_, i) => `${i + 1}\t${(i / 100).toFixed(5)}\t1.0\t2.0\t3.0`);
    const tsv = ['NO_OF_FRAMES\t20', 'NO_OF_CAMERAS\t1', 'NO_OF_MARKERS\t1', 'FREQUENCY\t100', 'NO_OF_ANALOG\t0',
      'ANALOG_FREQUENCY\t0', 'DESCRIPTION\t--', 'TIME_STAMP\t2026-01-01, 10:00:00.000\t1.0', 'DATA_INCLUDED\t3D',
      'MARKER_NAMES\tLHEE', 'EVENT\tLHS\t6\t0.05000', 'Frame\tTime\tLHEE X\tLHEE Y\tLHEE Z', ...rows, ''].join('\n');
    const m = await openCaptures([{ name: 'gen.c3d', source: c3d('generated/gen-intel-int.c3d') }, { name: 'gen.tsv', source: text(tsv) }]);
    expect(c3dAgreement(m.files)).toEqual([{ c3d: 'gen.c3d', tsv: 'gen.tsv', kind: '3D', rows: [
      { what: 'Event', c3d: 'Right Foot Off at 0.120 s', tsv: 'not in the file' },
      { what: 'Event', c3d: 'Start at 0.150 s', tsv: 'not in the file' },
      { what: 'Position unit', c3d: 'cm (read as mm)', tsv: 'mm' },
    ] }]);
  });
});

// The benchmark (bench/c3d/core.js) compares readers on the same data: its C3D and its TSV must
// hold the same numbers, and its plain DataView loop must read what the C3D reader reads.
describe("the C3D benchmark's data", () => {
  it('gives the same markers from its C3D, its TSV and its DataView loop', async () => {
    const { dataViewRead, synthC3d, synthTsv } = await import('../../bench/c3d/core.js');
    const bytes = synthC3d(300);
    const [fromC3d, fromTsv] = await Promise.all([parseCapture(bytes), parseCapture(synthTsv(300))]);
    const plain = dataViewRead(bytes);
    expect(fromC3d.markers.length).toBe(100);
    expect(fromC3d.frame.length).toBe(300);
    expect(fromC3d.warnings).toEqual([]);
    fromC3d.markers.forEach((m, p) => {
      for (const k of ['x', 'y', 'z']) {
        expect(fromTsv.markers[p][k]).toEqual(m[k]);
        expect(plain.markers[p][k]).toEqual(m[k]);
      }
    });
    expect(Array.from(plain.time)).toEqual(Array.from(fromC3d.time));
  });
});
