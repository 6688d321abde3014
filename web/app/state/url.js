// Share links: the view lives in the address bar's hash, kept current with history.replaceState
// (never a new history entry, at most a few writes a second), and a link's view is restored
// through the playhead and the store once its capture is open.
import { bytes, round } from '../format.js';
import { fileHash } from './file-hash.js';
import { rawParams } from './hash.js';
import { isLocalFile, isUrl } from './source.js';
import { plotParams } from '../plots/custom-series.js';
import { isFrameItem } from './model.js';
import { applyCompare, compareView, decodeCompare, encodeCompare } from './url-compare.js';

const WRITE_EVERY_MS = 250;
const WRITE_PLAYING_MS = 2000;
const QUANTITY_CODE = { position: 'p', angles: 'a', residual: 'r', values: 'v' };

// The hash, as encodeView writes it and decodeView reads it:
//   #src=https://host/walk.tsv   the capture came from a URL (absent for the demo); a
//                                measurement from URLs: one src= per file, in order
//   #file=walk.tsv&size=1234&hash=s256:…   or a local file: name, size and a content hash
//   &with=walk_6D.tsv            a local measurement's other files, by name; one per file
//   &t=3.21                      current time, s (4 decimals)
//   &range=1.2,4.5               the looped/zoomed range, s (4 decimals; absent: everything)
//   &loop=1&speed=2              loop on, playback speed (absent: off, 1)
//   &cam=x,y,z,tx,ty,tz          camera position and orbit target, mm (1 decimal)
//   &show=b0p,b0a,b1p            visible plot groups: item id + p(osition), a(ngles), r(esidual), v(alues)
//   &derived=velocity%3Aaircraft,distance%3Ap%3Aq   derived series' SPECs in order, each URI-encoded
//   &present=1                   open in presentation mode (ui/present.js)
//   &mesh=BODY:URL               a mesh drawn for body BODY (scene/mesh.js); may repeat
//   &ref=BODY                    the 3D view seen from body (or segment) BODY's frame (scene/reference.js)
//   &plot=m0:x,m1:x              a custom plot's series (plots/custom-series.js); one per plot
//   &cmp=…&align=…&cmpoff=…      the compared capture and its alignment (state/url-compare.js)
export function encodeView(v) {
  const p = [];
  const enc = (s) => encodeURIComponent(s).replace(/%2C/gi, ',').replace(/%3A/gi, ':').replace(/%2F/gi, '/');
  for (const src of [].concat(v.src ?? [])) p.push(`src=${enc(src)}`);
  if (v.file) p.push(`file=${enc(v.file.name)}`, `size=${v.file.size}`, ...(v.file.hash ? [`hash=${enc(v.file.hash)}`] : []));
  for (const name of v.file?.with ?? []) p.push(`with=${enc(name)}`);
  if (v.t != null) p.push(`t=${round(v.t, 4)}`);
  if (v.range) p.push(`range=${round(v.range[0], 4)},${round(v.range[1], 4)}`);
  if (v.loop) p.push('loop=1');
  if (v.speed != null && v.speed !== 1) p.push(`speed=${v.speed}`);
  if (v.cam) p.push(`cam=${[...v.cam.position, ...v.cam.target].map((x) => round(x, 1)).join(',')}`);
  if (v.show) p.push(`show=${v.show.join(',')}`);
  if (v.derived?.length) p.push(`derived=${v.derived.map(encodeURIComponent).join(',')}`);
  if (v.present) p.push('present=1');
  for (const m of v.mesh ?? []) p.push(`mesh=${enc(m)}`);
  if (v.ref) p.push(`ref=${enc(v.ref)}`);
  for (const plot of v.plots ?? []) p.push(`plot=${plot}`); // already link-safe
  p.push(...encodeCompare(v));
  return p.join('&');
}

// The derived= SPECs, split before decoding (a SPEC may hold ',' encoded as %2C); [] when absent.
function derivedSpecs(hash) {
  const [raw] = rawParams(hash, 'derived');
  if (!raw) return [];
  try {
    return raw.split(',').filter(Boolean).map(decodeURIComponent);
  } catch {
    return []; // a malformed %-sequence: no SPECs rather than a broken page
  }
}

