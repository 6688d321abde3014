// A range snapped to the events or the cycles (web/app/ui/range-snap.js): each end to the nearest
// event, the end past the start where both meet one event; the Cycle select's choices, every cycle
// of a side first, each cycle from its first event to the next.
import { describe, expect, it } from 'vitest';
import { cycleRanges, snapToEvents } from '../../web/app/ui/range-snap.js';

describe('snapToEvents', () => {
  const times = [2.5, 0.4, 1.25, 1.3, 0.4, NaN];
  it('moves each end to the nearest event', () => {
    expect(snapToEvents([0.5, 1.24], times)).toEqual([0.4, 1.25]);
    expect(snapToEvents([1.28, 9], times)).toEqual([1.3, 2.5]);
    expect(snapToEvents([-3, 0.1], times)).toEqual([0.4, 1.25]); // both at one event: the end at the next
    expect(snapToEvents([2.6, 3], times)).toEqual([1.3, 2.5]); // past the last: the last two
  });
  it('needs two distinct events', () => {
    expect(snapToEvents([0, 1], [0.4, 0.4])).toBe(null);
    expect(snapToEvents([0, 1], [])).toBe(null);
  });
});

describe('cycleRanges', () => {
  it("offers each side's every cycle, then each cycle, by its events' own times", () => {
    const cycles = [
      { index: 0, number: 1, context: 'Left', start: 0.0333, end: 0.7191 },
      { index: 1, number: 1, context: 'Right', start: 0.3762, end: 1.0624 },
      { index: 2, number: 2, context: 'Left', start: 0.7191, end: 1.3983 },
    ];
    expect(cycleRanges(cycles)).toEqual([
      { value: 'all:Left', label: 'Every Left cycle · 0.033–1.398 s', range: [0.0333, 1.3983] },
      { value: '0', label: 'Left 1 · 0.033–0.719 s', range: [0.0333, 0.7191] },
      { value: '1', label: 'Right 1 · 0.376–1.062 s', range: [0.3762, 1.0624] },
      { value: '2', label: 'Left 2 · 0.719–1.398 s', range: [0.7191, 1.3983] },
    ]);
    expect(cycleRanges([])).toEqual([]);
  });
});
