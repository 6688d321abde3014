// CSV of one file, in two layouts. Tidy (the default), the long layout of `sixdof convert`:
// frame,time,body,x,y,z,<angles>,residual,rot0..8; frame,time,marker,x,y,z[,type];
// frame,time,<channels>, a row per item and frame. Wide, for spreadsheets: the same values pivoted,
// a row per frame and a column per item and coordinate (time,frame,"aircraft x (mm)",...). Each
// double as its shortest round-trip text (-0 stays "-0"), empty for NaN; only the visible plot
// groups' columns and items. Derived series follow as columns named as `sixdof derive` names them
// (the wide layout adds their unit), their frame's values on each row; with no item shown, the
// rows are the frames and the columns the time and the derived series alone. With events, the wide
// layout ends in an `events` column: the names of the events at each frame, ';'-joined.
// eventsCsv is the events' own tidy CSV, as `sixdof events` writes it.
import { sampleWithin } from '../../lib/nearest.js';

export const num = (v) => (Number.isNaN(v) ? '' : Object.is(v, -0) ? '-0' : String(v));
export const field = (s) => (/[",\r\n]/.test(s) ? `"${String(s).replace(/"/g, '""')}"` : String(s));

// Frame indices inside [t0, t1] (all frames without a range).
function frameSpan(times, range) {
  let a = 0;
  let b = times.length;
  if (range) {
    while (a < b && times[a] < range[0]) a++;
    while (b > a && times[b - 1] > range[1]) b--;
  }
  return [a, b];
}

// The derived columns: header names, and the cells of frame i (each led by a comma).
function derivedColumns(derived) {
  const cols = derived.flatMap((d) => d.columns.map((name, k) => ({ name, values: d.values[k] })));
  return {
    any: cols.length > 0,
    header: cols.map((c) => field(c.name)),
    cells: (i) => cols.map((c) => `,${num(c.values[i])}`).join(''),
  };
}

// What one file's CSV holds, for both layouts: which kind of item makes its rows ('body',
// 'marker', or 'channel': channel items and the file channels of shown segment and plate groups,
// model-kinds.js), those items, and for bodies which quantities. A file with no item shown and a
// derived series has no items: its rows are the frames alone.
function contents(model, isVisible, derivedAny) {
  const shown = (item, q) => item.groups.some((g) => g.quantity === q && isVisible(g.id));
  const of = (type) => model.items.filter((it) => it.type === type);
  const bodies = of('body').filter((it) => it.groups.some((g) => isVisible(g.id)));
  const markers = of('marker').filter((it) => shown(it, 'position'));
  if (of('body').length && (bodies.length || !derivedAny)) {
    const quantities = ['position', 'angles', 'residual'].filter((q) => bodies.some((it) => shown(it, q)));
    return { kind: 'body', items: bodies, shown, quantities };
  }
  if (of('marker').length && (markers.length || !derivedAny)) return { kind: 'marker', items: markers, shown };
  const channels = model.items.flatMap((it) =>
    it.type === 'channel' ? (shown(it, 'values') ? [it.index] : []) : it.groups.flatMap((g) => (g.channels && isVisible(g.id) ? g.channels : [])),
  );
  return { kind: 'channel', channels, shown };
}

function bodyRows(c, { items, shown, quantities: q }, span, extra, out) {
  const header = ['frame', 'time', 'body'];
  if (q.includes('position')) header.push('x', 'y', 'z');
  if (q.includes('angles')) header.push(...c.bodies[0].angles.names.map(field));
  if (q.includes('residual')) header.push('residual');
  if (q.includes('angles')) for (let k = 0; k < 9; k++) header.push(`rot${k}`);
  out.push([...header, ...extra.header].join(','));
  for (let i = span[0]; i < span[1]; i++) {
    for (const it of items) {
      const body = c.bodies[it.index];
      let r = `${c.frame[i]},${num(c.time[i])},${field(body.name)}`;
      const cell = (quantity, v) => (r += `,${shown(it, quantity) ? num(v) : ''}`);
      if (q.includes('position')) [body.x, body.y, body.z].forEach((arr) => cell('position', arr[i]));
      if (q.includes('angles')) body.angles.values.forEach((arr) => cell('angles', arr[i]));
      if (q.includes('residual')) cell('residual', body.residual[i]);
      if (q.includes('angles')) for (let k = 0; k < 9; k++) cell('angles', body.rotation[i * 9 + k]);
      out.push(r + extra.cells(i));
    }
  }
}

const markerType = (c, m, i) => (m.type && m.type[i] < c.typeNames.length ? field(c.typeNames[m.type[i]]) : '');

function markerRows(c, { items }, span, extra, out) {
  const types = c.markers.some((m) => m.type);
  out.push(['frame', 'time', 'marker', 'x', 'y', 'z', ...(types ? ['type'] : []), ...extra.header].join(','));
  for (let i = span[0]; i < span[1]; i++) {
    for (const it of items) {
      const m = c.markers[it.index];
      let r = `${c.frame[i]},${num(c.time[i])},${field(m.name)},${num(m.x[i])},${num(m.y[i])},${num(m.z[i])}`;
      if (types) r += `,${markerType(c, m, i)}`;
      out.push(r + extra.cells(i));
    }
  }
}

function tidyCsv(c, what, span, derived) {
  const extra = derivedColumns(derived);
  const out = [];
  if (what.kind === 'body') bodyRows(c, what, span, extra, out);
  else if (what.kind === 'marker') markerRows(c, what, span, extra, out);
  else {
    out.push(['frame', 'time', ...what.channels.map((k) => field(c.channels[k].name)), ...extra.header].join(','));
    for (let i = span[0]; i < span[1]; i++) {
      out.push([`${c.frame[i]},${num(c.time[i])}`, ...what.channels.map((k) => num(c.channels[k].values[i]))].join(',') + extra.cells(i));
    }
  }
  return out;
}

// The wide layout's columns after time and frame: { name, cell(i) }, an item's coordinates named
// by its label (unique, where the file's names repeat) and unit, "aircraft x (mm)"; a file
// channel by its name in the file; a derived column by its name and unit.
function wideColumns(c, what, derived) {
  const cols = [];
  const values = (name, arr) => cols.push({ name, cell: (i) => num(arr[i]) });
  const xyz = (label, p) => ['x', 'y', 'z'].forEach((a) => values(`${label} ${a} (mm)`, p[a]));
  if (what.kind === 'body') {
    for (const it of what.items) {
      const b = c.bodies[it.index];
      const on = (quantity) => what.shown(it, quantity);
      if (on('position')) xyz(it.label, b);
      if (on('angles')) b.angles.names.forEach((n, k) => values(`${it.label} ${n} (deg)`, b.angles.values[k]));
      if (on('residual')) values(`${it.label} residual (mm)`, b.residual);
      if (on('angles')) for (let k = 0; k < 9; k++) cols.push({ name: `${it.label} rot${k}`, cell: (i) => num(b.rotation[i * 9 + k]) });
    }
  } else if (what.kind === 'marker') {
    for (const it of what.items) {
      const m = c.markers[it.index];
      xyz(it.label, m);
      if (m.type) cols.push({ name: `${it.label} type`, cell: (i) => markerType(c, m, i) });
    }
  } else for (const k of what.channels) values(c.channels[k].name, c.channels[k].values);
  for (const d of derived) {
    d.columns.forEach((name, k) => {
      const unit = d.columnInfo?.[k]?.unit;
      values(unit ? `${name} (${unit})` : name, d.values[k]);
    });
  }
  return cols;
}

// The events column of the wide layout: { name, cell(i) } whose cell holds the names of the
// events nearest frame i (an event past the capture's ends by more than half a frame is at none),
// ';'-joined in time order; null without events.
function eventsColumn(c, events) {
  const at = new Map();
  for (const e of [...events].sort((a, b) => a.time - b.time)) {
    const i = sampleWithin(c.time, e.time);
    if (i >= 0) at.set(i, [...(at.get(i) ?? []), e.name]);
  }
  return events.length ? { name: 'events', cell: (i) => field((at.get(i) ?? []).join(';')) } : null;
}

function wideCsv(c, what, span, derived, events) {
  const cols = wideColumns(c, what, derived);
  const ev = eventsColumn(c, events);
  if (ev) cols.push(ev);
  const out = [['time', 'frame', ...cols.map((col) => field(col.name))].join(',')];
  for (let i = span[0]; i < span[1]; i++) out.push([num(c.time[i]), c.frame[i], ...cols.map((col) => col.cell(i))].join(','));
  return out;
}

// One file's CSV. model: { capture, items } (a single file's model, or one file of a measurement:
// measurementCsvs); derived: the store's derived series (deriveSeries results) on that file;
// layout: 'tidy' or 'wide'; events: [{ name, time }] (state/events.js), the wide layout's last
// column (the tidy one stays the columns `sixdof convert` writes).
export function captureCsv(model, isVisible, range, derived = [], layout = 'tidy', events = []) {
  const c = model.capture;
  const what = contents(model, isVisible, derived.some((d) => d.columns.length > 0));
  const span = frameSpan(c.time, range);
  const out = layout === 'wide' ? wideCsv(c, what, span, derived, events) : tidyCsv(c, what, span, derived);
  return out.join('\n') + '\n';
}

// A measurement's CSVs: one per file with a shown item or a derived series, each as that file
// exported alone (its own rows, rate and frame numbers; the range on the shared time), its
// derived series beside it. [{ file (model.files entry), text }]
export function measurementCsvs(model, isVisible, range, derived = [], layout = 'tidy', events = []) {
  return model.files.flatMap((f) => {
    const items = model.items.filter((it) => it.file === f.index);
    const own = derived.filter((d) => (d.file ?? model.base) === f.index);
    if (!own.length && !items.some((it) => it.groups.some((g) => isVisible(g.id)))) return [];
    return [{ file: f, text: captureCsv({ capture: f.capture, items }, isVisible, range, own, layout, events) }];
  });
}

// The events' tidy CSV, the columns and rows of `sixdof events`: name,context,time,frame,source,
// file, in time order (of equal times, the order given), each time as its shortest round-trip text
// and file as its file's name. model: its files name each event's `file` index.
export function eventsCsv(model, events) {
  const out = ['name,context,time,frame,source,file'];
  const rows = events.map((e, k) => [e, k]).sort(([a, i], [b, j]) => a.time - b.time || i - j);
  for (const [e] of rows) {
    out.push([field(e.name), e.context, num(e.time), e.frame, e.source, field(model.files[e.file]?.name ?? '')].join(','));
  }
  return out.join('\n') + '\n';
}
