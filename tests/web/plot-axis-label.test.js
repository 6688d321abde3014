// A plot's y axis label where the plot is too short for it: "no unit in file" (an analog
// channel's axis) drawn along a plot shorter than the text ran past both its ends ("o unit in f",
// the C3D sample_02 FX1 plot at 1280x720). It is drawn only where it fits, its room given back
// to the plot else, and the card is told, to say it in its header.
import { describe, expect, it } from 'vitest';
import { fittedLabel, plotOptions } from '../../web/app/plots/options.js';

const group = { id: 'c0:values', unit: '', unitNote: 'no unit in file', series: [{ label: 'FX1', values: new Float64Array(2), color: '#fff' }] };
const CHAR_PX = 7; // the text's width a character, as the fake context measures it

// The y axis as uPlot holds it, and a draw of its label on a plot `height` px high: what the
// label function returns, the room the axis keeps for it after, and what the card was told.
function axisOn() {
  const told = [];
  const opts = plotOptions({ group, width: 500, range: () => [0, 1], plugins: [], onAxisLabel: (shown) => told.push(shown) });
  const axis = { ...opts.axes[1] };
  const u = { axes: [opts.axes[0], axis], ctx: { measureText: (t) => ({ width: t.length * CHAR_PX }) }, bbox: {}, root: { isConnected: false } };
  return {
    draw(height) {
      u.bbox.height = height;
      return { label: axis.label(u, 1), room: axis.labelSize, told: told.at(-1) };
    },
  };
}

describe('the y axis label', () => {
  it('is the text where it fits the plot, else nothing', () => {
    const width = (t) => t.length * CHAR_PX;
    expect(fittedLabel('no unit in file', width, 200)).toBe('no unit in file');
    expect(fittedLabel('no unit in file', width, 15 * CHAR_PX)).toBe('no unit in file');
    expect(fittedLabel('no unit in file', width, 15 * CHAR_PX - 1)).toBe('');
    expect(fittedLabel('N', width, 20)).toBe('N');
  });

  it("on a short plot gives its room back and tells the card, and takes it again on a tall one", () => {
    const axis = axisOn();
    const tall = axis.draw(200);
    expect(tall.label).toBe('no unit in file');
    expect(tall.room).toBeGreaterThan(0);
    expect(tall.told).toBe('no unit in file');
    const short = axis.draw(60); // 105 px of text along 60 px
    expect(short).toEqual({ label: '', room: 0, told: '' });
    expect(axis.draw(200)).toEqual(tall);
  });
});
