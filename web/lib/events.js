// Events (cpp/include/sixdof/events.h) for captures the JS holds: foot contacts detected in the
// force plates of a measurement's files, each plate's arrays copied into this thread's wasm
// module with the foot markers of the 3D file given with them, and found there.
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
// Resolves to { events, warnings }: the foot contacts of every force plate in `captures` (one
// capture or a measurement's list), each event { name ('Right Foot Strike', 'Left Foot Off',
// 'Foot Strike'), context ('Left' | 'Right' | 'General'), time (s), frame (the plate file's
// sample number), source: 'detected', file (its index in the list) }, in time order; a warning
// per plate without a contact. A contact: the vertical force `threshold` N (default 20) above
// the plate's unloaded level (found, as is the sign of a load) for `minContact` s (0.05), not
// ended by unloaded spells under `minFlight` s (0.05), peaking at `minPeak` N (100) or more;
// its side from the foot markers of the first capture with markers over the centre of
// pressure, else the plate's name, else General. The same events as `sixdof events`.
export async function detectEvents(captures, given = {}) {
  const options = { ...DEFAULTS, ...given };
  const list = Array.isArray(captures) ? captures : [captures];
  const markers = list.find((c) => c.markers?.length) ?? null;
  return withModule((module) => {
    const events = [];
    const warnings = [];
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
    events.sort((a, b) => a.time - b.time);
    return { events, warnings };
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
// mean and sample SD of the cycles defined at each point, in the wasm module of this thread.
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
        return { curves, mean: r.mean.slice(), sd: r.sd.slice(), count: r.count.slice() };
      });
    } finally {
      job.delete();
    }
  });
  return Array.isArray(values) ? results : results[0];
}
