// The viewer's colours for what is drawn from script (3D view, plot canvases, exported pictures),
// in a dark and a light theme; the page's own colours are CSS variables (styles/, light.css).
// SCENE, PLOT and PLOTS_IMAGE are live: setTheme() rewrites them, and themed() materials follow.
export const AXIS = { x: '#ff6b6b', y: '#69db7c', z: '#4dabf7' };
export const PALETTE = ['#4dabf7', '#ffa94d', '#69db7c', '#f783ac', '#b197fc', '#ffd43b', '#3bc9db', '#ff8787'];
export const paletteColor = (i) => PALETTE[i % PALETTE.length];
export const ANGLE_COLORS = ['#ffa94d', '#da77f2', '#3bc9db'];
export const RESIDUAL_COLOR = '#ffd43b';
export const MARKER_ITEM_COLOR = '#e9ecef'; // a marker's swatch in the lists

// Markers in 3D by their Type column (QTM 2024 exports); without one, the first colour.
export const MARKER_TYPE_COLORS = { Measured: '#a5d8ff', Mixed: '#ffa94d', Virtual: '#da77f2', 'Gap-filled': '#ffd43b' };
export const MARKER_DEFAULT_COLOR = '#a5d8ff';

const FONT_FAMILY = 'system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';

const THEMES = {
  dark: {
    scene: { background: 0x0b0f14, gridMinor: 0x5b6b7d, gridMajor: 0x8596a8 },
    plot: {
      axis: '#aab6c3',
      grid: 'rgba(140,160,180,0.14)',
      eventStroke: 'rgba(255, 212, 59, 0.75)',
      eventFill: 'rgba(255, 212, 59, 0.95)',
    },
    image: { background: '#111820', title: '#eef3f8', rule: '#2a3644' },
  },
  light: {
    scene: { background: 0xf4f6f9, gridMinor: 0x8a97a6, gridMajor: 0x4f5d6d },
    plot: {
      axis: '#2f3b48',
      grid: 'rgba(60,80,100,0.18)',
      eventStroke: 'rgba(200, 130, 0, 0.8)',
      eventFill: 'rgba(200, 130, 0, 0.95)',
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
const materials = new Map(); // three.js material -> SCENE key of its colour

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
  for (const [mat, key] of materials) mat.color.set(SCENE[key]);
  for (const fn of listeners) fn(name);
  return true;
}

// fn(name) after each theme change; returns the unsubscribe function.
export function onThemeChange(fn) {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

// A material whose colour is SCENE[key] now and after each theme change, until it is disposed.
export function themed(material, key) {
  material.color.set(SCENE[key]);
  materials.set(material, key);
  material.addEventListener('dispose', () => materials.delete(material));
  return material;
}
