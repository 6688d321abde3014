// C3D files through the real wasm (web/lib parseCapture, openCaptures, measurementOf): found by
// their content, read into the markers' capture with the other parts (ROTATION bodies, analog,
// force plates) beside it, the same values from every processor type, one measurement with the
// parts named as QTM's TSV exports, and the C3D reader's errors as CaptureErrors.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { CaptureError, measurementOf, openCaptures, parseCapture } from '../../web/lib/index.js';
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
