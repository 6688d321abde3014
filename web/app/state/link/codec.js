// The share link's text: parseLink(hash) reads the address bar's hash into a plain state object
// and formatLink(state) writes one back. Pure: no DOM, no store, no model. A key this module does
// not know is ignored, and a value that does not read is left out (never an exception).
//
//   #src=https://host/walk.tsv   the capture came from a URL (absent for the demo); a
//                                measurement from URLs: one src= per file, in order
//   #file=walk.tsv&size=1234&hash=s256:…   or a local file: name, size and a content hash (file-hash.js)
//   &with=walk_6D.tsv            a local measurement's other files, by name; one per file
//   &t=3.21                      current time, s (4 decimals)
//   &range=1.2,4.5               the looped/zoomed range, s (4 decimals; absent: everything)
//   &loop=1&speed=2              loop on, playback speed (absent: off, 1)
//   &cam=x,y,z,tx,ty,tz          camera position and orbit target, mm (1 decimal)
//   &show=b0p,b0a,p0f            visible plot groups: item id + quantity code (QUANTITY_CODES)
//   &seg=Pelvis%3DLASI%2BRASI%3B…,RThigh%3D…   segments from markers (state/segments.js), their
//                                definitions in order, each URI-encoded; before derived= (a SPEC
//                                may name a segment)
//   &derived=velocity%3Aaircraft,distance%3Ap%3Aq   derived series' SPECs in order, each URI-encoded
//   &present=1                   open in presentation mode, the 3D view large; present=both: the
//                                3D view and the plots; present=b0a: that plot group large (a show= code)
//   &mesh=BODY:URL               a mesh drawn for body BODY (scene/mesh.js); may repeat
//   &ref=BODY                    the 3D view seen from body (or segment) BODY's frame
//   &trail=5                     the 3D view's trail length, s (absent: the default; 0: off)
//   &plot=m0:x,b0:a2,speed%3Aaircraft@0   a custom plot's series (seriesToken); one plot= per plot
//   &cmp=https://host/trial2.tsv the compared capture's URL; a measurement: one cmp= per file
//   &cmpfile=trial2.tsv          or a local compared file's name (it cannot be fetched: the link asks for it)
//   &align=event:Hit[:Hit2]      aligned by an event (the compared file's own name after a second ':')
//   &align=cycle:Start,Hit[:A,B] a cycle between two events (each file's own pair after ':')
//   &cmpoff=0.39                 the offset, s (alone: a given offset; with a cycle: its shift)
//   &pct=p0%3Aforce,f2.p0%3Aforce  plots shown over % of cycle (state/cycles.js), by plot group id,
//                                each URI-encoded; absent: every plot over time (as links before it)
//   &cycby=Hit                   cycles from one event of that name to the next (absent: strides,
//                                foot strike to foot strike)
//   &events=RHS:R:u:1.25,Left%20Foot%20Strike:L:d:0.03292:2   the events, once edited (eventToken):
//                                name (URI-encoded), side (L, R, G), source (f file, d detected,
//                                u the user's), time in s (exact), and the file index where not
//                                the time base's; absent: the files' own events (the force plates'
//                                contacts are found again and wait to be accepted)
//   &discarded=1                 the detected contacts were discarded: none is offered again
//
// The state, as parseLink returns it and formatLink takes it (every key optional):
//   { src: [url...], file: { name, size, hash, with: [name...] }, t, range: [from, to], loop,
//     speed, cam: { position: [x, y, z], target: [x, y, z] }, show: [{ item, quantity }...],
//     seg: [definition...], derived: [spec...], present: true (the 3D view) | 'both' | { item, quantity },
//     mesh: ['BODY:URL'...], ref, trail, plots: [[token...]...],
//     cmp: [url...] | cmpFile: [name...], align: 'start' | { event[, compareEvent] } |
//     { events: [a, b][, compareEvents][, offset] } | { offset }, pct: [group id...], cycby,
//     events: [{ name, context, source, time[, file] }...], discarded: true }
import { round } from '../../format.js';