const nums = (s) => (s == null || s === '' ? [] : s.split(',').map(Number));
const allFinite = (a, n) => a.length === n && a.every(Number.isFinite);

export function decodeView(hash) {
  const q = new URLSearchParams(String(hash).replace(/^#/, ''));
  const v = {};
  const srcs = q.getAll('src').filter(Boolean);
  if (srcs.length) v.src = srcs.length === 1 ? srcs[0] : srcs;
  if (q.get('file')) v.file = { name: q.get('file'), size: Number(q.get('size')), hash: q.get('hash') || '', with: q.getAll('with').filter(Boolean) };
  const t = Number(q.get('t'));
  if (q.has('t') && Number.isFinite(t)) v.t = t;
  const r = nums(q.get('range'));
  if (allFinite(r, 2) && r[1] > r[0]) v.range = r;
  if (q.get('loop') === '1') v.loop = true;
  const speed = Number(q.get('speed'));
  if (q.has('speed') && speed > 0) v.speed = speed;
  const c = nums(q.get('cam'));
  if (allFinite(c, 6)) v.cam = { position: c.slice(0, 3), target: c.slice(3) };
  if (q.has('show')) v.show = q.get('show').split(',').filter(Boolean);
  const derived = derivedSpecs(hash);
  if (derived.length) v.derived = derived;
  if (q.get('present') === '1') v.present = true;
  if (q.has('mesh')) v.mesh = q.getAll('mesh');
  if (q.get('ref')) v.ref = q.get('ref');
  const plots = plotParams(hash);
  if (plots.length) v.plots = plots;
  return Object.assign(v, decodeCompare(hash, q));
}

const hasView = (v) => ['t', 'range', 'loop', 'speed', 'cam', 'show', 'derived', 'mesh', 'ref', 'plots', 'cmp', 'cmpFile'].some((k) => k in v);

const groupCode = (g) => `${g.item.id}${QUANTITY_CODE[g.quantity] ?? g.quantity}`;

// The view now, as encodeView takes it; null with nothing open. fileId: the open local file's
// { name, size, hash } once hashed; demoHref: the demo's address (left out of links); derived:
// the derived series' SPECs; comparison: state/compare.js.
function currentView(store, playhead, { demoHref, fileId, derived, present, plots, comparison }) {
  const m = store.model;
  if (!m) return null;
  const v = {};
  const src = m.source.source;
  const set = m.source.sources;
  if (set && set.every((s) => isUrl(s.source))) v.src = set.map((s) => new URL(String(s.source), location.href).href);
  else if (set && fileId) v.file = { ...fileId, with: set.slice(1).map((s) => s.name) };
  else if (set) {
    if (isLocalFile(src)) v.file = { name: set[0].name, size: src.size, hash: '', with: set.slice(1).map((s) => s.name) };
  } else if (isUrl(src)) {
    const href = new URL(String(src), location.href).href;
    if (href !== demoHref) v.src = href;
  } else if (fileId) v.file = fileId;
  else if (isLocalFile(src)) v.file = { name: m.source.name, size: src.size, hash: '' };
  v.t = playhead.time;
  v.range = playhead.range;
  v.loop = playhead.loop;
  v.speed = playhead.speed;
  if (store.camera) v.cam = store.camera;
  v.show = m.groups.filter((g) => store.isVisible(g.id)).map(groupCode);
  v.derived = derived;
  v.present = present;
  v.mesh = store.settings.meshLinks;
  v.ref = m.items.find((it) => isFrameItem(it) && it.id === store.settings.referenceFrame)?.name;
  v.plots = plots;
  return Object.assign(v, compareView(comparison));
}

// A link's derived SPECs, each on its own (one that does not fit the file leaves the others),
// and one notice for all that failed once every one is answered: one at a time, each notice
// replaced the one before, and a link with two bad SPECs said only the last.
function addDerived(specs, store, deriver, notice) {
  const model = store.model;
  const asked = deriver.addAll(specs, { reveal: false, notify: false }).map((p, i) => p.then(() => null, (e) => ({ spec: specs[i], e })));
  Promise.all(asked).then((answers) => {
    const failed = answers.filter(Boolean);
    if (store.model !== model) return; // another capture opened meanwhile
    if (failed.length === 1) notice.show(`Could not add “${failed[0].spec}”`, failed[0].e?.message ?? String(failed[0].e), 'error');
    else if (failed.length) {
      notice.show(`Could not add ${failed.length} derived series from the link`, failed.map(({ spec, e }) => `“${spec}”: ${e?.message ?? e}`).join('\n'), 'error');
    }
  });
}

// Restores a link's view through the playhead, the store and the deriver (whose errors the
// notice shows), and its comparison through compare ({ open, notice }).
function applyView(v, store, playhead, deriver, custom, compare, notice) {
  const m = store.model;
  if (v.speed) playhead.setSpeed(v.speed);
  playhead.setRange(v.range ?? null); // a range turns the loop on: the link's loop after it
  playhead.setLoop(!!v.loop);
  if (v.t != null) {
    playhead.seek(v.t);
    // Once more after the views have applied the new range (uPlot sets its scales after
    // setData returns), so the plot cursors are drawn at the time under the new scale.
    requestAnimationFrame(() => playhead.time === v.t && playhead.seek(v.t));
  }
  if (v.show) {
    const show = new Set(v.show);
    const on = m.groups.filter((g) => show.has(groupCode(g))).map((g) => g.id);
    const off = m.groups.filter((g) => !show.has(groupCode(g))).map((g) => g.id);
    store.setVisible(off, false);
    store.setVisible(on, true);
  }
  if (v.cam) store.setCamera(v.cam, 'url');
  if (v.mesh) store.set('meshLinks', v.mesh);
  if (v.ref) store.set('referenceFrame', m.items.find((it) => isFrameItem(it) && it.name === v.ref)?.id ?? '');
  if (v.derived?.length) addDerived(v.derived, store, deriver, notice);
  if (v.plots) custom?.restore(v.plots);
  if (compare) applyCompare(v, compare);
}

// About 95 lines: the link waiting for its capture, the open file's id and the write timer are
// shared by every listener here, and split apart they would be passed around.
// compare: { state (state/compare.js), open (ui/compare.js open) } or null.
export function createUrlState({ store, playhead, notice, deriver, demoUrl, presenting = () => false, custom = null, compare = null }) {
  const demoHref = new URL(demoUrl, location.href).href;
  const initial = decodeView(location.hash);
  // The view a link asks for, waiting for its capture; for a local file, until that file is dropped.
  let pending = hasView(initial) || initial.file ? initial : null;
  let fileId = null; // { name, size, hash } of the open local file
  let timer = 0;
  let due = 0; // when the pending write runs
  let suspended = !!initial.file; // keep a local-file link in the address bar until it is answered

  const current = () => currentView(store, playhead, { demoHref, fileId, derived: deriver.specs, present: presenting(), plots: custom?.params, comparison: compare?.state });

  function write() {
    timer = 0;
    if (suspended) return;
    const v = current();
    if (!v) return;
    const hash = `#${encodeView(v)}`;
    if (hash !== location.hash) history.replaceState(history.state, '', hash);
  }
  // While playing the time changes every frame: the address follows every WRITE_PLAYING_MS
  // (each write is a same-document navigation, which reloads the page's icon), and at once on pause.
  function schedule() {
    if (suspended) return;
    const at = performance.now() + (playhead.playing ? WRITE_PLAYING_MS : WRITE_EVERY_MS);
    if (timer && due <= at) return;
    clearTimeout(timer);
    due = at;
    timer = setTimeout(write, at - performance.now());
  }

  const apply = (v) => applyView(v, store, playhead, deriver, custom, compare && { open: compare.open, notice }, notice);

  const describeFile = (f) => `${f.name} (${bytes(f.size)})`;
  // A link's files: "walk_01.tsv (30 kB)", or with a measurement's others "walk_01.tsv (30 kB)
  // and 5 more files"; and what to drop.
  const describeLink = (f) => (f.with?.length ? `${describeFile(f)} and ${f.with.length} more file${f.with.length > 1 ? 's' : ''}` : describeFile(f));
  const dropWhat = (f) => (f.with?.length ? `Drop the ${f.with.length + 1} files together (${[f.name, ...f.with].join(', ')}) to restore the view.` : 'Drop that file to restore the view.');

  let opened = 0;
  store.on('capture', (model) => {
    opened++;
    const src = model.source.source;
    const local = isLocalFile(src);
    if (pending?.file && opened > 1 && !local) {
      // Another URL was opened instead of the link's file: the link is answered.
      pending = null;
      suspended = false;
    }
    fileId = null;
    if (!local) {
      if (pending && !pending.file) {
        const v = pending;
        pending = null;
        apply(v);
      } else if (pending?.file) {
        notice.show(`This link is for ${describeLink(pending.file)}`, dropWhat(pending.file), 'info');
      }
      schedule();
      return;
    }
    // A local file: identify it (asynchronously), then answer a waiting link.
    const want = pending?.file ? pending : null;
    const id = { name: model.source.sources?.[0].name ?? model.source.name, size: src.size, hash: '' };
    // A measurement's link answered by some of its files: said, and the link waits for them all
    // (restored on the first alone, its SPECs on the other files failed and the view was lost).
    const names = new Set((model.source.sources ?? [model.source]).map((x) => x.name));
    const missing = (want?.file.with ?? []).filter((n) => !names.has(n));
    if (want && missing.length && id.name === want.file.name) {
      notice.show(`This link is for ${describeLink(want.file)}`, `${dropWhat(want.file)} Missing: ${missing.join(', ')}.`, 'info');
      schedule();
      return;
    }
    fileHash(src)
      .then((h) => {
        if (store.model !== model) return;
        id.hash = h;
        fileId = id;
        if (want && pending === want) {
          pending = null;
          suspended = false;
          if (id.size === want.file.size && (!want.file.hash || id.hash === want.file.hash)) {
            apply(want);
            notice.hide();
          } else {
            notice.show(
              'This is not the file of the link',
              `The link is for ${describeLink(want.file)}; this is ${describeFile(id)}. Its view was not restored.`,
              'info',
            );
          }
        }
        schedule();
      })
      .catch((err) => console.warn('[viewer] could not hash the file:', err));
    if (!want) schedule();
  });
  store.on('visible', schedule);
  store.on('camera', schedule);
  store.on('derived', schedule);
  store.on('settings', (s, key) => key === 'referenceFrame' && schedule());
  custom?.on(schedule);
  compare?.state.on('change', schedule);
  compare?.state.on('offset', schedule);
  playhead.on('time', schedule);
  playhead.on('state', schedule);
  // The address edited by hand (replaceState, our own writes, fires no hashchange): on the same
  // capture the new view applies at once, what failed before no longer said; another source or
  // file opens as a link does, by loading the page anew.
  window.addEventListener('hashchange', () => {
    const v = decodeView(location.hash);
    const now = current();
    if (!now || pending) return location.reload();
    const same = JSON.stringify([].concat(v.src ?? [])) === JSON.stringify([].concat(now.src ?? [])) && (v.file?.name ?? '') === (now.file?.name ?? '');
    if (!same) return location.reload();
    notice.hide();
    apply(v);
  });

  return {
    // What to open first: the link's URL, then ?url=, then the demo; several: an array (one
    // measurement).
    initialSource() {
      if (initial.src) return initial.src;
      const urls = new URLSearchParams(location.search).getAll('url').filter(Boolean);
      return urls.length > 1 ? urls : urls[0] || demoUrl;
    },
    // The link asked for presentation mode (#present=1).
    presentRequested: !!initial.present,
    // Writes the address soon (a change the listeners here do not see, as presentation mode).
    update: () => schedule(),
    get link() {
      write();
      return location.href;
    },
  };
}
