// Events (cpp/include/sixdof/events.h) for captures the JS holds: foot contacts detected in the
// force plates of a measurement's files (each plate's arrays copied into this thread's wasm
// module with the foot markers of the 3D file given with them) or in heel, toe and pelvis
// markers, and crossings of a value by any series, found there.
import { withModule } from './derive.js';

const DEFAULTS = { threshold: 20, minContact: 0.05, minFlight: 0.05, minPeak: 100 };

function plateEventsOn(module, force, plate, markers, options) {
  const names = markers ? markers.markers.map((m) => m.name) : [];
  const column = (i) => (i >= 0 ? force.channels[i]?.values : null);
  const job = new module._PlateEvents(plate, force.time.length, names, markers ? markers.time.length : 0);
  try {
    // The views are valid until the next call into the module: fill them all first.
    const v = job._views();
    const nan = (view, values) => (values && values.length === view.length ? view.set(values) : view.fill(NaN));
    nan(v.vertical, column(plate.force[2]));
    nan(v.copX, column(plate.cop[0]));
    nan(v.copY, column(plate.cop[1]));
    v.time.set(force.time);
    v.frame.set(force.frame);
    if (v.markerTime) v.markerTime.set(markers.time);
    for (const f of v.markers) {
      const m = markers.markers[f.index];
      f.x.set(m.x);
      f.y.set(m.y);
      f.tracked.set(m.tracked);
    }
    return job._run(options.threshold, options.minContact, options.minFlight, options.minPeak);
  } finally {
    job.delete();
  }
}
// The plates' contacts of every capture in `list`, each event with its capture's index (file).
function plateEvents(module, list, options, events, warnings) {
  const markers = list.find((c) => c.markers?.length) ?? null;
  list.forEach((c, file) => {
    for (const plate of c.forcePlates ?? []) {
      if (!(plate.force[2] >= 0)) {
        warnings.push(`The plate '${plate.name}' has no vertical force (Force_Z) column.`);
        continue;
      }
      const r = plateEventsOn(module, c, plate, markers, options);
      for (const e of r.events) events.push({ ...e, file });
      if (r.warning) warnings.push(r.warning);
    }
  });
}

function markerEventsOn(module, capture, options) {
  const names = options.markers ?? {};
  const job = new module._MarkerEvents(capture.markers.map((m) => m.name), names, capture.time.length);
  try {
    // The views are valid until the next call into the module: fill them all first.
    const v = job._views();
    if (!v.error) {
      v.time.set(capture.time);
      v.frame.set(capture.frame);
      for (const p of v.markers) {
        const m = capture.markers[p.index];
        p.x.set(m.x);
        p.y.set(m.y);
        p.z.set(m.z);
        p.tracked.set(m.tracked);
      }
    }
    return job._run(options.minContact, options.minFlight);
  } finally {
    job.delete();
  }
}

// The marker-based contacts of every capture with markers in `list`; the first one's direction
// of progression (with its file), else null.
function markerEvents(module, list, options, events, warnings) {
  let progression = null;
  list.forEach((c, file) => {
    if (!c.markers?.length) return;
    const r = markerEventsOn(module, c, options);
    for (const e of r.events) events.push({ ...e, file });
    warnings.push(...r.warnings);
    if (r.error) warnings.push(r.error);
    if (r.progression && !progression) progression = { ...r.progression, file };
  });
  return progression;
}

// Resolves to { events, warnings, progression }: foot contacts, each event { name ('Right Foot
// Strike', 'Left Foot Off', 'Foot Strike'), context ('Left' | 'Right' | 'General'), time (s),
// frame (its capture's frame or sample number), source: 'detected', file (its index in the
// list) }, in time order, and a sentence per plate or capture that gives none. `from`:
// 'plates' (the default) finds them in every force plate of `captures` (one capture or a
// measurement's list): the vertical force `threshold` N (default 20) above the plate's unloaded
// level (found, as is the sign of a load) for `minContact` s (0.05), not ended by unloaded
// spells under `minFlight` s (0.05), peaking at `minPeak` N (100) or more; its side from the
// foot markers of the first capture with markers over the centre of pressure, else the plate's
// name, else General. 'markers' finds them in every capture with markers (Zeni et al. 2008:
// heel strike where the heel is most forward about the pelvis along the direction of
// progression, toe off where the toe is most backward; the same minimum durations), the markers
// `markers: { leftHeel, rightHeel, leftToe, rightToe, pelvis: [names] }`, any not given guessed;
// progression is then the first such capture's { x, y (a horizontal unit vector), name ('+X',
// '-Y'), treadmill, file }, else null. 'auto': the plates where they give a contact, else the
// markers. The same events as `sixdof events` (with --markers or --from).
export async function detectEvents(captures, given = {}) {
  const options = { ...DEFAULTS, from: 'plates', ...given };
  if (!['plates', 'markers', 'auto'].includes(options.from)) {
    throw new TypeError(`detectEvents() takes from: 'plates', 'markers' or 'auto', not '${options.from}'.`);
  }
  const list = Array.isArray(captures) ? captures : [captures];
  return withModule((module) => {
    const events = [];
    const warnings = [];
    let progression = null;
    if (options.from !== 'markers') plateEvents(module, list, options, events, warnings);
    if (options.from === 'markers' || (options.from === 'auto' && !events.length)) {
      progression = markerEvents(module, list, options, events, warnings);
    }
    events.sort((a, b) => a.time - b.time);
    return { events, warnings, progression };
  });
}

