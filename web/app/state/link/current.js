// The view now, as a link's state (codec.js), kept in the address bar's hash with
// history.replaceState: never a new history entry, at most a few writes a second.
import { isFrameItem } from '../model.js';
import { isLocalFile, isUrl } from '../source.js';
import { formatLink } from './codec.js';
import { fileHash } from './file-hash.js';

const WRITE_EVERY_MS = 250;
const WRITE_PLAYING_MS = 2000;

// { cmp: [href...] | cmpFile: [name...], align } of the open comparison (state/compare.js), or {}.
export function compareState(comparison) {
  const c = comparison?.current;
  if (!c) return {};
  const v = { align: c.align };
  if (c.sources.every((s) => isUrl(s))) v.cmp = c.sources.map(String);
  else v.cmpFile = c.sources.map((s) => s?.name ?? 'file');
  return v;
}

// Where the open capture came from, as a link says it: { src } for URLs (none for the demo),
// { file } for local files (fileId: the first file's { name, size, hash } once hashed).
function sourceState(model, { demoHref, fileId }) {
  const src = model.source.source;
  const set = model.source.sources;
  const href = (s) => new URL(String(s), location.href).href;
  if (set) {
    if (set.every((s) => isUrl(s.source))) return { src: set.map((s) => href(s.source)) };
    const others = set.slice(1).map((s) => s.name);
    if (fileId) return { file: { ...fileId, with: others } };
    return isLocalFile(src) ? { file: { name: set[0].name, size: src.size, hash: '', with: others } } : {};
  }
  if (isUrl(src)) return href(src) === demoHref ? {} : { src: [href(src)] };
  if (fileId) return { file: fileId };
  return isLocalFile(src) ? { file: { name: model.source.name, size: src.size, hash: '' } } : {};
}

// The events a link carries (state/events.js), or null while they are the files' own: each
// { name, context, source, time[, file] }, its file left out for the time base's.
export function eventsState(events, model) {
  if (!events?.edited) return null;
  return events.events.map((e) => ({ name: e.name, context: e.context, source: e.source, time: e.time, ...(e.file !== model.base ? { file: e.file } : {}) }));
}

// The view now, as formatLink takes it; null with nothing open. derived: the derived series'
// SPECs; plots: the custom plots' plot= token lists; present: false, or presentation mode on with
// Show's choice ('scene', 'both' or a plot group { item, quantity }).
// cycles: state/cycles.js (its plots over % of cycle and what a cycle is), or null; events:
// state/events.js; seg: the segments' definitions (state/segments.js).
export function currentState(store, playhead, { demoHref, fileId = null, seg = [], derived = [], present = false, plots = [], comparison = null, cycles = null, events = null }) {
  const m = store.model;
  if (!m) return null;
  return {
    ...sourceState(m, { demoHref, fileId }),
    t: playhead.time,
    range: playhead.range,
    loop: playhead.loop,
    speed: playhead.speed,
    ...(store.camera ? { cam: store.camera } : {}),
    show: m.groups.filter((g) => store.isVisible(g.id)).map((g) => ({ item: g.item.id, quantity: g.quantity })),
    ...(seg.length ? { seg } : {}),
    derived,
    present: present === 'scene' ? true : present, // the link's word for the 3D view large
    mesh: store.settings.meshLinks,
    ref: m.items.find((it) => isFrameItem(it) && it.id === store.settings.referenceFrame)?.name,
    ...(store.settings.trailSeconds !== store.defaultTrailSeconds ? { trail: store.settings.trailSeconds } : {}),
    plots,
    ...compareState(comparison),
    ...(cycles?.percent.length ? { pct: cycles.percent } : {}),
    ...(cycles?.by ? { cycby: cycles.by } : {}),
    ...(eventsState(events, m) ? { events: eventsState(events, m) } : {}),
    ...(events?.discarded ? { discarded: true } : {}),
  };
}

// The address, kept current. custom: plots/custom.js (its params: plot= values, one per plot;
// on(fn): told when they change); comparison: state/compare.js; held: write nothing until
// release() (a local file's link stays in the address bar until that file is given).
//
// Listener order does not matter here: every change only schedules a write, and the write runs
// from a timer, after the event that caused it has reached every listener, and reads the whole
// view anew. So a view that reacts to the same event, registered before or after these listeners,
// has reacted by the time its state is written.
// presenting(): false, or Show's choice in presentation (currentState's present); events:
// state/events.js (its list, once edited); segments: state/segments.js.
export function createAddress({ store, playhead, demoUrl, deriver, presenting = () => false, custom = null, comparison = null, cycles = null, events = null, segments = null, held = false }) {
  const demoHref = new URL(demoUrl, location.href).href;
  let identity = null; // { model, id: Promise of { name, size, hash }, known: its value once hashed }
  let timer = 0;
  let due = 0; // when the pending write runs

  // The local file's { name, size, hash } of `model` (the first of a measurement's files), hashed
  // once per model; null for a capture from a URL.
  function identify(model) {
    const src = model.source.source;
    if (!isLocalFile(src)) return Promise.resolve(null);
    if (identity?.model !== model) {
      const entry = { model, known: null };
      const name = model.source.sources?.[0].name ?? model.source.name;
      entry.id = fileHash(src).then((hash) => (entry.known = { name, size: src.size, hash }));
      entry.id.then(schedule, (err) => console.warn('[viewer] could not hash the file:', err));
      identity = entry;
    }
    return identity.id;
  }

  const state = () =>
    currentState(store, playhead, {
      demoHref,
      fileId: identity?.model === store.model ? identity.known : null,
      seg: segments?.definitions ?? [],
      derived: deriver.specs,
      present: presenting(),
      plots: custom?.params ?? [],
      comparison,
      cycles,
      events,
    });

  function write() {
    timer = 0;
    if (held) return;
    const v = state();
    if (!v) return;
    const hash = `#${formatLink(v)}`;
    if (hash !== location.hash) history.replaceState(history.state, '', hash);
  }
  // While playing the time changes every frame: the address follows every WRITE_PLAYING_MS
  // (each write is a same-document navigation, which reloads the page's icon), and at once on pause.
  function schedule() {
    if (held) return;
    const at = performance.now() + (playhead.playing ? WRITE_PLAYING_MS : WRITE_EVERY_MS);
    if (timer && due <= at) return;
    clearTimeout(timer);
    due = at;
    timer = setTimeout(write, at - performance.now());
  }

  store.on('capture', (model) => {
    identify(model).catch(() => null); // said by identify
    schedule();
  });
  store.on('visible', schedule);
  store.on('camera', schedule);
  store.on('derived', schedule);
  store.on('settings', (s, key) => (key === 'referenceFrame' || key === 'trailSeconds') && schedule());
  custom?.on(schedule);
  comparison?.on('change', schedule);
  comparison?.on('offset', schedule);
  cycles?.on('mode', schedule);
  cycles?.on('change', schedule);
  events?.on('change', schedule);
  segments?.on('change', schedule);
  playhead.on('time', schedule);
  playhead.on('state', schedule);

  return {
    state,
    identify,
    schedule,
    // Writes the address now (Copy link) unless held.
    write,
    release() {
      held = false;
      schedule();
    },
  };
}
