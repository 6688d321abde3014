// The viewer's cycle table and Left-vs-Right curves (web/app/state/cycles.js) against numpy
// (tests/data/golden/analysis/cycles-viewer.json, scripts/make-cycles-golden.py): a left and a
// right knee on one time base with dropped frames and gaps, each side's strides from its events;
// the value of each knee at each gait event of its strides (np.interp, NaN beside a gap), and the
// left knee over the Left strides beside the right knee over the Right (np.interp at 101 points,
// mean and sample SD).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { createHub } from '../../web/app/state/hub.js';
import { createCycles, grandMean, partnerOf, STRIDE_EVENTS } from '../../web/app/state/cycles.js';
import { cycleTableCsv } from '../../web/app/ui/cycles-csv.js';
import { dataDir } from './helpers.js';

const g = JSON.parse(readFileSync(join(dataDir, 'golden/analysis/cycles-viewer.json'), 'utf8'));
const arr = (a) => Float64Array.from(a, (v) => (v == null ? NaN : v));
// Equal to numpy's within 1e-12 relative, NaN where numpy's is null (NaN in its JSON).
const near = (got, want) => (want == null ? Number.isNaN(got) : Math.abs(got - want) <= 1e-12 * (1 + Math.abs(want)));

// A model of one file holding the two knees, and the events state's surface createCycles reads.
function open() {
  const store = createHub();
  const hub = createHub();
  const list = g.events.map((e, i) => ({ ...e, id: i + 1, source: 'file', file: 0 }));
  const events = { on: hub.on, events: list, pending: [] };
  const time = arr(g.time);
  const model = { base: 0, files: [{ index: 0, name: 'knees.tsv', time, capture: { events: [] } }] };
  const knee = (side, values) => ({ id: `derived:${side}`, quantity: 'derived', title: '', unit: 'deg', item: { id: side, label: `${side} knee`, file: 0, context: side }, series: [{ label: 'flexion', values: arr(values) }] });
  const cycles = createCycles({ store, events });
  store.emit('capture', model);
  return { cycles, left: knee('Left', g.left), right: knee('Right', g.right) };
}

describe("the cycle table's values at each event", () => {
  let run;
  beforeAll(async () => {
    run = open();
    await run.cycles.ready();
  });

  it("are numpy's interp of each knee at its strides' foot strike, opposite foot off and strike and foot off", async () => {
    const { cycles, left, right } = run;
    const table = await cycles.table([left, right]);
    expect(table.at.map((a) => a.key)).toEqual(STRIDE_EVENTS.map((a) => a.key));
    let checked = 0;
    let gaps = 0;
    for (const side of ['Left', 'Right']) {
      const rows = table.cycles.filter((c) => c.context === side);
      expect(rows.map((c) => [c.start, c.end])).toEqual(g.left_right[side].cycles);
      rows.forEach((c, i) => {
        const want = g.at_events[side][i];
        expect(c.series.map((s) => s.item)).toEqual([`${side} knee`]); // each knee over its own side's strides
        for (const { key } of table.at) {
          const got = c.series[0].at[key];
          if (c.times[key] == null) {
            expect(got, `${side} ${i + 1} ${key}`).toBe(null); // no such event in the stride
            expect(want[key]).toBe(null);
            continue;
          }
          expect(near(got, want[key]), `${side} stride ${i + 1} at ${key}: ${got} vs ${want[key]}`).toBe(true);
          if (Number.isNaN(got)) gaps++;
          checked++;
        }
      });
    }
    expect(checked).toBeGreaterThanOrEqual(30);
    expect(gaps).toBe(1); // the right knee's gap at a strike: NaN, not bridged

    // The table's CSV: a column per event, each row's value to the bit, empty for none or a gap.
    const csv = cycleTableCsv(table, 'knees', [left, right]).trim().split('\n').map((l) => l.split(','));
    const head = csv[0];
    expect(head.slice(-4)).toEqual(['at_foot_strike', 'at_opposite_foot_off', 'at_opposite_foot_strike', 'at_foot_off']);
    const rows = csv.slice(1);
    expect(rows).toHaveLength(table.cycles.length);
    table.cycles.forEach((c, i) => {
      for (const a of table.at) {
        const cell = rows[i][head.indexOf(`at_${a.label.replace(/ /g, '_')}`)];
        const v = c.series[0].at[a.key];
        expect(cell).toBe(v == null || Number.isNaN(v) ? '' : String(v));
      }
    });
  });
});

describe('the Left-vs-Right figure of two knees', () => {
  it("is the left knee over the Left strides and the right over the Right, as numpy's interp, mean and sample SD", async () => {
    const { cycles, left, right } = open();
    await cycles.ready();
    expect(partnerOf(right, [left, right])).toBe(left);
    expect(partnerOf(left, [right, { ...right, unit: 'mm' }])).toBe(right);
    expect(partnerOf({ ...left, item: { ...left.item, context: '' } }, [left, right])).toBe(null);
    expect(partnerOf(left, [left, { ...right, item: { ...right.item, label: 'Right ankle' } }])).toBe(null);
    const r = await cycles.pair(right, left);
    expect(r.pair).toEqual([left, right]);
    const [s] = r.series;
    expect(s.label).toBe('flexion');
    expect(s.sides.map((x) => x.context)).toEqual(['Left', 'Right']);
    for (const side of s.sides) {
      const want = g.left_right[side.context];
      expect(side.cycles.map((c) => [c.start, c.end])).toEqual(want.cycles);
      expect(side.mean.every((v, i) => near(v, want.mean[i])), `${side.context} mean`).toBe(true);
      expect(side.sd.every((v, i) => Math.abs(v - want.sd[i]) <= 1e-10 * (1 + Math.abs(want.sd[i]))), `${side.context} SD`).toBe(true);
      expect([...side.count]).toEqual(want.count);
    }
    // Each knee's own series: the Left curves are the left knee's, not the right's.
    const l = s.sides[0];
    expect(l.mean.some((v, i) => Math.abs(v - g.left_right.Right.mean[i]) > 1)).toBe(true);
  });
});

describe('the grand mean across trials', () => {
  it("is numpy's mean and sample SD of the trials' means at each point, a gap in one trial skipped", async () => {
    const r = await grandMean(g.grand.trials.map(arr));
    expect(r.trials).toBe(3);
    expect([...r.count]).toEqual(g.grand.count);
    expect([...r.mean].every((v, i) => near(v, g.grand.mean[i]))).toBe(true);
    expect([...r.sd].every((v, i) => Math.abs(v - g.grand.sd[i]) <= 1e-10 * (1 + Math.abs(g.grand.sd[i])))).toBe(true);
    expect([...r.mean].slice(10, 14).every((v, i) => Math.abs(v - (g.grand.trials[0][10 + i] + g.grand.trials[1][10 + i]) / 2) < 1e-12)).toBe(true);
  });
});
