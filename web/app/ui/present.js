// Presentation mode and the theme switch. Presentation: fullscreen where the browser allows (a
// click or key may ask; a link cannot), type scaled to the screen (styles/present.css sets the
// root size; the plots follow through plots.setStyle, their type larger still), only the essential
// controls, the 3D view's settings (Follow, Frame, Shape, Trail, Names) in one compact menu, and
// the 3D view or one chosen plot large (any plot of the capture: one not shown yet is shown), or
// both with the plots sized to fit and a cue when more are below. The theme (dark or light) is
// remembered in localStorage. What it knows of the plots it asks the plots module (plots/index.js).
import { THEME_NAMES, setTheme, themeName } from '../theme.js';

const THEME_KEY = 'sixdof-theme';
const BASE_FONT_PX = 15; // the page's usual root size (styles/base.css)
const SCENE = 'scene'; // the focus picker: the 3D view large
const BOTH = 'both'; // the 3D view and the plots
// With the 3D view beside them, the plots shrink to fit the panel whole (the type grows more than
// the panel does in presentation) down to this share of their usual height, and never below their
// height outside presentation.
const FIT_MIN = 2 / 3;
// The plots' type against the page's in presentation: their ticks at 13 px x 1.5 of the 15 px page
// type, 2.9 % of a 16:9 screen's height (the root size is 2.2 % of it), from the back of a room.
const PLOT_TYPE = 1.5;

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

// The 3D toolbar's ⋯ menu (ui/view-tools.js) holds Shape, Frame, Trail and Names; in
// presentation Follow joins them there (the same control, moved), and the menu is the toolbar's
// only other entry at every width (styles/present.css). tools: { follow: Follow's field, more: the
// ⋯ button, menu: the menu, close(): closes it (ui/view-tools.js closeMenu) }. Each switch closes
// it: a menu opened in one layout is not left open in the other.
function toolsMenu({ follow, more, menu, close }) {
  const title = more.title;
  return (on) => {
    close();
    if (on) menu.prepend(follow);
    else more.before(follow);
    more.title = on ? 'Follow, frame, shape, trail and names' : title;
  };
}

// "N more plots below" under the Plots panel (a button: it scrolls the next one to the top) while
// it has cards out of sight below (their top edge at most SLIVER_PX into the panel: the plots are
// fitted to it to a fraction of a pixel). wanted(): whether the cue is asked for now (presentation,
// both views).
const SLIVER_PX = 4;
function moreBelow(panel, cue, wanted) {
  const below = () => {
    const bottom = panel.getBoundingClientRect().bottom;
    return [...panel.querySelectorAll('.plot-card')].filter((c) => c.getBoundingClientRect().top > bottom - SLIVER_PX);
  };
  function update() {
    const hidden = wanted() ? below() : [];
    cue.dataset.count = String(hidden.length); // 0: styles/present.css keeps its room, unseen
    cue.textContent = hidden.length === 1 ? '1 more plot below' : `${hidden.length} more plots below`;
  }
  panel.addEventListener('scroll', update, { passive: true });
  cue.addEventListener('click', () => {
    const next = below()[0];
    if (next) panel.scrollBy({ top: next.getBoundingClientRect().top - panel.getBoundingClientRect().top, behavior: 'smooth' });
  });
  return update;
}

// button: presentation on/off; themeButton: dark/light; focus: the <select> of what is large;
// plots: the plots module (plots/index.js: list, unshown, on, setStyle, redraw); store: to show a
// plot group not shown yet and to name a plot's group; tools: the 3D toolbar's menu (toolsMenu);
// panel, cue: the Plots panel and its "more below" button (moreBelow); onChange(on): after each
// switch and each choice of Show (the address keeps them).
export function createPresentation({ button, themeButton, focus, plots, store, tools, panel, cue, onChange }) {
  const root = document.documentElement;
  let on = false;
  let fullscreenByUs = false;
  let chosen = SCENE;
  let frame = 0;
  const moveTools = toolsMenu(tools);
  const cueUpdate = moreBelow(panel, cue, () => on && chosen === BOTH);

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
      const scale = on ? (parseFloat(getComputedStyle(root).fontSize) / BASE_FONT_PX) * PLOT_TYPE : 1;
      plots.setStyle({ scale, focus: on ? chosen : null, fit: on && chosen === BOTH ? FIT_MIN : null });
      requestAnimationFrame(cueUpdate); // once the plots have their new sizes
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
    moveTools(on);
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
    onChange?.(on);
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
    // What Show has large: 'scene', 'both' or the chosen plot's group { item, quantity }.
    get show() {
      const group = store.model?.groups.find((g) => g.id === chosen);
      return group ? { item: group.item.id, quantity: group.quantity } : chosen;
    },
    // Sets what Show has large (a link's choice, once its capture is open): 'both', a plot group
    // { item, quantity } of the capture (shown if it is not), else the 3D view.
    setShow(show) {
      const group = show?.item ? store.model?.groups.find((g) => g.item.id === show.item && g.quantity === show.quantity) : null;
      if (group && !plots.list().some((p) => p.id === group.id)) store.setVisible(group.id, true);
      chosen = group?.id ?? (show === BOTH ? BOTH : SCENE);
      fillFocus();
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
