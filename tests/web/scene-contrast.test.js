// Every trail and line colour of the 3D view against its background, in both themes (WCAG's
// relative luminance and contrast ratio): the series colours trails are drawn in (bodies, marker
// groups past the palette, segments), the axes, bones, plate outlines and force arrows, each as
// the scene draws it (theme.js ink, trails.js trailColour), at a trail's newest end and at its
// oldest, faded end (trail-lines.js fadeFloor, which the trail shader computes alike).
import { Color } from 'three';
import { afterEach, describe, expect, it } from 'vitest';
import { AXIS, LINE_CONTRAST, PALETTE, SCENE, SCENE_LINES, THEME_NAMES, contrast, ink, markerGroups, setTheme } from '../../web/app/theme.js';
import { fadeFloor } from '../../web/app/scene/trail-lines.js';
import { trailColour } from '../../web/app/scene/trails.js';

const hex = (c) => `#${new Color(c).getHexString()}`; // a linear THREE.Color or a number, as sRGB hex
const background = () => hex(SCENE.background);
// Marker group colours: the palette, then the further hues of groups past it.
const groupColours = [...new Set(markerGroups(Array.from({ length: 40 }, (_, k) => `G${k}_a`)).map((g) => g.color))];
const SERIES = [...PALETTE, ...groupColours];
const LINES = [...Object.values(AXIS), ...Object.values(SCENE_LINES)];

afterEach(() => setTheme('dark'));

describe('trail and line contrast', () => {
  it('was under 3:1 in the light theme as drawn before (the fault): the palette itself, and a trail faded to 5% of its colour', () => {
    setTheme('light');
    expect(Math.min(...PALETTE.map((c) => contrast(c, background())))).toBeLessThan(1.5);
    const bg = new Color(SCENE.background);
    const old = bg.clone().lerp(new Color(PALETTE[0]), 0.05);
    expect(contrast(hex(old), background())).toBeLessThan(1.2);
  });

  for (const theme of THEME_NAMES) {
    it(`stands ${LINE_CONTRAST}:1 or more in the ${theme} theme: every line, every trail at both ends`, () => {
      setTheme(theme);
      const bg = background();
      for (const c of LINES) expect(contrast(ink(c), bg), `${c} as ${ink(c)} on ${bg}`).toBeGreaterThanOrEqual(LINE_CONTRAST);
      for (const c of SERIES) {
        const newest = trailColour(c);
        expect(contrast(hex(newest), bg), `trail ${c} as ${hex(newest)} on ${bg}`).toBeGreaterThanOrEqual(LINE_CONTRAST);
        expect(hex(newest)).toBe(ink(c)); // the colour of the item's lines in this theme
        const back = new Color(SCENE.background);
        const floor = fadeFloor(newest, back);
        expect(floor).toBeLessThan(1); // it does fade
        const oldest = back.clone().lerp(newest, floor);
        // Rounded to whole bytes as drawn: within 0.03 of the ratio.
        expect(contrast(hex(oldest), bg), `trail ${c}'s oldest end (${(floor * 100).toFixed(0)}% of it) on ${bg}`).toBeGreaterThanOrEqual(LINE_CONTRAST - 0.03);
      }
    });
  }
});
