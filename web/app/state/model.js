// The model of an open capture or measurement (several files), derived once when it opens: its
// files, one item per body, marker and channel (id, file, display label, colour, tracking
// statistics) and its plot groups (series of values to plot).
import { indexAtTime } from './playhead.js';
import { ANGLE_COLORS, AXIS, RESIDUAL_COLOR, markerGroups, paletteColor } from '../theme.js';
import { kindItems } from './model-kinds.js';

function countTracked(tracked) {
  let n = 0;
  for (let i = 0; i < tracked.length; i++) n += tracked[i] ? 1 : 0;
  return n;
}

function summarize(values, tracked) {
  let sum = 0;
  let max = -Infinity;
  let n = 0;
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if ((tracked ? tracked[i] : 1) && Number.isFinite(v)) {
      sum += v;
      if (v > max) max = v;
      n++;
    }
  }
  return n ? { mean: sum / n, max } : { mean: NaN, max: NaN };
}

function finiteCount(values) {
  let n = 0;
  for (let i = 0; i < values.length; i++) n += Number.isFinite(values[i]) ? 1 : 0;
  return n;
}

// Display labels: empty names get a placeholder, duplicates a suffix, so every item can be
// told apart in lists and in state(). The file's own name is kept in `name`.
function labeller() {
  const seen = new Map();
  return (name, fallback) => {
    let label = name && name.trim() ? name : fallback;
    const n = (seen.get(label) ?? 0) + 1;
    seen.set(label, n);
    if (n > 1) label = `${label} (${n})`;
    return label;
  };
}

// The X Y Z plot group of a body or marker.
function positionGroup(id, item) {
  return {
    id: `${id}:position`,
    quantity: 'position',
    title: 'Position',
    unit: 'mm',
    series: [
      { label: 'X', values: item.x, color: AXIS.x },
      { label: 'Y', values: item.y, color: AXIS.y },
      { label: 'Z', values: item.z, color: AXIS.z },
    ],
  };
}

// An item's common fields; `tracked` counts its frames with data, `stats` adds kind-specific ones.
function item({ id, type, index, name, label, color, tracked, frames, groups, stats = {} }) {
  return { id, type, index, name, label, color, tracked, trackedPct: frames ? (100 * tracked) / frames : 0, ...stats, groups };
}

function bodyItem(b, i, label, frames) {
  const id = `b${i}`;
  const res = summarize(b.residual, b.tracked);
  const angleNames = b.angles?.names ?? ['Angle 1', 'Angle 2', 'Angle 3'];
  const groups = [
    positionGroup(id, b),
    {
      id: `${id}:angles`,
      quantity: 'angles',
      title: 'Angles',
      unit: 'deg',
      series: angleNames.map((n, k) => ({ label: n, values: b.angles.values[k], color: ANGLE_COLORS[k] })),
    },
    {
      id: `${id}:residual`,
      quantity: 'residual',
      title: 'Residual',
      unit: 'mm',
      series: [{ label: 'Residual', values: b.residual, color: RESIDUAL_COLOR }],
    },
  ];
  const name = b.name;
  // A segment from markers (state/segments.js) has no angles of its own: its position only (its
  // angles are a SPEC's: angles:RThigh:ZXY, joint:RThigh:RShank), and a cluster's fit residual.
  const fromMarkers = b.definition !== undefined;
  const own = fromMarkers ? groups.filter((g) => g.quantity === 'position' || (b.fitted && g.quantity === 'residual')) : groups;
  return item({
    id, type: 'body', index: i, name, label: label(name, `Body ${i + 1}`), color: paletteColor(i),
    tracked: countTracked(b.tracked), frames, groups: own,
    stats: { residualMean: res.mean, residualMax: res.max, ...(fromMarkers ? { definition: b.definition } : {}) },
  });
}

// color: its name group's (theme.js markerGroups), as the 3D view draws it.
function markerItem(m, i, label, frames, color) {
  const id = `m${i}`;
  return item({
    id, type: 'marker', index: i, name: m.name, label: label(m.name, `Marker ${i + 1}`), color,
    tracked: countTracked(m.tracked), frames, groups: [positionGroup(id, m)],
  });
}

function channelItem(c, i, label, frames) {
  const id = `c${i}`;
  const group = {
    id: `${id}:values`,
    quantity: 'values',
    title: '',
    unit: '', // the file does not say (volts, newtons, degrees, ...)
    unitNote: 'no unit in file', // what the plot's axis says instead
    series: [{ label: c.name || `Channel ${i + 1}`, values: c.values, color: paletteColor(i) }],
  };
  return item({
    id, type: 'channel', index: i, name: c.name, label: label(c.name, `Channel ${i + 1}`), color: paletteColor(i),
    tracked: finiteCount(c.values), frames, groups: [group],
  });
}

// The kinds whose rows are camera frames: the first file of one of these is a set's time base.
const CAMERA_KINDS = new Set(['3D', '6D', 'skeleton']);

// The index, in `captures`, of the time base of a measurement: the first camera-rate file
// (3D, 6D, skeleton), else the first file.
function baseFile(captures) {
  const k = captures.findIndex((c) => CAMERA_KINDS.has(c.kind));
  return k < 0 ? 0 : k;
}

// Whether a capture has anything the 3D view draws (bodies, markers, segments, force plates).
const drawsIn3d = (c) => ['bodies', 'markers', 'segments', 'forcePlates'].some((k) => c[k]?.length > 0);

