// Plot wheel gestures' range arithmetic (web/app/plots/wheel.js) and the playhead's keepLoop.
import { describe, expect, test } from 'vitest';
import { wheelRange } from '../../web/app/plots/wheel.js';
import { createPlayhead } from '../../web/app/state/playhead.js';

const close = (r, want) => {
  expect(r[0]).toBeCloseTo(want[0], 12);
  expect(r[1]).toBeCloseTo(want[1], 12);
};

describe('wheelRange', () => {
  const span = [0, 10];
  test('zooming keeps the time under the pointer where it is on the axis', () => {
    const r = wheelRange([2, 6], span, { at: 3, k: 0.5 }); // a quarter of the way across
    close(r, [2.5, 4.5]);
    expect((3 - r[0]) / (r[1] - r[0])).toBeCloseTo(0.25, 12);
  });
  test('zooming out stops at the whole capture; zooming in at minWidth', () => {
    close(wheelRange([2, 6], span, { at: 4, k: 10 }), [0, 10]);
    close(wheelRange([2, 6], span, { at: 4, k: 1e-6, minWidth: 0.04 }), [3.98, 4.02]);
  });
  test('a pan moves the range by dt and keeps its width at either end', () => {
    close(wheelRange([2, 6], span, { dt: 1.5 }), [3.5, 7.5]);
    close(wheelRange([2, 6], span, { dt: 100 }), [6, 10]);
    close(wheelRange([2, 6], span, { dt: -100 }), [0, 4]);
  });
});

describe('playhead.setRange keepLoop', () => {
  const times = Float64Array.from({ length: 1001 }, (_, k) => k / 100);
  test('a first range turns Loop on; a kept-loop range after it leaves Loop off once the user turned it off', () => {
    const p = createPlayhead();
    p.setTimebase(times);
    p.setRange([1, 2], { keepLoop: true });
    expect(p.loop).toBe(true); // no range before: as a drag zoom
    p.setLoop(false);
    p.setRange([1.5, 2.5], { keepLoop: true });
    expect(p.loop).toBe(false);
    p.setRange([1.5, 2.5]); // a drag zoom turns it on again
    expect(p.loop).toBe(true);
    p.setRange(null);
    expect(p.loop).toBe(false); // as it was before the first range
  });
});
