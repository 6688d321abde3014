// Presentation mode and the theme switch. Presentation: fullscreen where the browser allows (a
// click or key may ask; a link cannot), type scaled to the screen (styles/present.css sets the
// root size; the plots follow through plots.setStyle), only the essential controls, and the 3D
// view or one chosen plot large (any plot of the capture: one not shown yet is shown), or both with
// the plots sized to fit. The theme (dark or light) is remembered in localStorage. What it knows of
// the plots it asks the plots module (plots/index.js).
import { THEME_NAMES, setTheme, themeName } from '../theme.js';

const THEME_KEY = 'sixdof-theme';
const BASE_FONT_PX = 15; // the page's usual root size (styles/base.css)
const SCENE = 'scene'; // the focus picker: the 3D view large
const BOTH = 'both'; // the 3D view and the plots
// With the 3D view beside them, the plots shrink to fit the panel whole (the type grows more than
// the panel does in presentation) down to this share of their usual height, and never below their
// height outside presentation.
const FIT_MIN = 2 / 3;

function storedTheme() {
  try {
    return localStorage.getItem(THEME_KEY);
  } catch {
    return null; // storage refused (privacy settings, sandboxed frame)
  }
}

// An <option> per [value, text]; the text is user text (names from files).
function options(entries) {
  return entries.map(([id, text]) => {
    const o = document.createElement('option');
    o.value = id;
    o.textContent = text;
    return o;
  });
}

// button: presentation on/off; themeButton: dark/light; focus: the <select> of what is large;
// plots: the plots module (plots/index.js: list, unshown, on, setStyle, redraw); store: to show a
// plot group not shown yet; onChange(on): after each switch (the address keeps it).
export function createPresentation({ button, themeButton, focus, plots, store, onChange }) {
  const root = document.documentElement;
  let on = false;
  let fullscreenByUs = false;
  let chosen = SCENE;
  let frame = 0;

  function applyTheme(name) {
    setTheme(name);
    root.dataset.theme = name;
    themeButton.setAttribute('aria-pressed', String(name === 'light'));
    themeButton.title = name === 'light' ? 'Dark theme' : 'Light theme, for bright rooms';
    document.querySelector('meta[name="theme-color"]')?.setAttribute('content', name === 'light' ? '#f4f6f9' : '#0b0f14');
    plots.redraw();
  }

  // The plots' type, the chosen plot large or, with both views, the plots sized to fit the panel,
  // once the layout has settled.
  function layout() {
    cancelAnimationFrame(frame);
    frame = requestAnimationFrame(() => {
      const scale = on ? parseFloat(getComputedStyle(root).fontSize) / BASE_FONT_PX : 1;
      plots.setStyle({ scale, focus: on ? chosen : null, fit: on && chosen === BOTH ? FIT_MIN : null });
    });
  }

  // The picker's entries: the 3D view, both, each plot shown now, then under "Not shown" every
  // other plot group of the capture (choosing one shows it: see the change listener). Only a
  // plot with a card can stay chosen; else the 3D view (or both, for a capture without one).
  function fillFocus() {
    const shown = [[SCENE, '3D view'], [BOTH, '3D view and plots'], ...plots.list().map((p) => [p.id, p.heading])];
    const hidden = plots.unshown().map((p) => [p.id, p.heading]);
    if (!shown.some(([id]) => id === chosen)) chosen = document.body.classList.contains('no-3d') ? BOTH : SCENE;
    const more = document.createElement('optgroup');
    more.label = 'Not shown';
    more.append(...options(hidden));
    focus.replaceChildren(...options(shown), ...(hidden.length ? [more] : []));
    focus.value = chosen;
    document.body.dataset.presentFocus = chosen === SCENE || chosen === BOTH ? chosen : 'plot';
    layout();
  }

  function set(want, { fullscreen = false } = {}) {
    want = !!want;
    if (want === on) return on;
    on = want;
    root.classList.toggle('presenting', on);
    document.body.classList.toggle('presenting', on);
    button.setAttribute('aria-pressed', String(on));
    button.title = on ? 'Leave presentation (Esc or P)' : 'Presentation mode: large type, fullscreen (P)';
    button.setAttribute('aria-label', on ? 'Exit presentation' : 'Present'); // the name where the label hides
    const label = button.querySelector('.label');
    if (label) label.textContent = on ? 'Exit' : 'Present';
    if (on && fullscreen && document.fullscreenEnabled && !document.fullscreenElement) {
      fullscreenByUs = true;
      root.requestFullscreen().catch(() => (fullscreenByUs = false));
    } else if (!on && fullscreenByUs && document.fullscreenElement) {
      document.exitFullscreen().catch(() => null);
    }
    if (!on) fullscreenByUs = false;
    fillFocus();
    onChange?.(on);
    return on;
  }

  button.addEventListener('click', () => set(!on, { fullscreen: true }));
  themeButton.addEventListener('click', () => {
    const next = themeName() === 'light' ? 'dark' : 'light';
    applyTheme(next);
    try {
      localStorage.setItem(THEME_KEY, next);
    } catch {
      // not remembered; the switch still holds for this page
    }
  });
  // An entry under "Not shown" is shown first (the plots add its card at once, on the store's
  // 'visible'), so that it can be the one shown large. It stays shown after the presentation.
  focus.addEventListener('change', () => {
    chosen = focus.value;
    if (focus.selectedOptions[0]?.parentElement.tagName === 'OPTGROUP') store.setVisible(chosen, true);
    fillFocus();
  });
  // Leaving fullscreen by the browser's own Esc leaves presentation too.
  document.addEventListener('fullscreenchange', () => {
    if (!document.fullscreenElement && fullscreenByUs) {
      fullscreenByUs = false;
      set(false);
    }
  });
  // Plots come and go (Channels, derived series): the picker follows.
  plots.on(() => on && fillFocus());
  window.addEventListener('resize', () => on && layout());

  const stored = storedTheme();
  applyTheme(THEME_NAMES.includes(stored) ? stored : 'dark');

  return {
    get on() {
      return on;
    },
    set,
    toggle: () => set(!on, { fullscreen: true }),
    get theme() {
      return themeName();
    },
    // 'dark' or 'light'; false for another name.
    setTheme(name) {
      if (!THEME_NAMES.includes(name)) return false;
      applyTheme(name);
      return true;
    },
  };
}
