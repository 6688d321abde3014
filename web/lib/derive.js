// deriveSeries(capture, spec): a derived series (angles, relative pose, velocity, angular
// velocity, distances, an analog channel's EMG envelope; the SPECs of `sixdof derive`) computed
// by the C++ analysis in the wasm module of this thread, which gets a copy of just the arrays the
// SPEC reads. The SPEC grammar (specGrammar, parseSpec) is the C++'s table: nothing here parses a
// SPEC, a label or a sentence.

import { CaptureError, fatalError } from './errors.js';
import { dropModule, loadModule } from './loader.js';

function arrayAt(capture, path) {
  let v = capture;
  for (const key of path) v = v == null ? undefined : v[key];
  return v;
}

// The module's analysis for `capture` (its names, frame count and rate; no arrays yet).
function analysisOf(module, capture, fileName = '') {
  const frequency = Number.isFinite(capture.metadata?.frequency) ? capture.metadata.frequency : NaN;
  const analysis = new module._Analysis(
    capture.bodies.map((b) => b.name),
    capture.markers.map((m) => m.name),
    (capture.segments ?? []).map((s) => s.name), // bodies to a SPEC: the C++ makes their rotations
    capture.time?.length ?? 0,
    frequency,
    String(fileName ?? ''),
  );
  // A force export's plate (grf:PLATE, freemoment:PLATE read its channels).
  if (capture.forcePlates?.length) analysis._setPlates((capture.channels ?? []).map((c) => c.name), capture.forcePlates);
  analysis._setChannels((capture.channels ?? []).map((c) => c.name)); // what emg SPECs name
  return analysis;
}

// The C++'s { code, message, fields } as the API's error; `spec` the SPEC it is about.
export function specError(e, spec) {
  const err = new CaptureError('BAD_SPEC', e.message, { reason: e.code, fields: e.fields });
  if (spec !== undefined) err.spec = spec;
  return err;
}

// SPECs derived on a module: each parsed once by the C++; those that read the same arrays
// (velocity and acceleration of one body) are prepared, copied in and run together, and the time
// base is copied once; each result is sliced out as soon as it is made. Returns the results in
// the order of `specs`, or throws a CaptureError 'BAD_SPEC' (the first SPEC that names nothing
// valid, else the first to fail), with `reason` (the C++'s code) and `fields`.
export function deriveListOn(module, capture, specs, { fileName } = {}) {
  const analysis = analysisOf(module, capture, fileName);
  try {
    const groups = new Map(); // what the SPECs read -> [{ i: place in `specs`, index: the parse's }]
    specs.forEach((spec, i) => {
      const parsed = analysis._parse(spec);
      if (parsed.error) throw specError(parsed.error, spec);
      groups.set(parsed.key, [...(groups.get(parsed.key) ?? []), { i, index: parsed.index }]);
    });
    const results = new Array(specs.length);
    for (const members of groups.values()) {
      const prepared = analysis._prepare(members.map((m) => m.index));
      // The views are valid until the next call into the module: fill them all first.
      for (const { path, view } of prepared.arrays) {
        const source = arrayAt(capture, path);
        if (!ArrayBuffer.isView(source) || source.length !== view.length) {
          const n = source && source.length;
          throw new CaptureError('BAD_SPEC', `The capture's ${path.join('.')} has ${n} values, not ${view.length}.`, { reason: 'BAD_SIZES' });
        }
        view.set(source);
      }
      for (const { i, index } of members) {
        const r = analysis._run(index);
        if (r.error) throw specError(r.error, specs[i]);
        const { values, ...rest } = r;
        results[i] = { ...rest, values: values.map((v) => v.slice()) };
      }
    }
    return results;
  } finally {
    analysis._release();
    analysis.delete();
  }
}

// One SPEC on a module (deriveListOn).
export function deriveOn(module, capture, spec, options) {
  return deriveListOn(module, capture, [spec], options)[0];
}

