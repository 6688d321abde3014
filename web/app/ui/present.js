// Presentation mode and the theme switch. Presentation: fullscreen where the browser allows (a
// click or key may ask; a link cannot), type scaled to the screen (styles/present.css sets the
// root size; the plots follow through setPlotStyle), only the essential controls, and the 3D view
// or one chosen plot large. The theme (dark or light) is remembered in localStorage.
import { redrawPlots, setPlotStyle } from '../plots/options.js';
import { THEME_NAMES, setTheme, themeName } from '../theme.js';

const THEME_KEY = 'sixdof-theme';
const BASE_FONT_PX = 15; // the page's usual root size (styles/base.css)
const SCENE = 'scene'; // the focus picker: the 3D view large
const BOTH = 'both'; // the 3D view and the plots

function storedTheme() {
  try {
    return localStorage.getItem(THEME_KEY);
  } catch {
    return null; // storage refused (privacy settings, sandboxed frame)
  }
}

// The plot cards now, as [group id, heading]; the DOM is what is shown.
function plotCards(list) {
  return [...list.querySelectorAll('.plot-card')].map((card) => [
    card.dataset.group,
    [...card.querySelectorAll('.plot-item, .plot-title')].map((e) => e.textContent).filter(Boolean).join(' · '),
  ]);
}

// button: presentation on/off; themeButton: dark/light; focus: the <select> of what is large;
// plotsPanel: the Plots tab's panel; onChange(on): after each switch (the address keeps it).
// About 90 lines: the mode, the focus and the sizing share one state and one layout pass.
export function createPresentation({ button, themeButton, focus, plotsPanel, onChange }) {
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
    redrawPlots();
  }

  // The plots' type and the chosen plot's height, once the layout has settled.
  function layout() {
    cancelAnimationFrame(frame);
    frame = requestAnimationFrame(() => {
      const scale = on ? parseFloat(getComputedStyle(root).fontSize) / BASE_FONT_PX : 1;
      let target = null;
      for (const card of plotsPanel.querySelectorAll('.plot-card')) {
        const mine = on && card.dataset.group === chosen;
        card.classList.toggle('present-chosen', mine);
        if (mine) target = card;
      }
      let plotFocus = null;
      if (target) {
        const head = target.querySelector('.plot-head')?.offsetHeight ?? 0;
        plotFocus = { id: chosen, height: Math.max(150, plotsPanel.clientHeight - head - 24) };
      }
      setPlotStyle({ scale, focus: plotFocus });
    });
  }

  // The picker's entries: the 3D view, both, and each plot shown now.
  function fillFocus() {
    const entries = [[SCENE, '3D view'], [BOTH, '3D view and plots'], ...plotCards(plotsPanel)];
    if (!entries.some(([id]) => id === chosen)) chosen = document.body.classList.contains('no-3d') ? BOTH : SCENE;
    focus.replaceChildren(
      ...entries.map(([id, text]) => {
        const o = document.createElement('option');
        o.value = id;
        o.textContent = text;
        return o;
      }),
    );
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
  focus.addEventListener('change', () => {
    chosen = focus.value;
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
  const list = plotsPanel.querySelector('.plot-list') ?? plotsPanel;
  new MutationObserver(() => on && fillFocus()).observe(list, { childList: true });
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
