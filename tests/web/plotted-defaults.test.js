// What a capture or measurement opens with plotted (web/app/state/store.js defaultPlotted) and
// the order its plots stack in (web/app/state/model.js plotOrder): the drone's set plots its body
// before the markers it is made of, a walk its bodies, force plates and analog channels before 23
// markers, a plate's force only; at most MAX_PLOTTED_ITEMS items; and what an analog channel's
// axis says without a unit. Real wasm, real files, in the calling thread.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { openCaptures, parseCapture } from '../../web/lib/index.js';
import { plotOptions } from '../../web/app/plots/options.js';
import { buildModel, measurementModel } from '../../web/app/state/model.js';
import { MAX_PLOTTED_ITEMS, createStore } from '../../web/app/state/store.js';
import { dataDir } from './helpers.js';

const file = (dir, name) => new File([readFileSync(join(dataDir, dir, name))], name);

// The store after opening `names` of tests/data/`dir` as one measurement, in that order.
async function opened(dir, names) {
  const set = await openCaptures(names.map((n) => file(dir, n)));
  const store = createStore();
  store.setModel(measurementModel(set, { name: set.name, source: null, sources: [] }));
  return store;
}

// The labels of the items with any plot shown, in plot order; and the first plots' item labels.
const plotted = (store) => [...new Set(store.model.groups.filter((g) => store.isVisible(g.id)).map((g) => g.item.label))];
const stacked = (store) => [...new Set(store.model.groups.map((g) => g.item.label))];

describe('what a set opens with plotted', () => {
  it("plots the drone's 6D body and the five markers of its 3D file, the body first (its 3D file is the time base)", async () => {
    const store = await opened('viewer', ['drone_01.tsv', 'drone_01_6D.tsv']);
    expect(store.model.files.map((f) => f.kind)).toEqual(['3D', '6D']);
    expect(store.model.base).toBe(0);
    expect(plotted(store)).toEqual(['Drone', 'Drone - 1', 'Drone - 2', 'Drone - 3', 'Drone - 4', 'Drone - 5']);
    expect(store.visibleSummary().Drone).toEqual({ position: true, angles: true, residual: true });
    // The model's items stay in file order; its plots put the body first.
    expect(store.model.items.map((it) => it.label)[0]).toBe('Drone - 1');
    expect(store.model.groups.slice(0, 3).map((g) => g.id)).toEqual(['f1.b0:position', 'f1.b0:angles', 'f1.b0:residual']);
  });

  it('plots a walk\'s bodies, force plates and analog channels before any of its 23 markers or 21 segments', async () => {
    const store = await opened('measurement', ['walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_s_Walker.tsv', 'walk_01_a.tsv', 'walk_01_f_1.tsv', 'walk_01_f_2.tsv']);
    const items = store.model.items;
    const plates = items.filter((it) => it.type === 'plate').map((it) => it.label);
    const channels = items.filter((it) => it.type === 'channel').map((it) => it.label);
    expect(plates).toHaveLength(2);
    expect(channels).toEqual(['FP1 Fz', 'FP2 Fz', 'EMG L TA', 'EMG L GAS', 'Sync']);
    expect(plotted(store)).toEqual(['Pelvis cluster', 'Headband', ...plates, ...channels.slice(0, MAX_PLOTTED_ITEMS - 4)]);
    expect(stacked(store).slice(0, 9)).toEqual(['Pelvis cluster', 'Headband', ...plates, ...channels]);
    // Then the segments, then the markers, each in file order.
    const rest = stacked(store).slice(9);
    expect(rest.slice(0, 21)).toEqual(items.filter((it) => it.type === 'segment').map((it) => it.label));
    expect(rest.slice(21)).toEqual(items.filter((it) => it.type === 'marker').map((it) => it.label));
  });

  it('plots the first items of a file of many markers, no more than MAX_PLOTTED_ITEMS', async () => {
    const capture = await parseCapture(readFileSync(join(dataDir, 'samples/qtm-3d-2016-dynamic.tsv')));
    const store = createStore();
    store.setModel(buildModel(capture, { name: 'qtm-3d-2016-dynamic.tsv', source: null }));
    expect(capture.markers).toHaveLength(53);
    expect(plotted(store)).toEqual(capture.markers.slice(0, MAX_PLOTTED_ITEMS).map((m) => m.name));
  });

  it('plots a body never tracked after the tracked one, as its plots stack', async () => {
    const store = await opened('viewer', ['6d-never-tracked.tsv']);
    expect(plotted(store)).toEqual(['Drone', 'Ghost']);
  });

  it("plots the running trial's two plates' force beside its first six markers; their moment and centre of pressure wait in Channels", async () => {
    const store = await opened('samples', ['qtm-running-JDX_S999_run_0021.tsv', 'qtm-running-JDX_S999_run_0021_f_1.tsv', 'qtm-running-JDX_S999_run_0021_f_2.tsv']);
    const v = store.visibleSummary();
    expect(v.Left).toEqual({ force: true, moment: false, cop: false });
    expect(v.Right).toEqual({ force: true, moment: false, cop: false });
    const shown = store.model.groups.filter((g) => store.isVisible(g.id)).map((g) => `${g.item.label}:${g.quantity}`);
    const markers = store.model.files[0].capture.markers.slice(0, MAX_PLOTTED_ITEMS - 2).map((m) => `${m.name}:position`);
    expect(shown).toEqual(['Left:force', 'Right:force', ...markers]);
  });

  it('says "no unit in file" on an analog channel\'s axis (the file gives none), a marker\'s unit on its own', async () => {
    const store = await opened('measurement', ['walk_01_a.tsv']);
    const channel = store.model.groups.find((g) => g.item.type === 'channel');
    expect(channel.unit).toBe('');
    const axis = (group) => plotOptions({ group, width: 400, range: () => [0, 1], plugins: [] }).axes[1];
    // The label as a plot of 150 px draws it (plot-axis-label.test.js: only where it fits).
    const drawn = (a) => a.label({ axes: [null, a], ctx: { measureText: (t) => ({ width: t.length * 7 }) }, bbox: { height: 150 }, root: {} }, 1);
    expect(drawn(axis(channel))).toBe('no unit in file');
    expect(axis(channel).labelSize).toBeGreaterThan(0);
    const marker = (await opened('samples', ['qtm-3d-2014-two-markers.tsv'])).model.groups[0];
    expect(drawn(axis(marker))).toBe('mm');
  });
});
