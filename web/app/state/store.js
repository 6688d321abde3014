// The store: the open capture's (or measurement's) model (state/model.js), which plot groups
// show, the derived series shown (state/derived.js), the view settings (trails, labels, follow)
// and the camera pose; views listen to its events.
import { createHub } from './hub.js';
import { plotOrder } from './model.js';

// Items whose plots show on open, in plotOrder (bodies, force plates, analog channels, segments,
// then markers); the rest wait in Channels, and the plots say how many are plotted.
export const MAX_PLOTTED_ITEMS = 8;
// Captures with more markers than this open with names off: dozens of names hide the points.
const MAX_NAMED_MARKERS = 12;
// ... and with trails of at most this long (s): dozens of 3 s trails tangle a runner.
const MANY_MARKERS_TRAIL = 0.5;

// The items a model opens with plotted: the first MAX_PLOTTED_ITEMS in plotOrder.
export const defaultPlotted = (model) => plotOrder(model.items).slice(0, MAX_PLOTTED_ITEMS);
// Of those, the groups shown: every group, but a force plate's force only (the vertical force a
// user opens plates for, beside the first markers; its moment and centre of pressure wait in
// Channels: three plots a plate pushed the markers off the page).
const shownOnOpen = (item, group) => item.type !== 'plate' || group.quantity === 'force';

// The 3D view's trail length (s) until one is chosen (a capture of many markers opens shorter).
const DEFAULT_TRAIL_SECONDS = 3;

// Events, with their arguments:
//   'capture'  (model)            a new capture replaced the old one
//   'visible'  (visibleMap)       plot groups were shown or hidden
//   'settings' (settings, key)    a view setting changed
//   'camera'   (pose, from)       the 3D camera moved
//   'reveal'   (groupId)          a plot group was asked for (shown, to be brought into sight)
//   'derived'  (list)             derived series were added or removed (a new capture clears them)
export function createStore() {
  const hub = createHub();
  let model = null;
  let visible = new Map();
  let camera = null;
  let derived = []; // deriveSeries results shown, in the order added
  // `labels` is what the Names box shows and the scene draws; `namesWanted` is the user's last
  // choice, which a capture with many markers overrides (off) until the user asks again.
  const settings = { trailSeconds: DEFAULT_TRAIL_SECONDS, labels: true, follow: '' };
  let namesWanted = true;
  let trailWanted = settings.trailSeconds; // the user's last trail length, as namesWanted
  let linkTrail = DEFAULT_TRAIL_SECONDS; // what the open capture opens with on a new page

  return {
    on: hub.on,
    get model() {
      return model;
    },
    get settings() {
      return settings;
    },
    // The user's own choice of Names (a capture of many markers turns them off until asked).
    get namesWanted() {
      return namesWanted;
    },
    // The trail length the open capture opens with on a new page (short for many markers): a
    // link writes trail= only for another.
    get defaultTrailSeconds() {
      return linkTrail;
    },
    // model: state/model.js's, of a capture or measurement opened (state/open-model.js).
    setModel(next) {
      model = next;
      visible = new Map();
      const plotted = new Set(defaultPlotted(model));
      for (const item of model.items) for (const g of item.groups) visible.set(g.id, plotted.has(item) && shownOnOpen(item, g));
      settings.follow = '';
      const markerCount = model.files.reduce((n, f) => n + (f.capture.markers?.length ?? 0), 0);
      settings.labels = namesWanted && markerCount <= MAX_NAMED_MARKERS;
      const many = markerCount > MAX_NAMED_MARKERS;
      settings.trailSeconds = many ? Math.min(trailWanted, MANY_MARKERS_TRAIL) : trailWanted;
      linkTrail = many ? Math.min(DEFAULT_TRAIL_SECONDS, MANY_MARKERS_TRAIL) : DEFAULT_TRAIL_SECONDS;
      derived = [];
      hub.emit('capture', model);
      hub.emit('visible', visible);
      hub.emit('derived', derived);
      return model;
    },
    isVisible: (id) => visible.get(id) === true,
    setVisible(ids, on) {
      let changed = false;
      for (const id of [].concat(ids)) {
        if (visible.has(id) && visible.get(id) !== !!on) {
          visible.set(id, !!on);
          changed = true;
        }
      }
      if (changed) hub.emit('visible', visible);
    },
    // The 3D camera pose { position: [x, y, z], target: [x, y, z] } in mm; `from` names who moved
    // it ('scene' when the user orbits, 'url' when a link restores it).
    setCamera(pose, from = '') {
      camera = pose;
      hub.emit('camera', pose, from);
    },
    get camera() {
      return camera;
    },
    get derived() {
      return derived;
    },
    // A deriveSeries result of the open capture, shown after the others (once per SPEC).
    addDerived(result) {
      if (derived.some((d) => d.spec === result.spec)) return;
      derived = [...derived, result];
      hub.emit('derived', derived);
    },
    removeDerived(spec) {
      const next = derived.filter((d) => d.spec !== spec);
      if (next.length === derived.length) return false;
      derived = next;
      hub.emit('derived', derived);
      return true;
    },
    // Shows a plot group and asks the views to bring it into sight (a click on a body or marker
    // in the 3D view).
    reveal(id) {
      this.setVisible(id, true);
      hub.emit('reveal', id);
    },
    // The user ticked or cleared Names: shown now, and the default for the next capture.
    setLabels(on) {
      namesWanted = !!on;
      this.set('labels', !!on);
    },
    set(key, value) {
      if (key === 'trailSeconds') trailWanted = value;
      if (settings[key] === value) return;
      settings[key] = value;
      hub.emit('settings', settings, key);
    },
    // { "<item label>": { position: true, angles: false, ... } }, in file order.
    visibleSummary() {
      const out = {};
      for (const item of model?.items ?? []) {
        out[item.label] = Object.fromEntries(item.groups.map((g) => [g.quantity, visible.get(g.id) === true]));
      }
      return out;
    },
  };
}
