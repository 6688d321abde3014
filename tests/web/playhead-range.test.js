// A range chosen anew holds the playhead (web/app/state/playhead.js setRange): a playhead outside a
// dragged range moves to its start, one inside stays; a wheel's zoom or pan (keepLoop) leaves it.
import { describe, expect, test } from 'vitest';
import { createPlayhead } from '../../web/app/state/playhead.js';

describe('playhead.setRange and the playhead', () => {
  const times = Float64Array.from({ length: 1001 }, (_, k) => k / 100);
  const at = (t) => {
    const p = createPlayhead();
    p.setTimebase(times);
    p.seek(t);
    return p;
  };
  test('a drag over a range the playhead is not in moves it to the range start', () => {
    const p = at(0.5);
    p.setRange([3, 4]);
    expect(p.time).toBe(3);
    expect(p.index).toBe(300);
    const q = at(8);
    q.setRange([3, 4]);
    expect(q.time).toBe(3);
  });
  test('a playhead inside stays; a wheel zoom or pan and clearing the range leave it', () => {
    const p = at(3.5);
    p.setRange([3, 4]);
    expect(p.time).toBe(3.5);
    p.setRange([5, 6], { keepLoop: true });
    expect(p.time).toBe(3.5);
    p.setRange(null);
    expect(p.time).toBe(3.5);
  });
});

describe('playhead.setRange past the capture', () => {
  const times = Float64Array.from({ length: 1001 }, (_, k) => k / 100);
  test('a range that starts before the first frame or ends after the last ends at them', () => {
    const p = createPlayhead();
    p.setTimebase(times);
    p.setRange([-5, 4]);
    expect(p.range).toEqual([0, 4]);
    expect(p.bounds()).toEqual([0, 4]);
    p.setRange([6, 99]);
    expect(p.range).toEqual([6, 10]);
    expect(p.time).toBe(6);
  });
  test('one wholly outside, or over the whole capture, is no range', () => {
    const p = createPlayhead();
    p.setTimebase(times);
    p.setRange([11, 12]);
    expect(p.range).toBe(null);
    expect(p.loop).toBe(false);
    p.setRange([-1, 20]);
    expect(p.range).toBe(null);
  });
});
