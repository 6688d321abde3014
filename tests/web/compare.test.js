// Two trials compared (web/app/state/compare.js) on the compare fixtures (tests/data/compare),
// real wasm in the calling thread: the alignments' time maps from the files' EVENT lines, their
// errors, and the differences against plain arithmetic on the files' own rows.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { parseCapture } from '../../web/lib/index.js';
import { buildModel } from '../../web/app/state/model.js';
import { alignment, createComparison } from '../../web/app/state/compare.js';
import { sampleWithin } from '../../web/lib/nearest.js';
import { createStore } from '../../web/app/state/store.js';
import { dataDir } from './helpers.js';

const dir = join(dataDir, 'compare');
const bytes = (name) => readFileSync(join(dir, name));

// Rows as numbers (6D rows end in a tab) and events { name: time }, read from the file's text.
function table(name) {
  const lines = bytes(name).toString('latin1').split('\r\n');
  const at = lines.findIndex((l) => l.startsWith('Frame\t'));
  const events = Object.fromEntries(lines.filter((l) => l.startsWith('EVENT\t')).map((l) => l.split('\t')).map((p) => [p[1], Number(p[3])]));
  const rows = lines.slice(at + 1).filter(Boolean).map((l) => l.replace(/\t$/, '').split('\t').map(Number));
  return { header: lines[at].replace(/\t$/, '').split('\t'), rows, events };
}

describe('comparing reach_01_6D with reach_02_6D', () => {
  let main;
  let cmp;
  const a = table('reach_01_6D.tsv');
  const b = table('reach_02_6D.tsv');
  beforeAll(async () => {
    main = buildModel(await parseCapture(bytes('reach_01_6D.tsv')), { name: 'reach_01_6D.tsv' });
    cmp = buildModel(await parseCapture(bytes('reach_02_6D.tsv')), { name: 'reach_02_6D.tsv' });
  });

  it('maps time by start, by one event, by a cycle between two events, or by an offset', () => {
    expect(alignment(main, cmp, 'start')).toEqual({ offset: 0, scale: 1, pivot: 0 });
    expect(alignment(main, cmp, { event: 'Hit' }).offset).toBeCloseTo(a.events.Hit - b.events.Hit, 12);
    const cycle = alignment(main, cmp, { events: ['Start', 'Hit'] });
    expect(cycle.scale).toBeCloseTo((b.events.Hit - b.events.Start) / (a.events.Hit - a.events.Start), 12);
    expect(cycle.offset).toBeCloseTo(a.events.Start - b.events.Start, 12);
    // At either event of the open trial, the compared time is the compared trial's same event.
    const toCmp = (t) => cycle.pivot - cycle.offset + (t - cycle.pivot) * cycle.scale;
    expect(toCmp(a.events.Start)).toBeCloseTo(b.events.Start, 12);
    expect(toCmp(a.events.Hit)).toBeCloseTo(b.events.Hit, 12);
    expect(alignment(main, cmp, { offset: -0.25 })).toEqual({ offset: -0.25, scale: 1, pivot: 0 });
  });

  it('says which event is missing, and refuses a reversed cycle or an offset that is not a number', () => {
    expect(() => alignment(main, cmp, { event: 'Nope' })).toThrow('There is no event “Nope” in the open capture.');
    expect(() => alignment(main, cmp, { event: 'Hit', compareEvent: 'Nope' })).toThrow('There is no event “Nope” in the compared capture.');
    expect(() => alignment(main, cmp, { events: ['Hit', 'Start'] })).toThrow(/one after the other/);
    expect(() => alignment(main, cmp, { offset: 'soon' })).toThrow('The offset must be a number of seconds, not “soon”.');
    expect(() => alignment(main, cmp, 'middle')).toThrow(/Align by/);
  });

  it('takes the nearest sample, and none beyond half a frame outside', () => {
    const t = cmp.capture.time; // 0 ... 1.49 s at 100 Hz
    expect(sampleWithin(t, 0.504)).toBe(50);
    expect(sampleWithin(t, 0.506)).toBe(51);
    expect(sampleWithin(t, -0.004)).toBe(0);
    expect(sampleWithin(t, -0.006)).toBe(-1);
    expect(sampleWithin(t, 1.494)).toBe(149);
    expect(sampleWithin(t, 1.496)).toBe(-1);
    expect(sampleWithin(t, NaN)).toBe(-1);
  });
});

describe('createComparison on the store', () => {
  const a = table('reach_01_6D.tsv');
  const b = table('reach_02_6D.tsv');
  let store;
  let comparison;
  beforeAll(async () => {
    store = createStore();
    store.setModel(buildModel(await parseCapture(bytes('reach_01_6D.tsv')), { name: 'reach_01_6D.tsv' }));
    comparison = createComparison({ store });
    await comparison.open(new File([bytes('reach_02_6D.tsv')], 'reach_02_6D.tsv'), { align: { event: 'Hit' } });
  });

  it('matches the bodies by name and gives mean and max |difference| as the rows say', () => {
    expect(comparison.current.matches.map((m) => [m.main.name, m.cmp.name])).toEqual([['Wand', 'Wand'], ['Base', 'Base']]);
    const offset = a.events.Hit - b.events.Hit;
    const range = [0.3, 0.9];
    const diffs = comparison.differences(range);
    for (const [item, quantity, series, column] of [['Wand', 'position', 'X', 'Wand X'], ['Base', 'angles', 'Yaw', 'Base X']]) {
      const col = a.header.indexOf(column) + (quantity === 'angles' ? 5 : 0);
      let sum = 0;
      let max = 0;
      let n = 0;
      for (const r of a.rows) {
        if (r[1] < range[0] || r[1] > range[1]) continue;
        const q = b.rows.reduce((best, x) => (Math.abs(x[1] - (r[1] - offset)) < Math.abs(best[1] - (r[1] - offset)) ? x : best));
        const d = Math.abs(r[col] - q[col]);
        sum += d;
        max = Math.max(max, d);
        n++;
      }
      const got = diffs.find((d) => d.item === item && d.quantity === quantity && d.series === series);
      expect(got.frames).toBe(n);
      expect(got.mean).toBeCloseTo(sum / n, 9);
      expect(got.max).toBeCloseTo(max, 9);
    }
  });

  it('is closed by a new open', () => {
    expect(comparison.current).not.toBeNull();
    store.setModel(buildModel(store.model.capture, { name: 'again' }));
    expect(comparison.current).toBeNull();
  });
});