// What a SPEC names on `capture` (only its names are read: bodies', markers' and segments'),
// parsed by the C++: { kind, items: [{ role, name, type }] }; throws a CaptureError 'BAD_SPEC'.
export function parseSpecOn(module, capture, spec, { fileName } = {}) {
  const analysis = analysisOf(module, capture, fileName);
  try {
    const parsed = analysis._parse(String(spec));
    if (parsed.error) throw specError(parsed.error, String(spec));
    return { spec: String(spec), kind: parsed.kind, items: parsed.items };
  } finally {
    analysis._release();
    analysis.delete();
  }
}

// A SPEC from its parts ({ kind, items: [names], options: { sequence, cutoff, frame, method,
// max_gap } }), as the C++ writes it; throws a CaptureError 'BAD_SPEC'.
export function formatSpecOn(module, request) {
  const r = module._formatSpec({ kind: String(request?.kind ?? ''), items: (request?.items ?? []).map(String), options: request?.options ?? {} });
  if (r.error) throw specError(r.error);
  return r.spec;
}

const toSpec = (module, s) => (typeof s === 'string' ? s : formatSpecOn(module, s));
const isRequest = (s) => typeof s === 'string' || (s && typeof s === 'object' && typeof s.kind === 'string');

// Resolves to { spec, kind, label, heading, name, of, subject, sequence, sequenceSource, context,
// items, parts, columns, columnInfo, values, warnings } (web/lib/index.d.ts): values one Float64Array
// per column, NaN where undefined, the numbers `sixdof derive` writes. A SPEC is a string or its
// parts ({ kind, items, options }). Given an array, resolves to an array of results, in order:
// the same numbers, with what the SPECs share read and computed once (the time base; a point's
// differences for its velocity, speed and acceleration). options.fileName names the file in
// sentences. Rejects with a CaptureError: 'BAD_SPEC' (the C++ sentence, `reason` its code and
// `fields`; for a list, the first SPEC that fails, and no result), 'LOAD', 'OUT_OF_MEMORY'.
export async function deriveSeries(capture, spec, options = {}) {
  const list = Array.isArray(spec);
  const specs = list ? spec : [spec];
  if (!specs.every(isRequest)) {
    throw new TypeError('deriveSeries() takes a SPEC string, such as "velocity:Drone", its parts ({ kind, items, options }), or an array of them.');
  }
  return withModule((module) => {
    const strings = specs.map((s) => toSpec(module, s));
    return list ? deriveListOn(module, capture, strings, options) : deriveOn(module, capture, strings[0], options);
  });
}

// What a SPEC names on the capture, without computing it: { spec, kind, items }.
export async function parseSpec(capture, spec, options = {}) {
  return withModule((module) => parseSpecOn(module, capture, toSpec(module, spec), options));
}

// The grammar of SPECs, from the C++'s table, once per thread: { kinds: [{ name, text, roles,
// options, parts, subject }], kind(name), format(request) -> the SPEC string, parse(capture,
// spec, { fileName }) -> { spec, kind, items } (both throw a CaptureError 'BAD_SPEC') }: sync
// once resolved, for forms and checks that run on every keystroke.
let grammar = null;
export async function specGrammar() {
  grammar ??= withModule((module) => {
    const kinds = module._specKinds();
    return Object.freeze({
      kinds,
      kind: (name) => kinds.find((k) => k.name === name),
      format: (request) => formatSpecOn(module, request),
      parse: (capture, spec, options) => parseSpecOn(module, capture, spec, options),
    });
  }).catch((e) => {
    grammar = null;
    throw e;
  });
  return grammar;
}
// run(module) on this thread's wasm module: a module that cannot load is a 'LOAD' error; a
// failure inside it other than a CaptureError drops the module (it may be broken) and becomes
// 'OUT_OF_MEMORY' or the like (fatalError).
export async function withModule(run) {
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
