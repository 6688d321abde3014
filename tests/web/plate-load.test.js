// When a force plate is loaded (state/plate-load.js: the C++'s baseline and contacts, web/lib
// plateContacts), and what follows from it: the 3D view's arrows (scene/forceplates.js
// plateVectors), the bounds the view frames and sizes its floor to (scene/content.js dataBounds)
// and the Loaded share Info shows.
// The real running trial (two plates in lab coordinates, loads negative, unzeroed) and synthetic
// plates written here (local z down with a -56 N offset, lab with the reaction's sign, a centre of
// pressure 12 m away at foot-on) through the real wasm.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { parseCapture, plateContacts } from '../../web/lib/index.js';
import { dataBounds } from '../../web/app/scene/content.js';
import { plateExtent, plateFrame, plateVectors } from '../../web/app/scene/forceplates.js';
import { LOAD_THRESHOLD_N, MIN_LOADED_S, plateLoad, preparePlateLoads } from '../../web/app/state/plate-load.js';
import { dataDir } from './helpers.js';
import { plateFile } from './synthetic-plate.js';

const RUN = join(dataDir, 'samples/qtm-running-JDX_S999_run_0021');
// A capture with its plates' loads measured, as a model opens it (state/open-model.js).
async function measured(capture) {
  await preparePlateLoads([capture]);
  return capture;
}
const parseFile = async (path) => measured(await parseCapture(new Uint8Array(readFileSync(path))));
const parsePlate = async (options) => measured(await parseCapture(plateFile(options)));

// The rows of a QTM force TSV as numbers by column name (the oracle: the file's own text).
function columns(path) {
  const lines = readFileSync(path, 'utf8').split(/\r?\n/);
  const head = lines.findIndex((l) => l.startsWith('SAMPLE\t'));
  const names = lines[head].split('\t');
  const rows = lines.slice(head + 1).filter(Boolean).map((l) => l.split('\t').map(Number));
  return Object.fromEntries(names.map((n, k) => [n, rows.map((r) => r[k])]));
}

// Samples where plate 0 of `c` draws an arrow, and how many of those point up.
function arrows(c) {
  const plate = c.forcePlates[0];
  const frame = plateFrame(plate);
  const cop = new THREE.Vector3();
  const force = new THREE.Vector3();
  const drawn = [];
  let up = 0;
  for (let i = 0; i < c.time.length; i++) {
    if (!plateVectors(c, plate, frame, i, cop, force)) continue;
    drawn.push(i);
    up += force.z > 0 ? 1 : 0;
  }
  return { drawn, up };
}

