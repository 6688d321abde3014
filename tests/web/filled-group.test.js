// The plot group of a filled:ITEM series (web/app/state/filled.js) on the real wasm's result for
// the demo: each value column split into a measured and a filled series that together are the
// column, the filled one only on the flagged frames (the aircraft's 0.3 s gap), dashed and labelled.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { deriveSeries, parseCapture, seriesStatistics } from '../../web/lib/index.js';
import { columnLabel, derivedGroup, derivedGroups } from '../../web/app/state/derived.js';
import { readBytes, root } from './helpers.js';

describe('the filled plot group', () => {
  it('splits each column into measured and filled samples, never both, never neither', async () => {
    const c = await parseCapture(readBytes(join(root, 'public/demo/gimbal-aircraft_6D.tsv')));
    const r = await deriveSeries(c, 'filled:aircraft:cubic');
    const g = derivedGroup(r, 0);
    expect(g.id).toBe('derived:filled:aircraft:cubic');
    expect(g.series.map((s) => s.label)).toEqual(['x', 'y', 'z', 'X', 'Y', 'Z'].flatMap((l) => [l, `${l} filled`]));
    const flags = r.values[6];
    const gap = [];
    flags.forEach((f, i) => f === 1 && gap.push(c.frame[i]));
    expect([gap.length, gap[0], gap.at(-1)]).toEqual([90, 3391, 3480]);
    for (let k = 0; k < 6; k++) {
      const [measured, filled] = [g.series[2 * k], g.series[2 * k + 1]];
      expect(filled.dash?.length).toBe(2);
      expect(measured.dash).toBeUndefined();
      expect(columnLabel(r, k)).toBe(measured.label);
      let bad = 0;
      for (let i = 0; i < flags.length; i++) {
        const v = r.values[k][i];
        const [m, f] = [measured.values[i], filled.values[i]];
        if (flags[i] === 1 ? !(Number.isNaN(m) && f === v) : !(Object.is(m, v) && Number.isNaN(f))) bad++;
      }
      expect(bad).toBe(0);
      expect(filled.values.some((x) => !Number.isNaN(x))).toBe(true);
    }
  });

  it("plots a filled body as two cards, position in mm and angles in deg, as a relative pose", async () => {
    const c = await parseCapture(readBytes(join(root, 'public/demo/gimbal-aircraft_6D.tsv')));
    const body = await deriveSeries(c, 'filled:aircraft');
    const cards = derivedGroups(body, 0);
    expect(cards.map((g) => [g.id, g.title, g.unit])).toEqual([
      ['derived:filled:aircraft', 'Position', 'mm'],
      ['derived:filled:aircraft#angles', "Angles XYZ (the file's own)", 'deg'],
    ]);
    expect(cards.map((g) => g.series.map((s) => s.label))).toEqual([
      ['x', 'x filled', 'y', 'y filled', 'z', 'z filled'],
      ['X', 'X filled', 'Y', 'Y filled', 'Z', 'Z filled'],
    ]);
    expect(cards.every((g) => g.spec === 'filled:aircraft')).toBe(true); // either card's remove removes the SPEC
    expect(cards[0].item.label).toBe('aircraft gap-filled (linear, rotation by SLERP, gaps up to 0.5 s)');
    // Statistics take each column whole: the 0.3 s gap is filled, so nothing is missing.
    expect(cards.map((g) => g.statsSeries.map((x) => x.label))).toEqual([['x', 'y', 'z'], ['X', 'Y', 'Z']]);
    const stats = await seriesStatistics(cards.flatMap((g) => g.statsSeries.map((x) => x.values)), c.time);
    expect(stats.map((x) => [x.trackedShare, x.longestGap])).toEqual(stats.map(() => [1, 0]));
    const relative = derivedGroups(await deriveSeries(c, 'relative:gimbal:aircraft'), 1);
    expect(relative.map((g) => [g.title, g.unit, g.item.label])).toEqual([
      ['Position', 'mm', 'aircraft in gimbal, XYZ'],
      ['Angles', 'deg', 'aircraft in gimbal, XYZ'],
    ]);
    // A marker's filled positions stay one card, in mm.
    const m = await parseCapture(readBytes(join(root, 'tests/data/fixtures/3d-gaps.tsv')));
    const marker = derivedGroups(await deriveSeries(m, `filled:${m.markers[0].name}`), 0);
    expect(marker.map((g) => [g.title, g.unit])).toEqual([['', 'mm']]);
  });
});
