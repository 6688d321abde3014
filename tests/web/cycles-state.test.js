// The viewer's cycles (web/app/state/cycles.js) on the real wasm and the real running trial with
// its two force plates: strides from the pending contacts of the events state, Left and Right;
// the cycle table's timing from the events themselves and its min, max and peak of the vertical
// force from the force file's own rows, read here by splitting its text (no parser of ours);
// the curves those of normaliseCycles on the same arrays, to the bit; no cycles with the sentence
// saying why; the tidy CSVs' rows.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { normaliseCycles, openCaptures } from '../../web/lib/index.js';
import { measurementModel } from '../../web/app/state/model.js';
import { createStore } from '../../web/app/state/store.js';
import { createEvents } from '../../web/app/state/events.js';
import { createCycles, meanSd, sideSummary } from '../../web/app/state/cycles.js';
import { createComparison } from '../../web/app/state/compare.js';
import { cycleCurvesCsv, cycleTableCsv } from '../../web/app/ui/cycles-csv.js';
import { dataDir } from './helpers.js';

const BASE = 'qtm-running-JDX_S999_run_0021';
const NAMES = [`${BASE}.tsv`, `${BASE}_f_1.tsv`, `${BASE}_f_2.tsv`];
const path = (name) => join(dataDir, 'samples', name);

// A QTM force file's rows, split by hand: { time: [...], col(name) -> [numbers] }.
function forceRows(name) {
  const lines = readFileSync(path(name), 'latin1').split(/\r?\n/);
  const at = lines.findIndex((l) => l.startsWith('SAMPLE\t'));
  const header = lines[at].split('\t');
  const rows = lines.slice(at + 1).filter(Boolean).map((l) => l.split('\t'));
  const col = (c) => rows.map((r) => Number(r[header.indexOf(c)]));
  return { time: col('TIME'), col };
}

const runningFiles = () => NAMES.map((n) => new File([readFileSync(path(n))], n));

async function openRunning() {
  const set = await openCaptures(runningFiles());
  const model = measurementModel(set, { name: set.name, source: null, sources: [] });
  const store = createStore();
  const events = createEvents({ store });
  const comparison = createComparison({ store });
  const cycles = createCycles({ store, events, comparison });
  store.setModel(model);
  await events.detect();
  await cycles.ready();
  return { model, store, events, cycles, comparison };
}

