// A skeleton segment's angles come from the C++ with the capture (capture.segments[i].angles,
// cpp/wasm/convert.h): on the real wasm they equal `sixdof derive FILE angles:SEGMENT:XYZ` to
// 1e-9 deg, untracked frames NaN where the CLI writes nothing, read in one block or many; and the
// model plots exactly them.
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseCapture } from '../../web/lib/index.js';
import { loadModule } from '../../web/lib/loader.js';
import { parseChunks } from '../../web/lib/parse.js';
import { buildModel } from '../../web/app/state/model.js';
import { cliPath, dataDir, parseCsv, readBytes } from './helpers.js';

const FILES = ['measurement/walk_01_s_Walker.tsv', 'fixtures/skeleton.tsv']; // Q_Head untracked at frame 6

// { column name: [text per frame] } from `sixdof derive path specs...`.
function cliDerive(path, specs) {
  const r = spawnSync(cliPath, ['derive', path, ...specs], { encoding: 'utf8', maxBuffer: 1 << 28 });
  expect(r.status, r.stderr).toBe(0);
  const [header, ...rows] = parseCsv(r.stdout).filter((row) => row.length > 1);
  return Object.fromEntries(header.map((h, k) => [h, rows.map((row) => row[k])]));
}

describe('segment angles from the C++', () => {
  for (const file of FILES) {
    it(`equal sixdof derive angles:SEGMENT:XYZ for every segment of ${file}`, async () => {
      const path = join(dataDir, file);
      const c = await parseCapture(readBytes(path));
      expect(c.segments.length).toBeGreaterThan(2);
      const cli = cliDerive(path, c.segments.map((s) => `angles:${s.name}:XYZ`));
      let defined = 0;
      let missing = 0;
      for (const s of c.segments) {
        expect(s.angles.sequence).toBe('XYZ');
        expect(s.angles.values).toHaveLength(3);
        ['X', 'Y', 'Z'].forEach((axis, k) => {
          const got = s.angles.values[k];
          const want = cli[`angles:${s.name}:XYZ ${axis}`];
          expect(got).toBeInstanceOf(Float64Array);
          expect(got.length).toBe(want.length);
          for (let i = 0; i < got.length; i++) {
            if (want[i] === '') {
              expect(got[i], `${s.name} ${axis} frame ${i}`).toBeNaN();
              missing++;
            } else {
              expect(Math.abs(got[i] - Number(want[i])), `${s.name} ${axis} frame ${i}`).toBeLessThanOrEqual(1e-9);
              defined++;
            }
            if (!s.tracked[i]) expect(got[i]).toBeNaN();
          }
        });
      }
      expect(defined).toBeGreaterThan(c.segments.length * 3 * 9);
      if (file.startsWith('fixtures')) expect(missing).toBe(3); // Q_Head's frame 6
    });
  }

  it('are the same read in many small blocks as in one', async () => {
    const bytes = readBytes(join(dataDir, FILES[0]));
    const whole = await parseCapture(bytes);
    const module = await loadModule();
    const chunks = [];
    for (let at = 0; at < bytes.length; at += 1000) chunks.push(bytes.subarray(at, at + 1000));
    const blocks = await parseChunks(module, chunks, { drainBytes: 1500 });
    whole.segments.forEach((s, i) => {
      for (let k = 0; k < 3; k++) expect(blocks.segments[i].angles.values[k]).toEqual(s.angles.values[k]);
    });
  });

  it('are what the segment items plot', async () => {
    const c = await parseCapture(readBytes(join(dataDir, FILES[0])));
    const model = buildModel(c, { name: 'walk_01_s_Walker.tsv' });
    const items = model.items.filter((it) => it.type === 'segment');
    expect(items).toHaveLength(c.segments.length);
    for (const it of items) {
      const group = it.groups.find((g) => g.quantity === 'angles');
      expect(group.series.map((s) => s.label)).toEqual(['Roll', 'Pitch', 'Yaw']);
      group.series.forEach((s, k) => expect(s.values).toBe(c.segments[it.index].angles.values[k]));
    }
  });
});
