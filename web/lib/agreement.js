// Where a C3D and the TSV exports of the same trial disagree: a C3D's parts are named as QTM names
// its TSV exports (measurement.js), so 'trial_f_1.c3d' pairs with 'trial_f_1.tsv' when both are
// opened. Each pair is compared in what the two files say, not in their values: frame (or
// sample) counts, rates, time spans, event times (3D) and units (a C3D's positions may be
// in m or cm and its moments in N.mm; the reader converts both to the TSV's mm and N.m, so the
// values compare, but a pipeline reading the files itself would not). A QTM C3D usually agrees
// with its TSVs; one exported from another range, or after events were moved, does not.
//
// c3dAgreement(files): files as a measurement's ({ name, capture }, capture null where the file
// did not open); returns one { c3d, tsv, kind, rows } per pair in file order, rows being
// { what, c3d, tsv } (text for people) where the two differ, empty where they agree.

const keyValues = (capture, key) => capture.metadata.keys.find((k) => k.key === key)?.values ?? [];
const isC3d = (capture) => keyValues(capture, 'C3D_PROCESSOR').length > 0;
const stemOf = (name) => name.split(/[\\/]/).pop().replace(/\.[^.]*$/, '').toLowerCase();
const CAMERA = new Set(['3D', '6D']);

const seconds = (t) => `${t.toFixed(3)} s`;
const span = (time) => (time.length ? `${time[0].toFixed(3)} – ${seconds(time[time.length - 1])}` : '—');
const rate = (f) => (Number.isFinite(f) ? `${f} Hz` : '—');
const sameRate = (a, b) => (Number.isFinite(a) && Number.isFinite(b) ? Math.abs(a - b) <= 1e-9 * Math.max(a, b) : a === b);

// The unit a C3D states for its force plate's moments (the unit of its Mx channel, type 2 and 4; of
// Tz, type 1), or '' (type 3 has no moment channel, or the file gives no unit). plate: 0-based.
function momentUnit(capture, plate) {
  const used = Number(keyValues(capture, 'FORCE_PLATFORM:USED')[0]);
  const type = Number(keyValues(capture, 'FORCE_PLATFORM:TYPE')[plate]);
  const channels = keyValues(capture, 'FORCE_PLATFORM:CHANNEL');
  if (!(used > 0) || channels.length % used) return '';
  const at = { 1: 5, 2: 3, 4: 3 }[type];
  if (at === undefined) return '';
  const channel = Number(channels[plate * (channels.length / used) + at]);
  return (keyValues(capture, 'ANALOG:UNITS')[channel - 1] ?? '').trim();
}

function unitRows(kind, c3d, name) {
  if (CAMERA.has(kind)) {
    const unit = (keyValues(c3d, 'POINT:UNITS')[0] ?? '').trim();
    return unit && unit !== 'mm' ? [{ what: 'Position unit', c3d: `${unit} (read as mm)`, tsv: 'mm' }] : [];
  }
  const plate = /_f_?(\d*)$/i.exec(stemOf(name));
  if (kind !== 'force' || !plate) return [];
  const unit = momentUnit(c3d, Math.max(Number(plate[1] || 1) - 1, 0));
  return unit && unit.replace(/[.*·\s]/g, '').toLowerCase() !== 'nm'
    ? [{ what: 'Moment unit', c3d: `${unit} (read as N·m)`, tsv: 'N·m' }]
    : [];
}

// Pairs the events of the two files: by name first, then by side and meaning (a TSV's 'LHS' and a
// C3D's 'Left Foot Strike' are both the left foot's contact), each with the nearest in time of
// its kind; rows for a pair further apart than `tolerance` seconds and for an event of one only.
function eventRows(c3dEvents, tsvEvents, tolerance) {
  const left = [...tsvEvents];
  const pairs = [];
  const unpaired = [];
  const take = (e, fits) => {
    let best = -1;
    left.forEach((t, k) => {
      if (fits(t) && (best < 0 || Math.abs(t.time - e.time) < Math.abs(left[best].time - e.time))) best = k;
    });
    return best < 0 ? null : left.splice(best, 1)[0];
  };
  const byName = c3dEvents.map((e) => take(e, (t) => t.name.toLowerCase() === e.name.toLowerCase()));
  c3dEvents.forEach((e, k) => {
    const t = byName[k] ?? (e.context && e.role && e.role !== 'other'
      ? take(e, (t) => t.context === e.context && t.role === e.role)
      : null);
    if (t) pairs.push([e, t]);
    else unpaired.push(e);
  });
  const at = (e) => `${e.name} at ${seconds(e.time)}`;
  const rows = [];
  for (const [e, t] of pairs) {
    if (Math.abs(e.time - t.time) > tolerance) rows.push({ what: 'Event time', c3d: at(e), tsv: at(t), time: e.time });
  }
  for (const e of unpaired) rows.push({ what: 'Event', c3d: at(e), tsv: 'not in the file', time: e.time });
  for (const t of left) rows.push({ what: 'Event', c3d: 'not in the file', tsv: at(t), time: t.time });
  return rows.sort((a, b) => a.time - b.time).map(({ time, ...row }) => row);
}

function compare(kind, c3d, tsv, name) {
  const rows = [];
  const count = kind === 'analog' || kind === 'force' ? 'Samples' : 'Frames';
  if (c3d.time.length !== tsv.time.length) rows.push({ what: count, c3d: String(c3d.time.length), tsv: String(tsv.time.length) });
  const fc = c3d.metadata.frequency;
  const ft = tsv.metadata.frequency;
  if (!sameRate(fc, ft)) rows.push({ what: 'Rate', c3d: rate(fc), tsv: rate(ft) });
  // Half a sample at the slower of the two rates: a time span or an event within it is the same.
  const slow = Math.min(...[fc, ft].filter((f) => Number.isFinite(f) && f > 0));
  const tolerance = Number.isFinite(slow) ? 0.5 / slow : 1e-6;
  const ends = (time) => (time.length ? [time[0], time[time.length - 1]] : []);
  const [a, b] = [ends(c3d.time), ends(tsv.time)];
  if (a.length !== b.length || a.some((t, k) => Math.abs(t - b[k]) > tolerance)) {
    rows.push({ what: 'Time', c3d: span(c3d.time), tsv: span(tsv.time) });
  }
  // A C3D's events are its 3D part's (measurement.js), so only the 3D files' are compared.
  if (kind === '3D') rows.push(...eventRows(c3d.events ?? [], tsv.events ?? [], tolerance));
  rows.push(...unitRows(kind, c3d, name));
  const [pc, pt] = [c3d.forcePlates?.[0]?.coordinates, tsv.forcePlates?.[0]?.coordinates];
  if (kind === 'force' && pc && pt && pc !== pt) rows.push({ what: 'Coordinates', c3d: pc, tsv: pt });
  return rows;
}

export function c3dAgreement(files) {
  const opened = files.filter((f) => f && f.capture);
  const tsvs = opened.filter((f) => !isC3d(f.capture));
  const out = [];
  for (const f of opened) {
    if (!isC3d(f.capture)) continue;
    const stem = stemOf(f.name);
    const twin = tsvs.find((t) => t.capture.kind === f.capture.kind && stemOf(t.name) === stem);
    if (!twin) continue;
    out.push({ c3d: f.name, tsv: twin.name, kind: f.capture.kind, rows: compare(f.capture.kind, f.capture, twin.capture, f.name) });
  }
  return out;
}