// The items of one file; ids as a single open file has them ('b0', 'm3', 'c1').
function fileItems(capture, label) {
  const frames = capture.time.length;
  const kinds = kindItems(capture, { fileIndex: 0, item, label }); // segments and force plates
  const markers = capture.markers ?? [];
  const markerColors = markerGroups(markers.map((m) => m.name));
  const items = [
    ...(capture.bodies ?? []).map((b, i) => bodyItem(b, i, label, frames)),
    ...kinds.items,
    ...markers.map((m, i) => markerItem(m, i, label, frames, markerColors[i].color)),
    ...(capture.channels ?? []).flatMap((c, i) => (kinds.covered.has(i) ? [] : [channelItem(c, i, label, frames)])),
  ];
  // A body or marker never tracked goes last (its plots would be empty); `never` marks it.
  for (const it of items) it.never = it.type !== 'channel' && frames > 0 && it.tracked === 0;
  return items.sort((a, b) => a.never - b.never);
}

// Marks items as file `file`'s; a file other than the time base prefixes its ids ('f2.b0',
// group 'f2.b0:position') so that every id in the model is unique.
function ownItems(items, file, prefix) {
  for (const it of items) {
    it.file = file;
    if (!prefix) continue;
    it.id = `${prefix}${it.id}`;
    for (const g of it.groups) g.id = `${prefix}${g.id}`;
  }
  return items;
}

// The order a measurement's plots stack in, and the order the store plots items on open: what a
// set is for before its markers (a drone's 6D body before the 3D file's markers on it, a
// walk's force plates and analog channels before the 23 markers), in file order within a kind.
export const PLOT_ORDER = ['body', 'plate', 'channel', 'segment', 'marker'];

// Items in PLOT_ORDER, in file order within a kind; a kind not listed after them, never-tracked
// items last.
export function plotOrder(items) {
  const rank = (it) => (it.never ? PLOT_ORDER.length + 1 : PLOT_ORDER.includes(it.type) ? PLOT_ORDER.indexOf(it.type) : PLOT_ORDER.length);
  return [...items].sort((a, b) => rank(a) - rank(b)); // a stable sort: file order within a rank
}

// Whether a model item can be the 3D view's reference frame (a pose per frame): a 6D body or a
// skeleton segment.
export const isFrameItem = (it) => it.type === 'body' || it.type === 'segment';

const rateOf = (capture) => (Number.isFinite(capture.metadata?.frequency) ? capture.metadata.frequency : NaN);

// A capture opened alone as a measurement of one file (openCaptures' name, files and notices),
// the file named and sourced by `source` ({ name, source }). Its one file is its time base, so
// it needs no sampleIndex.
export function oneFile(capture, source) {
  const name = source?.name ?? 'capture';
  return { name, files: [{ name, capture, error: null, source: source ?? null }], notices: [] };
}

// The model of a measurement (openCaptures' result, or oneFile's): its opened files become
// model.files in the order given; the first camera-rate file is the time base (model.base,
// model.capture), whose ids are a single file's. source: { name, source[, sources] }, what the
// page opened (kept as model.source for the link); each file's own is its entry's `source`.
// indexIn(file, i): the sample of file `file` nearest the time base's frame i; sampleAt(file, t):
// its sample at time t (s): the time base's last frame at or before t, another file's nearest.
export function measurementModel(measurement, source) {
  const label = labeller();
  const entries = measurement.files.map((f, entry) => ({ ...f, entry })).filter((f) => f.capture);
  const base = baseFile(entries.map((f) => f.capture));
  const capture = entries[base].capture;
  const frames = capture.time.length;
  const baseTime = capture.time;
  const files = entries.map((f, k) => {
    const c = f.capture;
    const sampleAt = k === base ? (t) => indexAtTime(baseTime, t) : (t) => measurement.sampleIndex(f.entry, t);
    let map = null;
    if (k !== base) {
      map = new Int32Array(frames);
      for (let i = 0; i < frames; i++) map[i] = sampleAt(baseTime[i]);
    }
    return {
      index: k,
      name: f.name,
      kind: c.kind,
      frequency: rateOf(c),
      frames: c.time.length,
      capture: c,
      time: c.time,
      source: f.source ?? null,
      map,
      sampleAt,
    };
  });
  const items = files.flatMap((f) => ownItems(fileItems(f.capture, label), f.index, f.index === base ? '' : `f${f.index}.`));
  const times = capture.time;
  return {
    // What the page shows as the model's name: the file's, or the measurement's base name.
    name: source?.name ?? measurement.name,
    capture,
    source,
    frames,
    frequency: rateOf(capture),
    duration: frames > 1 ? times[frames - 1] - times[0] : 0,
    items,
    // Every item's plot groups, in plotOrder (the plots' order: the bodies' first).
    groups: plotOrder(items).flatMap((it) => it.groups.map((g) => ({ ...g, item: it }))),
    files,
    base,
    // Whether any file has something to draw in 3D (else the plots take the whole page).
    has3d: files.some((f) => drawsIn3d(f.capture)),
    notices: measurement.notices,
    indexIn(file, i) {
      const map = files[file]?.map;
      return map ? map[Math.min(Math.max(i, 0), map.length - 1)] : i;
    },
    sampleAt(file, t) {
      return files[file] ? files[file].sampleAt(t) : -1;
    },
  };
}

// The model of one capture opened alone (source: { name, source }).
export const buildModel = (capture, source) => measurementModel(oneFile(capture, source), source);
