// Presentation mode and the theme switch. Presentation: fullscreen where the browser allows (a
// click or key may ask; a link cannot), type scaled to the screen (styles/present.css sets the
// root size; the plots follow through setPlotStyle), only the essential controls, and the 3D view
// or one chosen plot large (any plot of the capture: one not shown yet is shown), or both with the
// plots sized to fit. The theme (dark or light) is remembered in localStorage.
import { redrawPlots, setPlotStyle, usualPlotHeight } from '../plots/options.js';
import { THEME_NAMES, setTheme, themeName } from '../theme.js';

const THEME_KEY = 'sixdof-theme';
const BASE_FONT_PX = 15; // the page's usual root size (styles/base.css)
const SCENE = 'scene'; // the focus picker: the 3D view large
const BOTH = 'both'; // the 3D view and the plots
// Plots shrink to fit the panel down to this share of their usual height, and never below their
// height outside presentation.
const FIT_MIN = 2 / 3;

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

// A plot group's heading as its card would have it (plots/card.js): the item, the title and unit.
function groupHeading(g) {
  const title = g.title ? g.title + (g.unit ? ` (${g.unit})` : '') : '';
  return [g.item.label, title].filter(Boolean).join(' · ');
}

// The open capture's plot groups without a card now, as [group id, heading], in file order.
function hiddenGroups(store, shown) {
  const ids = new Set(shown.map(([id]) => id));
  return (store.model?.groups ?? []).filter((g) => !ids.has(g.id)).map((g) => [g.id, groupHeading(g)]);
}

// A card's header, padding and border in px: its height less its plot's (none before it is drawn).
const cardChrome = (card) => card.getBoundingClientRect().height - (card.querySelector('.uplot')?.getBoundingClientRect().height ?? 0);

// With the 3D view beside them, a height for every plot: one at which all the shown cards fit the
// panel whole, or else one at which the first cards fill it exactly, as many as can at `least` px
// or more (the rest scroll in below); null where `usual` fits. The type grows more than the panel
// does in presentation, so at the usual height the last card that fitted outside presentation
// was cut off at the panel's bottom edge, its time axis hidden.
function fitHeight(panel, usual, least) {
  const room = panel.getBoundingClientRect().height;
  const chrome = [...panel.querySelectorAll('.plot-card')].map(cardChrome);
  let used = 0;
  let height = null;
  for (let k = 1; k <= chrome.length; k++) {
    used += chrome[k - 1];
    const share = Math.floor((room - used) / k);
    if (share < least) break;
    height = k === chrome.length ? Math.min(share, usual) : share;
  }
  return height === usual ? null : height;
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
// plotsPanel: the Plots tab's panel; store: the open capture's plot groups, to show one that is
// not shown yet; onChange(on): after each switch (the address keeps it).
// About 100 lines: the mode, the focus and the sizing share one state and one layout pass.
export function createPresentation({ button, themeButton, focus, plotsPanel, store, onChange }) {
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

  // The plots' type, the chosen plot's height or, with both views, the height that fits the
  // panel, once the layout has settled.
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
      const usual = usualPlotHeight(scale);
      const height = on && chosen === BOTH ? fitHeight(plotsPanel, usual, Math.max(usual * FIT_MIN, usualPlotHeight(1))) : null;
      setPlotStyle({ scale, focus: plotFocus, height });
    });
  }

  // The picker's entries: the 3D view, both, each plot shown now, then under "Not shown" every
  // other plot group of the capture (choosing one shows it: see the change listener). Only a
  // plot with a card can stay chosen; else the 3D view (or both, for a capture without one).
  function fillFocus() {
    const shown = [[SCENE, '3D view'], [BOTH, '3D view and plots'], ...plotCards(plotsPanel)];
    const hidden = hiddenGroups(store, shown);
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
