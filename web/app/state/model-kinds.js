// Model items of skeleton segments ('segment': position and Roll Pitch Yaw, the C++'s XYZ angles)
// and force plates ('plate': force, moment, centre of pressure), and the channel indices they
// cover (which then get no channel item of their own; each group lists its file channels in
// `channels`, for export). Item ids: s<i> / p<i>, f<file>s<i> after file 0.
import { ANGLE_COLORS, AXIS, paletteColor } from '../theme.js';

// A segment's angles: the C++ analysis' XYZ angles (R = Rx(roll) Ry(pitch) Rz(yaw), as QTM's 6D
// export gives them), computed with the capture as it is read (capture.segments[i].angles,
// cpp/wasm/convert.h segment_angles): `sixdof derive FILE angles:SEGMENT:XYZ`.
export const SEGMENT_ANGLE_NAMES = ['Roll', 'Pitch', 'Yaw'];

const xyzGroup = (id, quantity, title, unit, values) => ({
  id: `${id}:${quantity}`,
  quantity,
  title,
  unit,
  series: ['X', 'Y', 'Z'].map((label, k) => ({ label, values: values[k], color: [AXIS.x, AXIS.y, AXIS.z][k] })),
});

const nanArray = (n) => new Float64Array(n).fill(NaN);

// The indices of a segment's "<name> X" ... channels, -1 where absent.
const segmentChannels = (seg, byName, parts) => parts.map((p) => byName.get(`${seg.name} ${p}`) ?? -1);

function segmentItem(seg, i, ctx) {
  const id = `${ctx.prefix}s${i}`;
  const own = (parts) => segmentChannels(seg, ctx.byName, parts).filter((k) => k >= 0);
  const angles = seg.angles?.values ?? [0, 1, 2].map(() => nanArray(ctx.frames)); // NaN: a capture made without them
  let tracked = 0;
  for (let k = 0; k < seg.tracked.length; k++) tracked += seg.tracked[k] ? 1 : 0;
  const groups = [
    { ...xyzGroup(id, 'position', 'Position', 'mm', [seg.x, seg.y, seg.z]), channels: own(['X', 'Y', 'Z']) },
    {
      id: `${id}:angles`,
      channels: own(['QX', 'QY', 'QZ', 'QW']), // the file's rotation columns
      quantity: 'angles',
      title: 'Angles',
      unit: 'deg',
      series: SEGMENT_ANGLE_NAMES.map((label, k) => ({ label, values: angles[k], color: ANGLE_COLORS[k] })),
    },
  ];
  return ctx.item({
    id, type: 'segment', index: i, name: seg.name, label: ctx.label(seg.name, `Segment ${i + 1}`),
    color: paletteColor(i), tracked, frames: ctx.frames, groups, stats: { file: ctx.file },
  });
}

// A plate's three vectors by channel index; a missing component is NaN throughout.
function plateItem(plate, i, ctx, channels) {
  const id = `${ctx.prefix}p${i}`;
  const pick = (idx) => idx.map((c) => (c >= 0 && channels[c] ? channels[c].values : nanArray(ctx.frames)));
  const force = pick(plate.force);
  let loaded = 0;
  for (let k = 0; k < ctx.frames; k++) loaded += Number.isFinite(force[0][k] + force[1][k] + force[2][k]) ? 1 : 0;
  const channelsOf = (idx) => idx.filter((k) => k >= 0);
  const groups = [
    { ...xyzGroup(id, 'force', 'Force', 'N', force), channels: channelsOf(plate.force) },
    { ...xyzGroup(id, 'moment', 'Moment', 'Nm', pick(plate.moment)), channels: channelsOf(plate.moment) },
    { ...xyzGroup(id, 'cop', 'Centre of pressure', 'mm', pick(plate.cop)), channels: channelsOf(plate.cop) },
  ];
  return ctx.item({
    id, type: 'plate', index: i, name: plate.name, label: ctx.label(plate.name, `Force plate ${i + 1}`),
    color: paletteColor(i + 4), tracked: loaded, frames: ctx.frames, groups,
    stats: { file: ctx.file, coordinates: plate.coordinates, pickGroup: `${id}:force` }, // a click on the arrow plots the force
  });
}

// The channel indices a segment or plate item stands for: a segment's "<name> X" ... "<name> QW"
// channels, a plate's force, moment and COP columns.
function coveredChannels(capture, byName) {
  const covered = new Set();
  for (const seg of capture.segments ?? []) {
    for (const k of segmentChannels(seg, byName, ['X', 'Y', 'Z', 'QX', 'QY', 'QZ', 'QW'])) if (k >= 0) covered.add(k);
  }
  for (const p of capture.forcePlates ?? []) for (const k of [...p.force, ...p.moment, ...p.cop]) if (k >= 0) covered.add(k);
  return covered;
}

// capture: one file's capture; fileIndex: its place in the measurement (0 alone); item, label:
// model.js's item() and labeller. Returns { items, covered } (covered: channel indices).
export function kindItems(capture, { fileIndex = 0, item, label }) {
  const frames = capture.time.length;
  const byName = new Map((capture.channels ?? []).map((c, k) => [c.name, k]));
  const ctx = { prefix: fileIndex ? `f${fileIndex}` : '', file: fileIndex, frames, item, label, byName };
  const items = [
    ...(capture.segments ?? []).map((s, i) => segmentItem(s, i, ctx)),
    ...(capture.forcePlates ?? []).map((p, i) => plateItem(p, i, ctx, capture.channels ?? [])),
  ];
  return { items, covered: coveredChannels(capture, byName) };
}