describe('the cycles of the running trial', () => {
  let run;
  beforeAll(async () => {
    run = await openRunning();
  }, 90_000);

  it('are strides from foot strike to foot strike of each side, from the pending contacts, the foot off the middle', () => {
    const { cycles, events } = run;
    const c = cycles.current;
    expect(c.ready).toBe(true);
    expect(c.error).toBe(null);
    for (const side of ['Left', 'Right']) {
      const mine = c.cycles.filter((x) => x.context === side);
      expect(mine.length).toBeGreaterThanOrEqual(10);
      const strikes = events.pending.filter((e) => e.role === 'contact' && e.context === side).map((e) => e.time);
      const offs = events.pending.filter((e) => e.role === 'off' && e.context === side).map((e) => e.time);
      // Every strike but the last starts a cycle that ends at the next; the middle is the first off between.
      expect(mine.map((x) => [x.start, x.end])).toEqual(strikes.slice(0, -1).map((t, i) => [t, strikes[i + 1]]));
      expect(mine.map((x) => x.middle)).toEqual(mine.map((x) => offs.find((t) => t > x.start && t < x.end) ?? null));
      expect(mine.map((x) => x.number)).toEqual(mine.map((_, i) => i + 1));
    }
    expect(c.cycles.map((x) => x.index)).toEqual(c.cycles.map((_, i) => i));
  });

  it("gives a table whose timing is the events' and whose force extremes are the force file's own rows", async () => {
    const { cycles, model } = run;
    const groups = model.groups.filter((g) => g.item.type === 'plate' && g.quantity === 'force');
    expect(groups).toHaveLength(2);
    let peak = 0;
    for (const group of groups) {
    const file = model.files[group.item.file];
    const rows = forceRows(file.name);
    const fz = rows.col('Force_Z');
    const table = await cycles.table([group]);
    expect(table.strides).toBe(true);
    expect(table.cycles.length).toBe(cycles.current.cycles.length);
    let checked = 0;
    let atRows = 0;
    for (const c of table.cycles) {
      expect(c.duration).toBe(c.end - c.start);
      expect(c.cadence).toBe(120 / (c.end - c.start));
      expect(c.stance).toBe(((c.middle - c.start) / (c.end - c.start)) * 100);
      expect(c.stance + c.swing).toBeCloseTo(100, 12);
      expect(c.series.map((s) => s.label)).toEqual(['X', 'Y', 'Z']);
      const z = c.series[2];
      // The force file's rows inside the cycle, found and reduced here.
      let max = -Infinity;
      let min = Infinity;
      let maxAt = NaN;
      for (let i = 0; i < rows.time.length; i++) {
        const t = rows.time[i];
        if (t < c.start || t > c.end || !Number.isFinite(fz[i])) continue;
        if (fz[i] > max) (max = fz[i]), (maxAt = ((t - c.start) / (c.end - c.start)) * 100);
        if (fz[i] < min) min = fz[i];
      }
      expect([z.min, z.max, z.range]).toEqual([min, max, max - min]);
      // A contact's strike and off are the force file's samples: the value there is that row's.
      for (const key of ['strike', 'off']) {
        const row = rows.time.indexOf(c.times[key]);
        if (row < 0) continue;
        expect(z.at[key], `${key} of cycle ${c.number}`).toBe(fz[row]);
        atRows++;
      }
      expect(z.maxAt).toBeCloseTo(maxAt, 9);
      checked++;
    }
    expect(checked).toBeGreaterThanOrEqual(20);
    expect(atRows).toBeGreaterThanOrEqual(checked); // a strike and an off of most cycles on this file's rows
    for (const c of table.cycles) peak = Math.max(peak, Math.abs(c.series[2].max), Math.abs(c.series[2].min));
    }
    // The loaded plate: its vertical force goes past 500 N (the other reads its neighbour's vibration).
    expect(peak).toBeGreaterThan(500);
  });

  it("normalises each side's cycles as normaliseCycles does on the same arrays, to the bit; the CSVs hold them", async () => {
    const { cycles, model } = run;
    const plate = model.items.find((it) => it.type === 'plate');
    const group = model.groups.find((g) => g.item.id === plate.id && g.quantity === 'force');
    const r = await cycles.normalised(group);
    const time = model.files[group.item.file].time;
    expect(r.series.map((s) => s.label)).toEqual(['X', 'Y', 'Z']);
    for (const side of r.series[2].sides) {
      const direct = await normaliseCycles(group.series[2].values, time, side.cycles);
      expect(side.curves.map((c) => [...c])).toEqual(direct.curves.map((c) => [...c]));
      expect([...side.mean]).toEqual([...direct.mean]);
      expect([...side.sd]).toEqual([...direct.sd]);
      expect(side.curves.length).toBe(cycles.current.cycles.filter((c) => c.context === side.context).length);
    }
    expect(await cycles.normalised(group)).toBe(r); // computed once for these cycles

    const csv = cycleCurvesCsv([r], 'run', (k) => model.files[k].name).trim().split('\n');
    expect(csv[0]).toBe('trial,file,context,cycle,percent,series,value');
    const n = cycles.current.cycles.length;
    const sides = r.series[0].sides.length;
    expect(csv.length - 1).toBe(3 * (n + 2 * sides) * 101); // 3 series: every cycle, the mean and the SD of each side
    const left = r.series[2].sides.find((s) => s.context === 'Left');
    const row = csv.find((l) => l.startsWith(`run,${model.files[group.item.file].name},Left,2,50,`) && l.includes(' Z,'));
    expect(Number(row.split(',').pop())).toBe(left.curves[1][50]);
    const table = cycleTableCsv(await cycles.table([group]), 'run', [group]).trim().split('\n');
    expect(table[0].split(',')).toContain('cadence_steps_per_min');
    expect(table.length - 1).toBe(3 * n);
  });
});

describe('no cycles', () => {
  it('says why: no event of the chosen name, the pending contacts discarded, one strike per side', async () => {
    const { cycles, events } = await openRunning();
    expect(cycles.choices()[0].value).toBe('');
    expect(cycles.choices().some((c) => c.value === 'Right Foot Strike')).toBe(true);
    await cycles.setBy('Hit');
    expect(cycles.current.cycles).toEqual([]);
    expect(cycles.current.error).toBe("No event is named 'Hit': no cycles.");
    await cycles.setBy('Right Foot Strike'); // one name: the Right strides only
    expect(new Set(cycles.current.cycles.map((c) => c.context))).toEqual(new Set(['Right']));
    expect(cycles.current.cycles.every((c) => c.middle === null)).toBe(true);
    await cycles.setBy('');
    events.discard();
    await cycles.ready();
    expect(cycles.current.cycles).toEqual([]);
    expect(cycles.current.error).toMatch(/^No foot strikes/);
    const table = await cycles.table([]);
    expect(table.error).toMatch(/^No foot strikes/);
    await events.add({ name: 'RHS', time: 1 });
    await events.add({ name: 'LHS', time: 1.4 });
    await cycles.ready();
    expect(cycles.current.error).toMatch(/^Only one foot strike of each side/);
    await events.add({ name: 'RHS', time: 1.8 });
    await cycles.ready();
    expect(cycles.current.cycles.map((c) => [c.start, c.end, c.context])).toEqual([[1, 1.8, 'Right']]);
  }, 90_000);
});

