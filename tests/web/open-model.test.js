// openModel (web/app/state/open-model.js), the one way the page and the comparison go from a
// source to a model, on the walk_01 measurement fixtures: a File is a one-file measurement, an
// array one measurement whatever its first file, and the model says what main.js used to work
// out (the time base, a 3D view or none, the name). Real wasm, in the calling thread.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { CaptureError, openCaptures } from '../../web/lib/index.js';
import { measurementModel } from '../../web/app/state/model.js';
import { openModel } from '../../web/app/state/open-model.js';
import { dataDir } from './helpers.js';

const dir = join(dataDir, 'measurement');
const file = (name) => new File([readFileSync(join(dir, name))], name.split('/').pop());

describe('openModel', () => {
  it('opens a File as a measurement of one file, its own time base', async () => {
    const source = file('walk_01_6D.tsv');
    const model = await openModel(source);
    expect([model.name, model.base, model.files.length, model.has3d]).toEqual(['walk_01_6D.tsv', 0, 1, true]);
    expect(model.source).toEqual({ name: 'walk_01_6D.tsv', source });
    expect(model.files[0].source).toBe(model.source);
    expect(model.notices).toEqual([]);
    expect(model.items.map((it) => it.id)).toEqual(['b0', 'b1']);
  });

  it('says a file of analog channels alone has nothing to draw in 3D', async () => {
    const model = await openModel(file('walk_01_a.tsv'));
    expect(model.has3d).toBe(false);
    expect(model.items.every((it) => it.type === 'channel')).toBe(true);
  });

  it('opens an array as one measurement: the camera-rate file is the time base wherever it comes', async () => {
    const names = ['walk_01_a.tsv', 'walk_01_f_1.tsv', 'walk_01_6D.tsv', 'walk_01.tsv'];
    const list = names.map(file);
    const model = await openModel(list);
    expect([model.name, model.base, model.files.map((f) => f.name), model.has3d]).toEqual(['walk_01', 2, names, true]);
    expect(model.capture.kind).toBe('6D');
    expect(model.source.sources.map((s) => s.name)).toEqual(names);
    expect(model.files.map((f) => f.source.source)).toEqual(list);
    // The same model as measurementModel builds from openCaptures' result.
    const set = await openCaptures(list);
    const direct = measurementModel(set, { name: set.name, source: null, sources: [] });
    expect(model.items.map((it) => it.id)).toEqual(direct.items.map((it) => it.id));
    expect([...model.files[0].map]).toEqual([...direct.files[0].map]);
  });

  it('keeps the files that open and names the one that does not in the notices', async () => {
    const model = await openModel([file('walk_01.tsv'), file('broken/walk_01_f_2.tsv'), file('walk_01_a.tsv')]);
    expect(model.files.map((f) => f.name)).toEqual(['walk_01.tsv', 'walk_01_a.tsv']);
    expect(model.notices.map((n) => [n.code, n.files])).toEqual([['FILE_FAILED', ['walk_01_f_2.tsv']]]);
  });

  it("rejects with the reader's error: a file's own, NONE_OPENED for a list", async () => {
    const one = await openModel(file('broken/walk_01_f_2.tsv')).catch((e) => e);
    expect(one).toBeInstanceOf(CaptureError);
    expect(one.code).toBe('BAD_NUMBER');
    const list = await openModel([file('broken/walk_01_f_2.tsv')]).catch((e) => e);
    expect(list.code).toBe('NONE_OPENED');
  });
});