// The one table of quantity codes: a plot group's quantity as a letter. A show= group is the
// item's id and the letter ('b0p', 'p0f'); a plot= series (seriesToken) is the item's id, ':',
// the letter and the component ('b0:a2', 'p0:fz', 'c0:v'), position's letter left out there
// ('m0:x'), as every link so far has written it. Links written before force plates had a letter
// name their groups by the quantity itself ('p0force'); those read as the same group.
export const QUANTITY_CODES = Object.freeze({ position: 'p', angles: 'a', residual: 'r', values: 'v', force: 'f', moment: 'm', cop: 'c' });
const QUANTITY_OF = new Map(Object.entries(QUANTITY_CODES).flatMap(([q, code]) => [[code, q], [q, q]]));

// A show= code of a plot group: groupCode('b0', 'position') is 'b0p'.
export const groupCode = (item, quantity) => `${item}${QUANTITY_CODES[quantity] ?? quantity}`;

// A show= code as { item, quantity }, or null. Item ids end in a digit ('b0', 'f2.c1'), codes are
// letters; a code not in the table is kept as written (a group of no such quantity: none shows).
export function parseGroupCode(code) {
  const m = /^([A-Za-z0-9.]*\d)([a-z]+)$/.exec(String(code));
  return m ? { item: m[1], quantity: QUANTITY_OF.get(m[2]) ?? m[2] } : null;
}

