// The light theme's series inks (web/app/theme.js ink, lightInk): every series colour of the
// viewer stands at least 4.5:1 (its legend name is text in it) against the light backgrounds,
// keeps its hue, and the dark theme draws the colours as they are.
import { afterEach, describe, expect, it } from 'vitest';
import { ANGLE_COLORS, AXIS, PALETTE, RESIDUAL_COLOR, contrast, ink, lightInk, setTheme } from '../../web/app/theme.js';

const COLORS = [...Object.values(AXIS), ...ANGLE_COLORS, ...PALETTE, RESIDUAL_COLOR];
const hue = (hex) => {
  const [r, g, b] = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
  const max = Math.max(r, g, b), min = Math.min(r, g, b), d = max - min;
  if (!d) return 0;
  const h = max === r ? ((g - b) / d) % 6 : max === g ? (b - r) / d + 2 : (r - g) / d + 4;
  return (h * 60 + 360) % 360;
};

afterEach(() => setTheme('dark'));

describe('series inks on the light theme', () => {
  it('were too faint as they are (the fault): green and orange under 2:1 on #f4f6f9', () => {
    expect(contrast(AXIS.y, '#f4f6f9')).toBeLessThan(2);
    expect(contrast(ANGLE_COLORS[0], '#f4f6f9')).toBeLessThan(2);
  });

  it('stand 4.5:1 against both light backgrounds, in their own hue', () => {
    for (const c of COLORS) {
      const d = lightInk(c);
      for (const background of ['#f4f6f9', '#ffffff']) expect(contrast(d, background), `${c} -> ${d} on ${background}`).toBeGreaterThanOrEqual(4.5);
      const turn = Math.abs(hue(d) - hue(c));
      expect(Math.min(turn, 360 - turn), `${c} -> ${d}`).toBeLessThan(10); // HSL steps round to whole bytes
      if (contrast(c, '#f4f6f9') >= 4.5) expect(d).toBe(c); // dark enough already: left alone
    }
  });

  it('are the colours themselves on the dark theme, the light inks on the light one, alpha kept', () => {
    expect(ink(AXIS.y)).toBe(AXIS.y);
    setTheme('light');
    expect(ink(AXIS.y)).toBe(lightInk(AXIS.y));
    expect(ink(AXIS.y)).not.toBe(AXIS.y);
    expect(ink(`${AXIS.x}b3`)).toBe(`${lightInk(AXIS.x)}b3`);
    expect(ink('rgba(1, 2, 3, 0.5)')).toBe('rgba(1, 2, 3, 0.5)');
  });
});
