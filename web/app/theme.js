// The viewer's colours for what is drawn from script (3D view, plot canvases, exported pictures),
// in a dark and a light theme; the page's own colours are CSS variables (styles/, light.css).
// SCENE, PLOT and PLOTS_IMAGE are live: setTheme() rewrites them, and themed() materials follow.
import { Color } from 'three';

export const AXIS = { x: '#ff6b6b', y: '#69db7c', z: '#4dabf7' };
export const PALETTE = ['#4dabf7', '#ffa94d', '#69db7c', '#f783ac', '#b197fc', '#ffd43b', '#3bc9db', '#ff8787'];
export const paletteColor = (i) => PALETTE[i % PALETTE.length];
export const ANGLE_COLORS = ['#ffa94d', '#da77f2', '#3bc9db'];
// 3.4:1 against the light theme's backgrounds (#fff, #f4f6f9), where ink() darkens it to 4.5:1,
// and 4.9:1 against the dark one's.
export const RESIDUAL_COLOR = '#b07d00';
// A cycle's side (plots/cycle-plot.js, the cycle table): Left and Right cycles in two colours on
// one % of cycle plot, red and blue (told apart without red-green vision), General a third; each
// through ink() on the light theme.
export const CYCLE_COLORS = { Left: '#ff6b6b', Right: '#4dabf7', General: '#b197fc' };
// A gait event's side (state/events.js context: the timeline's marks, the plots' lines, Info):
// the cycles' colours, so a Left strike and a Left cycle are drawn alike; through ink().
export const sideColor = (context) => ink(CYCLE_COLORS[context] ?? CYCLE_COLORS.General);
// What the 3D view draws as lines besides the series colours (skeleton bones, force plate
// outlines, force arrows); in the light theme, as every line there, in their ink().
export const SCENE_LINES = { bone: '#dfe6ee', plateOutline: '#8aa0b6', force: '#ffd43b' };
// Every line and trail of the 3D view stands at least this much against its background, in
// both themes (WCAG's for graphics); a trail's older end fades no further (scene/trail-lines.js).
export const LINE_CONTRAST = 3;