// A link hash's parameters as written (before any %-decoding), for values whose separators
// (',' ':') may also stand encoded inside a name: rawParams('#a=1&b=x%2Cy&b=z', 'b') is
// ['x%2Cy', 'z'].
export const rawParams = (hash, key) =>
  String(hash ?? '')
    .replace(/^#/, '')
    .split('&')
    .filter((kv) => kv.startsWith(`${key}=`))
    .map((kv) => kv.slice(key.length + 1));

// ---- custom plots: plot=TOKEN,TOKEN,... (one plot= per custom plot, in order) ----
// A series reference is { item: id, component: code } (codes as plots/custom-series.js
// componentCode gives them) or { derived: SPEC, component: column index }. An item's series is
// ITEM_ID:CODE ("m0:x", "f2.c1:v"); a derived column is SPEC@COLUMN with the SPEC URI-encoded
// ("speed%3Aaircraft@0").

const encodeSpec = (s) => encodeURIComponent(s).replace(/[!'()*~]/g, (c) => `%${c.charCodeAt(0).toString(16).toUpperCase()}`);

// A resolved reference as a link token.
export function seriesToken(ref) {
  if (ref.derived != null) return `${encodeSpec(ref.derived)}@${Number(ref.component) || 0}`;
  return `${ref.item}:${ref.component}`;
}

// The plot= value of one plot's resolved references.
export const plotParam = (refs) => refs.map(seriesToken).join(',');

// A link token as a reference, or null when it is not one (the caller names it as dropped).
export function parseToken(token) {
  const t = String(token);
  const at = t.lastIndexOf('@');
  if (at > 0) {
    const column = t.slice(at + 1);
    if (!/^\d+$/.test(column)) return null;
    try {
      return { derived: decodeURIComponent(t.slice(0, at)), component: Number(column) };
    } catch {
      return null; // a malformed %-sequence
    }
  }
  const m = /^([A-Za-z0-9.]+):([A-Za-z0-9]+)$/.exec(t);
  return m ? { item: m[1], component: m[2] } : null;
}

// Every plot= of a hash, in order, as lists of tokens (split before any decoding: a SPEC's ','
// is encoded); [] when there is none.
export function plotParams(hash) {
  return rawParams(hash, 'plot')
    .map((v) => v.split(',').filter(Boolean))
    .filter((tokens) => tokens.length > 0);
}

// ---- the comparison: cmp= / cmpfile=, align=, cmpoff= ----
// Event names are URI-encoded inside align= (they may hold ':' or ','), so it is read raw.

const enc = encodeURIComponent;

function formatCompare(v) {
  const p = [];
  for (const src of v.cmp ?? []) p.push(`cmp=${enc(src).replace(/%3A/gi, ':').replace(/%2F/gi, '/')}`);
  for (const name of v.cmpFile ?? []) p.push(`cmpfile=${enc(name)}`);
  const a = v.align;
  if (!a || a === 'start' || !(v.cmp || v.cmpFile)) return p;
  if (Array.isArray(a.events)) {
    const own = a.compareEvents ? `:${a.compareEvents.map(enc).join(',')}` : '';
    p.push(`align=cycle:${a.events.map(enc).join(',')}${own}`);
  } else if (a.event != null) {
    p.push(`align=event:${enc(a.event)}${a.compareEvent != null && a.compareEvent !== a.event ? `:${enc(a.compareEvent)}` : ''}`);
  }
  if ('offset' in a && Number.isFinite(a.offset)) p.push(`cmpoff=${round(a.offset, 4)}`);
  return p;
}

// The align rule of a link (as state/compare.js alignment() takes it), 'start' without one.
function parseAlign(hash, q) {
  const off = Number(q.get('cmpoff'));
  const offset = q.has('cmpoff') && Number.isFinite(off) ? { offset: off } : {};
  const [a] = rawParams(hash, 'align');
  try {
    const [how, mine, theirs] = (a ?? '').split(':');
    const names = (s) => s.split(',').map(decodeURIComponent);
    if (how === 'event' && mine) return { event: decodeURIComponent(mine), ...(theirs ? { compareEvent: decodeURIComponent(theirs) } : {}) };
    if (how === 'cycle' && names(mine ?? '').length === 2) {
      return { events: names(mine), ...(theirs && names(theirs).length === 2 ? { compareEvents: names(theirs) } : {}), ...offset };
    }
  } catch {
    // a malformed %-sequence: aligned as the offset says, else by the start
  }
  return 'offset' in offset ? offset : 'start';
}

function parseCompare(hash, q) {
  const cmp = q.getAll('cmp').filter(Boolean);
  const files = q.getAll('cmpfile').filter(Boolean);
  if (cmp.length) return { cmp, align: parseAlign(hash, q) };
  if (files.length) return { cmpFile: files, align: parseAlign(hash, q) };
  return {};
}

// ---- the events: events=TOKEN,TOKEN,... ----
// A token is NAME:SIDE:SOURCE:TIME[:FILE], the name URI-encoded (a ',' or ':' in it stays
// encoded), the time as its shortest exact text (a detected contact's time is a force sample's:
// it must come back to the bit, and with it its frame), FILE the index of the event's file in the
// measurement, left out for the time base (an event without a file).

const SIDE_CODES = Object.freeze({ Left: 'L', Right: 'R', General: 'G' });
const SOURCE_CODES = Object.freeze({ file: 'f', detected: 'd', user: 'u' });
const SIDE_OF = new Map(Object.entries(SIDE_CODES).map(([k, v]) => [v, k]));
const SOURCE_OF = new Map(Object.entries(SOURCE_CODES).map(([k, v]) => [v, k]));

// An event ({ name, context, source, time[, file] }) as a link token.
export function eventToken(e) {
  const file = Number.isInteger(e.file) ? `:${e.file}` : '';
  return `${encodeSpec(e.name)}:${SIDE_CODES[e.context] ?? 'G'}:${SOURCE_CODES[e.source] ?? 'u'}:${String(e.time)}${file}`;
}

// A token as { name, context, source, time[, file] }, or null when it is not one.
export function parseEventToken(token) {
  const m = /^([^:]+):([LRG]):([fdu]):(-?[0-9.]+(?:e[-+]?\d+)?)(?::(\d+))?$/.exec(String(token));
  if (!m) return null;
  const time = Number(m[4]);
  if (!Number.isFinite(time)) return null;
  let name;
  try {
    name = decodeURIComponent(m[1]).trim();
  } catch {
    return null; // a malformed %-sequence
  }
  if (!name) return null;
  const e = { name, context: SIDE_OF.get(m[2]), source: SOURCE_OF.get(m[3]), time };
  if (m[5] != null) e.file = Number(m[5]);
  return e;
}

// The events= list of a hash, split before decoding; null when there is none. An events= that
// holds no token is an empty list (every event deleted).
function linkEvents(hash) {
  const [raw] = rawParams(hash, 'events');
  if (raw == null) return null;
  return raw.split(',').filter(Boolean).map(parseEventToken).filter(Boolean);
}

// ---- the whole link ----

// A value in a link: URI-encoded, but ',' ':' '/' kept readable.
const encValue = (s) => encodeURIComponent(s).replace(/%2C/gi, ',').replace(/%3A/gi, ':').replace(/%2F/gi, '/');

// The present= value: 1 (the 3D view large), both, or a plot group's show= code.
const presentCode = (present) => (present === 'both' ? 'both' : present.item ? groupCode(present.item, present.quantity) : '1');

// The link text of a state (without the '#'), its parameters in the order of the table above.
export function formatLink(v) {
  const p = [];
  for (const src of [].concat(v.src ?? [])) p.push(`src=${encValue(src)}`);
  if (v.file) p.push(`file=${encValue(v.file.name)}`, `size=${v.file.size}`, ...(v.file.hash ? [`hash=${encValue(v.file.hash)}`] : []));
  for (const name of v.file?.with ?? []) p.push(`with=${encValue(name)}`);
  if (v.t != null) p.push(`t=${round(v.t, 4)}`);
  if (v.range) p.push(`range=${round(v.range[0], 4)},${round(v.range[1], 4)}`);
  if (v.loop) p.push('loop=1');
  if (v.speed != null && v.speed !== 1) p.push(`speed=${v.speed}`);
  if (v.cam) p.push(`cam=${[...v.cam.position, ...v.cam.target].map((x) => round(x, 1)).join(',')}`);
  if (v.show) p.push(`show=${v.show.map((g) => groupCode(g.item, g.quantity)).join(',')}`);
  if (v.seg?.length) p.push(`seg=${v.seg.map(encodeURIComponent).join(',')}`);
  if (v.derived?.length) p.push(`derived=${v.derived.map(encodeURIComponent).join(',')}`);
  if (v.present) p.push(`present=${presentCode(v.present)}`);
  for (const m of v.mesh ?? []) p.push(`mesh=${encValue(m)}`);
  if (v.ref) p.push(`ref=${encValue(v.ref)}`);
  if (v.trail != null) p.push(`trail=${round(v.trail, 2)}`);
  for (const tokens of v.plots ?? []) p.push(`plot=${[].concat(tokens).join(',')}`); // tokens are link-safe
  p.push(...formatCompare(v));
  if (v.pct?.length) p.push(`pct=${v.pct.map(encodeURIComponent).join(',')}`);
  if (v.cycby) p.push(`cycby=${encodeURIComponent(v.cycby)}`);
  if (v.events) p.push(`events=${v.events.map((e) => eventToken(e)).join(',')}`);
  if (v.discarded) p.push('discarded=1');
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

// The state of a link's hash ('#…' or without the '#'); {} for an empty one.
export function parseLink(hash) {
  const q = new URLSearchParams(String(hash ?? '').replace(/^#/, ''));
  const v = {};
  const srcs = q.getAll('src').filter(Boolean);
  if (srcs.length) v.src = srcs;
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
  if (q.has('show')) v.show = q.get('show').split(',').map(parseGroupCode).filter(Boolean);
  const seg = decodedList(hash, 'seg');
  if (seg.length) v.seg = seg;
  const derived = derivedSpecs(hash);
  if (derived.length) v.derived = derived;
  const present = q.get('present');
  if (present === '1') v.present = true;
  else if (present === 'both') v.present = 'both';
  else if (present && parseGroupCode(present)) v.present = parseGroupCode(present);
  const mesh = q.getAll('mesh').filter(Boolean);
  if (mesh.length) v.mesh = mesh;
  if (q.get('ref')) v.ref = q.get('ref');
  const trail = Number(q.get('trail'));
  if (q.get('trail') && trail >= 0 && Number.isFinite(trail)) v.trail = trail;
  const plots = plotParams(hash);
  if (plots.length) v.plots = plots;
  const pct = decodedList(hash, 'pct');
  if (pct.length) v.pct = pct;
  if (q.get('cycby')) v.cycby = q.get('cycby');
  const events = linkEvents(hash);
  if (events) v.events = events;
  if (q.get('discarded') === '1') v.discarded = true;
  return Object.assign(v, parseCompare(hash, q));
}

// A list of URI-encoded values (pct=), split before decoding; a malformed one left out.
function decodedList(hash, key) {
  const [raw] = rawParams(hash, key);
  return (raw ?? '').split(',').filter(Boolean).flatMap((x) => {
    try {
      return [decodeURIComponent(x)];
    } catch {
      return [];
    }
  });
}

// Whether a parsed link asks for anything of the view (beyond the capture it names).
export const asksForView = (v) => ['t', 'range', 'loop', 'speed', 'cam', 'show', 'seg', 'derived', 'present', 'mesh', 'ref', 'trail', 'plots', 'cmp', 'cmpFile', 'pct', 'cycby', 'events', 'discarded'].some((k) => k in v);