describe('a compared trial', () => {
  it("has its own cycles from its own events, its series' ensemble beside this trial's", async () => {
    const { cycles, model, comparison } = await openRunning();
    const group = model.groups.find((g) => g.item.type === 'plate' && g.quantity === 'force');
    expect((await cycles.normalised(group)).compared).toBe(null);
    await comparison.open(runningFiles()); // the same trial: the same contacts, the same curves
    await cycles.ready();
    const r = await cycles.normalised(group);
    expect(r.compared.name).toBe(comparison.current.name);
    expect(r.compared.error).toBe(null);
    expect(r.compared.files).toEqual(comparison.model.files.map((f) => f.name));
    const z = r.series[2];
    const cz = r.compared.series.find((s) => s.label === 'Z');
    expect(cz.sides.map((s) => [s.context, s.cycles.map((c) => [c.start, c.end])])).toEqual(z.sides.map((s) => [s.context, s.cycles.map((c) => [c.start, c.end])]));
    expect(cz.sides.map((s) => [...s.mean])).toEqual(z.sides.map((s) => [...s.mean]));
    // The grand mean of the two trials' means: the same trial twice, its mean, an SD of 0.
    const gz = r.grand.find((s) => s.label === 'Z');
    expect(gz.sides.map((s) => [s.context, s.trials])).toEqual(z.sides.map((s) => [s.context, 2]));
    expect(gz.sides.map((s) => [...s.mean])).toEqual(z.sides.map((s) => [...s.mean]));
    expect(gz.sides.every((s) => [...s.sd].every((v) => v === 0 || Number.isNaN(v)))).toBe(true);
    const csv = cycleCurvesCsv([r], 'run', (k) => model.files[k].name).trim().split('\n');
    expect(csv.filter((l) => l.startsWith(`${r.compared.name},`)).length).toBe(csv.filter((l) => l.startsWith('run,')).length);
    const grandRows = csv.filter((l) => l.startsWith('grand mean,,'));
    expect(grandRows.length).toBe(r.grand.reduce((n, s) => n + s.sides.length, 0) * 2 * 101);
    const left = gz.sides.find((s) => s.context === 'Left');
    expect(Number(grandRows.find((l) => l.startsWith('grand mean,,Left,mean,50,') && l.includes(' Z,')).split(',').pop())).toBe(left.mean[50]);
    comparison.close();
    await cycles.ready();
    expect((await cycles.normalised(group)).compared).toBe(null);
  }, 90_000);
});

// The cycle table's rows of mean ± SD per side (sample SD), against numpy (np.mean, np.std(ddof=1)
// of the same values, written here); a missing value is skipped, a side of one cycle has no SD.
describe('the mean ± SD of the cycle table per side', () => {
  it('skips missing values and gives sample SDs as numpy does', () => {
    const rows = [
      { context: 'Left', d: 1.02, s: 60.5 },
      { context: 'Right', d: 0.7, s: null },
      { context: 'Left', d: 1.05, s: 58.25 },
      { context: 'Left', d: 0.98, s: NaN },
      { context: 'Left', d: 1.1, s: undefined },
    ];
    const out = sideSummary(rows, (r) => [r.d, r.s]);
    expect(out.map((x) => [x.context, x.n])).toEqual([['Left', 4], ['Right', 1]]);
    expect(out[0].columns[0].mean).toBeCloseTo(1.0375, 14);
    expect(out[0].columns[0].sd).toBeCloseTo(0.05057996968497844, 14);
    expect(out[0].columns[1]).toMatchObject({ n: 2, mean: 59.375 });
    expect(out[0].columns[1].sd).toBeCloseTo(1.590990257669732, 14);
    expect(out[1].columns[0]).toEqual({ n: 1, mean: 0.7, sd: null });
    expect(out[1].columns[1]).toEqual({ n: 0, mean: null, sd: null });
    expect(meanSd([])).toEqual({ n: 0, mean: null, sd: null });
  });
});