// The series colours above are made for the dark theme: on the light one's backgrounds (#fff,
// #f4f6f9) green and orange came to 1.9:1. ink(color) is `color` in the dark theme and, in the
// light one, the same hue darkened until it stands 4.5:1 against #f4f6f9 (what text needs: the
// legend names a series in its line's colour, so line and name share it). Keeps an alpha suffix
// (#rrggbbaa).
const LIGHT_BACKGROUND = '#f4f6f9';
const DARK_BACKGROUND = '#0b0f14'; // THEMES.dark.scene.background
const TEXT_CONTRAST = 4.5;
const inks = new Map();
// WCAG's relative luminance of '#rrggbb' (sRGB).
function luminance(hex) {
  const lin = (i) => {
    const v = parseInt(hex.slice(i, i + 2), 16) / 255;
    return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * lin(1) + 0.7152 * lin(3) + 0.0722 * lin(5);
}
export function contrast(a, b) {
  const [la, lb] = [luminance(a), luminance(b)];
  return (Math.max(la, lb) + 0.05) / (Math.min(la, lb) + 0.05);
}
export const ink = (color) => (current === 'light' ? lightInk(color) : color);
// The light theme's ink of `color`, whichever theme is on (for a CSS variable the theme picks).
export function lightInk(color) {
  if (!/^#[0-9a-f]{6}([0-9a-f]{2})?$/i.test(color)) return color;
  if (!inks.has(color)) {
    const c = new Color(color.slice(0, 7)); // HSL in sRGB, as the hex is
    const hsl = c.getHSL({});
    while (contrast(`#${c.getHexString()}`, LIGHT_BACKGROUND) < TEXT_CONTRAST && hsl.l > 0.02) {
      hsl.l -= 0.02;
      c.setHSL(hsl.h, hsl.s, hsl.l);
    }
    inks.set(color, `#${c.getHexString()}${color.slice(7)}`);
  }
  return inks.get(color);
}

// A marker name's group: the text before its first separator (L_KNEE -> L), else a side letter
// before a capitalised word (LShoulderTop -> L), else its leading word (HeadFront -> Head), else
// the whole name. `prefix` (markerPrefix) is left off first: Q_LShoulderTop -> L.
export function groupKey(name, prefix = '') {
  let s = String(name ?? '');
  if (prefix && s.startsWith(prefix)) s = s.slice(prefix.length);
  const sep = s.match(/^(.+?)[_\-. :]/);
  if (sep) return sep[1];
  const side = s.match(/^[LR](?=[A-Z][a-z])/);
  if (side) return side[0];
  const word = s.match(/^([A-Z]*[a-z]+)(?=[A-Z0-9])/);
  return word ? word[1] : s;
}

// The prefix every one of `names` starts with, up to and with its first separator ('Q_' of
// Q_LShoulderTop, Q_RKneeOut: a subject's or skeleton's name), or ''. Never a side (L_, R_):
// a capture of one side's markers still groups by what follows.
export function markerPrefix(names) {
  const first = String(names[0] ?? '').match(/^(.+?[_\-. :])./)?.[1];
  if (names.length < 2 || !first || /^(l|r|left|right)[_\-. :]$/i.test(first)) return '';
  return names.every((n) => String(n ?? '').startsWith(first)) ? first : '';
}

// The colour of each marker, by name group: names sharing a group key share a colour, each group
// (or lone name) a different one: the palette in turn, then further hues. The 3D view draws a
// marker in it and the lists and plots show it (its model item's colour). Returns
// [{ key, color }] per name.
export function markerGroups(names) {
  const keys = new Map();
  const prefix = markerPrefix(names);
  return names.map((n) => {
    const key = groupKey(n, prefix);
    if (!keys.has(key)) {
      const g = keys.size;
      const c = new Color(PALETTE[g % PALETTE.length]);
      if (g >= PALETTE.length) c.offsetHSL((Math.floor(g / PALETTE.length) * 0.382) % 1, 0, -0.08);
      // A further hue stands as the palette's do against the dark background (as text, 4.5:1).
      while (contrast(`#${c.getHexString()}`, DARK_BACKGROUND) < TEXT_CONTRAST) c.offsetHSL(0, 0, 0.02);
      keys.set(key, `#${c.getHexString()}`);
    }
    return { key, color: keys.get(key) };
  });
}

const FONT_FAMILY = 'system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';

const THEMES = {
  dark: {
    scene: { background: 0x0b0f14, gridMinor: 0x5b6b7d, gridMajor: 0x8596a8 },
    plot: {
      axis: '#aab6c3',
      grid: 'rgba(140,160,180,0.14)',
    },
    image: { background: '#111820', title: '#eef3f8', rule: '#2a3644' },
  },
  light: {
    scene: { background: 0xf4f6f9, gridMinor: 0x8a97a6, gridMajor: 0x4f5d6d },
    plot: {
      axis: '#2f3b48',
      grid: 'rgba(60,80,100,0.18)',
    },
    image: { background: '#ffffff', title: '#14202b', rule: '#cfd8e2' },
  },
};
export const THEME_NAMES = Object.keys(THEMES);

// The 3D view's background and grid lines (three.js colour numbers).
export const SCENE = { ...THEMES.dark.scene };
export const SCENE_BACKGROUND = THEMES.dark.scene.background; // the dark theme's, for a fixed use

// Plot canvases; fonts are set per plot from the text scale (plots/options.js).
export const PLOT = {
  ...THEMES.dark.plot,
  font: `13px ${FONT_FAMILY}`,
  labelFont: `600 13px ${FONT_FAMILY}`,
};
export const plotFont = (px, weight = '') => `${weight ? `${weight} ` : ''}${Math.round(px)}px ${FONT_FAMILY}`;

// The plots picture (Export): page background, heading text, the rule between plots.
export const PLOTS_IMAGE = { ...THEMES.dark.image };

let current = 'dark';
const listeners = new Set();
const materials = new Map(); // three.js material -> its colour now (a function of the theme)

export const themeName = () => current;

// Switches every live colour to theme `name` ('dark' or 'light') and tells the listeners;
// false for an unknown name.
export function setTheme(name) {
  const t = THEMES[name];
  if (!t) return false;
  if (name === current) return true;
  current = name;
  Object.assign(SCENE, t.scene);
  Object.assign(PLOT, t.plot);
  Object.assign(PLOTS_IMAGE, t.image);
  for (const [mat, colour] of materials) paint(mat, colour());
  for (const fn of listeners) fn(name);
  return true;
}

// fn(name) after each theme change; returns the unsubscribe function.
export function onThemeChange(fn) {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

function paint(material, colour) {
  material.color.set(colour);
  material.emissive?.set(colour);
}

function follow(material, colour) {
  paint(material, colour());
  materials.set(material, colour);
  material.addEventListener('dispose', () => materials.delete(material));
  return material;
}

// A material whose colour is SCENE[key] now and after each theme change, until it is disposed.
export const themed = (material, key) => follow(material, () => SCENE[key]);

// A material (of a line, an arrow) whose colour, and emissive colour if it has one, is ink(hex)
// now and after each theme change, until it is disposed.
export const inked = (material, hex) => follow(material, () => ink(hex));
