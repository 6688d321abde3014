// deriveSeries(capture, spec): a derived series (angles, relative pose, velocity, angular
// velocity, distances; the SPECs of `sixdof derive`) computed by the C++ analysis in the wasm
// module of this thread, which gets a copy of just the arrays the SPEC reads.

import { CaptureError, fatalError } from './errors.js';
import { dropModule, loadModule } from './loader.js';

function arrayAt(capture, path) {
  let v = capture;
  for (const key of path) v = v == null ? undefined : v[key];
  return v;
}

// SPECs derived on a module: those that read the same arrays (velocity and acceleration of one
// body) are prepared, copied in and run together, and the time base is copied once; each result
// is sliced out as soon as it is made. Returns the results in the order of `specs`, or throws a
// CaptureError 'BAD_SPEC' (the first SPEC that names nothing valid, else the first to fail).
export function deriveListOn(module, capture, specs) {
  const frames = capture.time.length;
  const frequency = Number.isFinite(capture.metadata?.frequency) ? capture.metadata.frequency : NaN;
  const analysis = new module._Analysis(
    capture.bodies.map((b) => b.name),
    capture.markers.map((m) => m.name),
    (capture.segments ?? []).map((s) => s.name), // bodies to a SPEC: the C++ makes their rotations
    frames,
    frequency,
  );
  try {
    const groups = new Map(); // what the SPECs read -> their indices in `specs`
    specs.forEach((spec, i) => {
      const { error, key } = analysis._uses(spec);
      if (error) throw new CaptureError('BAD_SPEC', error);
      groups.set(key, [...(groups.get(key) ?? []), i]);
    });
    const results = new Array(specs.length);
    for (const indices of groups.values()) {
      const prepared = analysis._prepare(indices.map((i) => specs[i]));
      // The views are valid until the next call into the module: fill them all first.
      for (const { path, view } of prepared.arrays) {
        const source = arrayAt(capture, path);
        if (!ArrayBuffer.isView(source) || source.length !== view.length) {
          const n = source && source.length;
          throw new CaptureError('BAD_SPEC', `The capture's ${path.join('.')} has ${n} values, not ${view.length}.`);
        }
        view.set(source);
      }
      for (const i of indices) {
        const r = analysis._run(specs[i]);
        if (r.error) throw new CaptureError('BAD_SPEC', r.error);
        results[i] = { spec: r.spec, label: r.label, columns: r.columns, values: r.values.map((v) => v.slice()), warnings: r.warnings };
      }
    }
    return results;
  } finally {
    analysis._release();
    analysis.delete();
  }
}

// One SPEC on a module (deriveListOn).
export function deriveOn(module, capture, spec) {
  return deriveListOn(module, capture, [spec])[0];
}

// Resolves to { spec, label, columns, values, warnings }: values one Float64Array per column,
// NaN where undefined, the numbers `sixdof derive` writes. Given an array of SPECs, resolves to an
// array of those, in order: the same numbers, with what the SPECs share read and computed once
// (the time base; a point's differences for its velocity, speed and acceleration). Rejects with a
// CaptureError: 'BAD_SPEC' (the C++ sentence: what is wrong in the SPEC and what would be valid;
// for a list, the first SPEC that fails, and no result), 'LOAD', 'OUT_OF_MEMORY'.
export async function deriveSeries(capture, spec) {
  const list = Array.isArray(spec);
  const specs = list ? spec : [spec];
  if (!specs.every((s) => typeof s === 'string')) {
    throw new TypeError('deriveSeries() takes a SPEC string, such as "velocity:Drone", or an array of them.');
  }
  return withModule((module) => (list ? deriveListOn(module, capture, specs) : deriveOn(module, capture, spec)));
}

// run(module) on this thread's wasm module: a module that cannot load is a 'LOAD' error; a
// failure inside it other than a CaptureError drops the module (it may be broken) and becomes
// 'OUT_OF_MEMORY' or the like (fatalError).
async function withModule(run) {
  let module;
  try {
    module = await loadModule();
  } catch (e) {
    throw new CaptureError('LOAD', `The WebAssembly module could not be loaded (${e.message}).`, { cause: e });
  }
  try {
    return run(module);
  } catch (e) {
    if (e instanceof CaptureError) throw e;
    dropModule();
    throw fatalError(e);
  }
}

// Statistics (analysis::statistics in C++) of each column over frames [begin, end), in the wasm
// module of this thread, which gets a copy of just that range.
export function statisticsOn(module, columns, time, begin, end) {
  const n = end - begin;
  const stats = new module._Statistics(n, columns.length, !!time);
  try {
    // The views are valid until the next call into the module: fill them all first.
    const views = stats._views();
    if (time && views.time) views.time.set(time.subarray(begin, end));
    columns.forEach((c, i) => views.values[i].set(c.subarray(begin, end)));
    return stats._run(0, n);
  } finally {
    stats.delete();
  }
}

// Resolves to one object per column (Float64Arrays of the length of `time`, NaN = missing):
// { count, min, max, range, mean, sd, rms, timeOfMin, timeOfMax, trackedShare, longestGap,
// longestGapSeconds } over frames [begin, end) (default the whole series; clamped), as
// cpp/include/sixdof/analysis.h defines them; NaN where no value is defined. `time` (seconds)
// may be null: times of min and max are then NaN. Rejects with a CaptureError 'LOAD' or
// 'OUT_OF_MEMORY'; with a TypeError for columns that are not Float64Arrays of one length.
export async function seriesStatistics(columns, time = null, { begin = 0, end } = {}) {
  const list = Array.isArray(columns) ? columns : [columns];
  const length = list[0]?.length ?? 0;
  const same = (a) => a instanceof Float64Array && a.length === length;
  if (!list.every(same) || (time && !same(time))) {
    throw new TypeError('seriesStatistics() takes Float64Arrays of one length (and a time base of that length, or null).');
  }
  const stop = Math.max(0, Math.min(length, Math.floor(end ?? length) || 0));
  const start = Math.max(0, Math.min(stop, Math.floor(begin) || 0));
  return withModule((module) => statisticsOn(module, list, time, start, stop));
}
