// The model of an open capture, derived once when it opens: one item per body, marker and channel
// (id, display label, colour, tracking statistics) and its plot groups (series of values to plot).
import { ANGLE_COLORS, AXIS, MARKER_ITEM_COLOR, RESIDUAL_COLOR, paletteColor } from '../theme.js';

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
  return item({
    id, type: 'body', index: i, name, label: label(name, `Body ${i + 1}`), color: paletteColor(i),
    tracked: countTracked(b.tracked), frames, groups, stats: { residualMean: res.mean, residualMax: res.max },
  });
}

function markerItem(m, i, label, frames) {
  const id = `m${i}`;
  return item({
    id, type: 'marker', index: i, name: m.name, label: label(m.name, `Marker ${i + 1}`), color: MARKER_ITEM_COLOR,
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
    series: [{ label: c.name || `Channel ${i + 1}`, values: c.values, color: paletteColor(i) }],
  };
  return item({
    id, type: 'channel', index: i, name: c.name, label: label(c.name, `Channel ${i + 1}`), color: paletteColor(i),
    tracked: finiteCount(c.values), frames, groups: [group],
  });
}

export function buildModel(capture, source) {
  const frames = capture.time.length;
  const label = labeller();
  const items = [
    ...(capture.bodies ?? []).map((b, i) => bodyItem(b, i, label, frames)),
    ...(capture.markers ?? []).map((m, i) => markerItem(m, i, label, frames)),
    ...(capture.channels ?? []).map((c, i) => channelItem(c, i, label, frames)),
  ];
  // A body or marker never tracked goes last (its plots would be empty); `never` marks it.
  for (const it of items) it.never = it.type !== 'channel' && frames > 0 && it.tracked === 0;
  items.sort((a, b) => a.never - b.never);
  const times = capture.time;
  const frequency = Number.isFinite(capture.metadata?.frequency) ? capture.metadata.frequency : NaN;
  return {
    capture,
    source,
    frames,
    frequency,
    duration: frames > 1 ? times[frames - 1] - times[0] : 0,
    items,
    groups: items.flatMap((it) => it.groups.map((g) => ({ ...g, item: it }))),
  };
}
