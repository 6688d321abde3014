// placeLabel (web/app/scene/labels.js): where a name, tick or body label shows, the rule the 3D
// view and the video export share.
import { describe, expect, it } from 'vitest';
import { placeLabel } from '../../web/app/scene/labels.js';

const W = 800, H = 600;
const body = { stack: true, declutter: false, background: false };
const marker = { stack: false, declutter: true, background: false };
const tick = { stack: false, declutter: true, background: true };

describe('placeLabel', () => {
  it('places a label clear of everything where it is, and records its box', () => {
    const placed = [];
    expect(placeLabel(body, 100, 100, 80, 20, W, H, placed)).toBe(100);
    expect(placed).toHaveLength(1);
  });

  it("moves a body's name up to just above the names placed before it", () => {
    const placed = [];
    expect(placeLabel(body, 100, 100, 80, 20, W, H, placed)).toBe(100);
    // Its box (with the margin, 99..121 high) in the way: the next one's bottom a pixel above it.
    expect(placeLabel(body, 120, 104, 80, 20, W, H, placed)).toBe(99 - 20 - 2);
    // A third one overlapping both: above the second.
    expect(placeLabel(body, 110, 102, 80, 20, W, H, placed)).toBe(76 - 20 - 2);
    expect(placed).toHaveLength(3);
    const [a, b, c] = placed;
    const overlap = (p, q) => p[0] < q[2] && q[0] < p[2] && p[1] < q[3] && q[1] < p[3];
    expect([overlap(a, b), overlap(a, c), overlap(b, c)]).toEqual([false, false, false]);
  });

  it("keeps a body's name where it is, over the others, when moving up finds no clear place", () => {
    const placed = [[0, 0, W, 101]];
    expect(placeLabel(body, 100, 100, 80, 20, W, H, placed)).toBe(100);
    expect(placed).toHaveLength(2);
  });

  it('hides a decluttered name that overlaps one placed before it, and never moves it', () => {
    const placed = [];
    placeLabel(body, 100, 100, 80, 20, W, H, placed);
    expect(placeLabel(marker, 120, 104, 60, 16, W, H, placed)).toBeNull();
    expect(placeLabel(marker, 300, 104, 60, 16, W, H, placed)).toBe(104);
  });

  it('shows a grid tick only wholly inside the picture', () => {
    expect(placeLabel(tick, -1, 100, 30, 16, W, H, [])).toBeNull();
    expect(placeLabel(tick, 10, H - 15, 30, 16, W, H, [])).toBeNull();
    expect(placeLabel(tick, 10, 100, 30, 16, W, H, [])).toBe(100);
  });

  it('shows no label under a control over the view; a body name moves up past it only where that is clear', () => {
    const toolbar = [[0, 0, W, 60]];
    expect(placeLabel(marker, 100, 40, 60, 16, W, H, [], toolbar)).toBeNull();
    expect(placeLabel(body, 100, 40, 80, 20, W, H, [], toolbar)).toBeNull();
    const badge = [[90, 95, 200, 125]];
    expect(placeLabel(body, 100, 100, 80, 20, W, H, [], badge)).toBe(95 - 20 - 2);
  });
});

describe('fitText (the video export cuts a long name as the view does)', async () => {
  const { fitText } = await import('../../web/app/ui/video.js');
  // A context whose text is 10 px a code point.
  const g = { measureText: (t) => ({ width: 10 * Array.from(t).length }) };

  it('keeps a name that fits', () => {
    expect(fitText(g, 'aircraft', 80)).toBe('aircraft');
  });

  it('cuts a longer one to the longest start that fits with an ellipsis', () => {
    expect(fitText(g, '<img src=x onerror=alert(1)> gimbal', 80)).toBe('<img sr…');
  });

  it('never cuts an emoji in half', () => {
    const cut = fitText(g, '✈️🚁🚁🚁 drone', 40);
    expect(cut).toBe('✈️🚁…');
    expect(cut.isWellFormed()).toBe(true);
  });
});
