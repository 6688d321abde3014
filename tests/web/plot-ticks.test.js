// A plot's y axis keeps labelled ticks when the plot is short: uPlot takes the smallest of its
// increments (1, 2, 2.5, 5 x 10^n) whose ticks lie at least `space` px apart, and with its 30 px
// a 104 px plot of -4.6..4.6 deg (a skeleton segment's Roll, walk_01) got one every 5 deg: a
// single label, "0".
import { describe, expect, it } from 'vitest';
import { plotOptions } from '../../web/app/plots/options.js';

const group = { id: 'g', unit: 'deg', series: [{ label: 'Roll', values: new Float64Array(2), color: '#fff' }] };

describe('the y axis of a short plot', () => {
  it('admits ticks close enough for two or more labels', () => {
    const y = plotOptions({ group, width: 500, range: () => [0, 1], plugins: [] }).axes[1];
    const dim = 104;
    const space = y.space(null, 1, -4.6, 4.6, dim);
    const pxPerDeg = dim / 9.2;
    expect(2.5 * pxPerDeg).toBeGreaterThanOrEqual(space); // -2.5, 0, 2.5
    // A tall plot keeps uPlot's own spacing.
    expect(y.space(null, 1, -4.6, 4.6, 400)).toBe(30);
  });
});