// Resolves to { events, error }: where `values` (a Float64Array on `time`, s) goes above `value`
// (`rising`, named `risingName`) and back to or below it (`falling`, `fallingName`), with the
// plates' minimum durations (`minContact`, `minFlight`: 0.05 s), as analysis::crossing_events;
// each event { name, context (what the name says), time, frame (`frame`'s, else the sample
// number from 1), source: 'detected' }; error says why there is none.
export async function detectCrossings(values, time, given = {}) {
  const o = { value: 0, rising: true, falling: true, minContact: DEFAULTS.minContact, minFlight: DEFAULTS.minFlight, ...given };
  const frame = o.frame ?? null;
  if (!(time instanceof Float64Array) || !(values instanceof Float64Array) || values.length !== time.length ||
      (frame && frame.length !== time.length)) {
    throw new TypeError('detectCrossings() takes a Float64Array series and its Float64Array time base, of one length.');
  }
  const risingName = String(o.risingName ?? o.name ?? 'Rising');
  const fallingName = String(o.fallingName ?? (o.name != null ? `${o.name} end` : 'Falling'));
  return withModule((module) => {
    const job = new module._Crossings(time.length);
    try {
      const v = job._views();
      v.values.set(values);
      v.time.set(time);
      if (frame) v.frame.set(frame);
      return job._run(Number(o.value), !!o.rising, !!o.falling, o.minContact, o.minFlight, risingName, fallingName, !!frame);
    } finally {
      job.delete();
    }
  });
}

// Resolves to { role: 'contact' | 'off' | 'other', context: 'Left' | 'Right' | 'General' }: what
// an event's name says, as the C++ reads the file's EVENT lines (capture.events' context and role):
// 'RHS' and 'Right Foot Strike' a Right contact, 'L_FO' a Left off, 'Hit' other and General.
export async function eventMeaning(name) {
  return withModule((module) => module._eventMeaning(String(name ?? '')));
}

// Resolves to { cycles: [{ start, end, middle, context }], error }: from each event named `by`
// to the next of that name and side (context), `middle` (an event name, may be omitted) the
// first of its side inside each, as analysis::find_cycles; error says why there is none (no
// event of that name, one only). Events are { name, time, context? } (detectEvents' or a
// capture's own; without a context, the side the name says).
export async function findCycles(events, by, { middle = '' } = {}) {
  return withModule((module) => module._findCycles(events, String(by), String(middle ?? '')));
}

// Resolves to { curves: [Float64Array(points) per cycle], mean, sd: Float64Array(points), count }:
// `values` (on `time`, s) over 0-100 % of each cycle ({ start, end }) at `points` points (101), by
// linear interpolation in time (NaN where a gap lies between the samples either side), and the
// mean and sample SD of the cycles defined at each point, in the wasm module of this thread; and
// per cycle (Float64Array(cycles)) min, max, minAt, maxAt: the least and greatest finite value of
// the series' own samples inside the cycle (start <= time <= end, not the 101 points) and where
// each first occurs, in % of the cycle (analysis::cycle_extremes; NaN with no sample there).
// `values` may be a list of series on that time base: then a list of such results, the time
// base copied in once.
export async function normaliseCycles(values, time, cycles, { points = 101 } = {}) {
  const list = Array.isArray(values) ? values : [values];
  if (!(time instanceof Float64Array) || !list.every((v) => v instanceof Float64Array && v.length === time.length)) {
    throw new TypeError('normaliseCycles() takes Float64Array series and their Float64Array time base, of one length.');
  }
  const results = await withModule((module) => {
    const job = new module._Cycles(time.length, cycles.length, list.length);
    try {
      const v = job._views();
      list.forEach((s, i) => v.values[i].set(s));
      v.time.set(time);
      cycles.forEach((c, i) => {
        v.starts[i] = c.start;
        v.ends[i] = c.end;
      });
      return job._run(points).map((r) => {
        const all = r.curves.slice(); // one copy out; each cycle's curve a view of it
        const curves = cycles.map((_, i) => all.subarray(i * points, (i + 1) * points));
        return { curves, mean: r.mean.slice(), sd: r.sd.slice(), count: r.count.slice(), min: r.min.slice(), max: r.max.slice(), minAt: r.minAt.slice(), maxAt: r.maxAt.slice() };
      });
    } finally {
      job.delete();
    }
  });
  return Array.isArray(values) ? results : results[0];
}