describe("a plate's load on the running trial (lab coordinates, loads negative)", () => {
  it('finds each plate\'s unloaded level and the load\'s sign, and draws an arrow, pointing up, only where Force_Z is 20 N beyond it for 10 ms', async () => {
    expect(MIN_LOADED_S).toBe(0.01);
    // The levels are numpy's baselines (tests/data/golden/analysis/plates.json): 5.37 and 15.51 N.
    for (const [suffix, rest] of [['_f_1', 5.3], ['_f_2', 15.5]]) {
      const c = await parseFile(`${RUN}${suffix}.tsv`);
      const load = plateLoad(c, c.forcePlates[0]);
      expect(c.forcePlates[0].coordinates).toBe('lab');
      expect(load.unloaded).toBeCloseTo(rest, 0);
      expect(load.sign).toBe(-1); // the force on the plate, lab Z up
      expect(load.onPlate).toBe(1);
      const fz = columns(`${RUN}${suffix}.tsv`).Force_Z;
      // Beyond the threshold for 10 ms (25 samples at 2400 Hz: (25 - 1) / 2400 s) or longer.
      const beyond = fz.map((v) => -(v - load.unloaded) > LOAD_THRESHOLD_N);
      const want = [];
      for (let i = 0; i < beyond.length; ) {
        let end = i;
        while (end < beyond.length && beyond[end]) end++;
        if (end - i >= 25) for (let k = i; k < end; k++) want.push(k);
        i = Math.max(end, i + 1);
      }
      const { drawn, up } = arrows(c);
      expect(drawn).toEqual(want);
      expect(up).toBe(drawn.length);
      expect(load.share).toBeCloseTo((100 * want.length) / fz.length, 9);
    }
  });

  it("takes the C++'s baseline, sign and contacts (plateContacts): one rule, not a second in JS", async () => {
    const c = await parseFile(`${RUN}_f_2.tsv`);
    const load = plateLoad(c, c.forcePlates[0]);
    const own = (await plateContacts(c)).plates[0];
    // The baseline is the mean over the quietest stretch, not a JS median of the densest window.
    expect(load.unloaded).toBe(own.baseline.force[2]);
    expect(load.sign).toBe(own.sign);
    // The table's contacts are the C++'s with its defaults: the 29 of the running trial.
    expect(load.contacts).toEqual(own.contacts);
    expect(load.contacts).toHaveLength(29);
  });

  it('draws nothing in flight and no cone on the empty Left plate\'s noise (|F| of 20-70 N there in 20 % of samples)', async () => {
    const left = await parseFile(`${RUN}_f_1.tsv`);
    const right = await parseFile(`${RUN}_f_2.tsv`);
    const col = columns(`${RUN}_f_1.tsv`);
    const noisy = col.Force_X.filter((_, i) => Math.hypot(col.Force_X[i], col.Force_Y[i], col.Force_Z[i]) >= 20).length;
    expect(noisy / col.Force_X.length).toBeGreaterThan(0.19);
    // Its one brush at 2.15-2.27 s; its noise crosses 20 N for 1-7 samples a hundred times.
    expect(arrows(left).drawn.every((i) => left.time[i] > 2.1 && left.time[i] < 2.3)).toBe(true);
    // In flight at 0.30-0.35 s (the Right plate's Force_Z 7-20 N, its unloaded level 15 N): no arrow.
    for (const c of [left, right]) {
      const flight = arrows(c).drawn.filter((i) => c.time[i] >= 0.3 && c.time[i] <= 0.35);
      expect(flight).toEqual([]);
    }
  });
});

describe('synthetic plates: an unzeroed local plate, a lab plate giving the reaction, a wild centre of pressure', () => {
  // Samples of the contact whose 800 N sine is more than 20 N: the truth the offset hid.
  const truth = Array.from({ length: 1000 }, (_, i) => i / 1000).filter((t) => t >= 0.2 && t < 0.6 && 800 * Math.sin((Math.PI * (t - 0.2)) / 0.4) > 23).length;

  it("reads a -56 N offset as unloaded, not as 100 % loaded, in the Loaded share and the arrows (plate z down: up in the lab)", async () => {
    const c = await parsePlate({ offset: -56 });
    const load = plateLoad(c, c.forcePlates[0]);
    expect(load.unloaded).toBeCloseTo(-56, -1);
    expect([load.sign, load.onPlate]).toEqual([1, 1]);
    // Info's Loaded share (ui/info-skel.js shows load.share): the contact's, not every sample.
    expect(load.share).toBeGreaterThan(truth / 10 - 0.5);
    expect(load.share).toBeLessThan(truth / 10 + 1);
    const { drawn, up } = arrows(c);
    expect(drawn.length).toBeGreaterThan(truth - 5);
    expect(drawn.every((i) => i >= 200 && i < 600)).toBe(true);
    expect(up).toBe(drawn.length);
  });

  it('points the arrow up where a lab plate gives the reaction on the body (loads positive)', async () => {
    const c = await parsePlate({ coordinates: 'lab', offset: 30, sign: 1 });
    expect(c.forcePlates[0].coordinates).toBe('lab');
    const load = plateLoad(c, c.forcePlates[0]);
    expect([load.sign, load.onPlate]).toEqual([1, -1]);
    const { drawn, up } = arrows(c);
    expect(drawn.length).toBeGreaterThan(truth - 5);
    expect(up).toBe(drawn.length);
  });

  it('bounds what the plate draws robustly: a centre of pressure 12 m away at foot-on does not stretch them', async () => {
    const c = await parsePlate({ offset: -56 });
    const { corners, drawn } = plateExtent(c);
    expect(corners).toHaveLength(4);
    expect(Math.min(...drawn.x)).toBeLessThan(-11000); // the wild samples are drawn (loaded) ...
    const box = dataBounds(c);
    expect(box.min.x).toBeGreaterThan(-500); // ... but not framed
    expect(box.max.x).toBeLessThan(1100);
    expect(box.max.z).toBeGreaterThan(500); // the arrows' tips are
  });
});
