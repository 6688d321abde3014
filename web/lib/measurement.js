// A QTM measurement is several exports of one capture (name.tsv, name_6D.tsv, name_s_<skeleton>.tsv,
// name_a.tsv, name_f_<n>.tsv, name_e.tsv): openSet opens each file with openCapture, groups them
// by base name or TIME_STAMP, and maps a capture time to each file's nearest sample (nearest.js).
// A C3D holds several of them (its capture's `parts`, parse.js): each part is an entry of its own,
// named as QTM names that export with the C3D's extension (trial.c3d, trial_6D.c3d, trial_a.c3d,
// trial_f_1.c3d), so a C3D and the TSV exports of the same trial group by their base name.
//
// Contract: resolves when at least one file opened (the others carry their error and a notice);
// rejects with a CaptureError of code 'NONE_OPENED' (errors: one per file) when none did, with
// 'CANCELLED' when options.signal aborts, and with a TypeError when files is not a non-empty list
// of named sources.

import { CaptureError, cancelledError } from './errors.js';
import { nearestSample } from './nearest.js';

// The suffix QTM appends for each kind of export (after the base name, before .tsv).
const SUFFIX = {
  '6D': /_6D$/i,
  skeleton: /_s_(?:(?!_s_).)+$/, // from the last '_s_': the skeleton name
  analog: /_a(_\d+)?$/i,
  force: /_f(_\d+)?$/i,
  eye: /_[eg](_\d+)?$/i,
};

// The measurement's base name of a file: its name without directory, extension and the suffix of
// its kind (the first known suffix that fits when the kind is not known, as for a file that did
// not open). 'walk_01_s_Walker.tsv' (skeleton) -> 'walk_01'; 'walk_01_f_2.tsv' (force) -> 'walk_01'.
export function baseName(name, kind) {
  const s = name.split(/[\\/]/).pop().replace(/\.[^.]*$/, '');
  for (const k of kind ? [kind] : Object.keys(SUFFIX)) {
    const re = SUFFIX[k];
    if (re && re.test(s) && s.replace(re, '')) return s.replace(re, '');
  }
  return s;
}

function describe(entry, i) {
  if (entry === null || entry === undefined) throw new TypeError(`openCaptures(): file ${i + 1} is ${entry}.`);
  if (typeof entry === 'object' && 'source' in entry && !(typeof Blob !== 'undefined' && entry instanceof Blob)) {
    if (typeof entry.name !== 'string' || !entry.name) {
      throw new TypeError(`openCaptures(): file ${i + 1} ({ name, source }) has no name.`);
    }
    return { name: entry.name, source: toSource(entry.source, i) };
  }
  if (typeof Blob !== 'undefined' && entry instanceof Blob) {
    if (typeof entry.name === 'string' && entry.name) return { name: entry.name, source: entry };
    throw new TypeError(`openCaptures(): file ${i + 1} is a Blob without a name: pass { name, source }.`);
  }
  if (typeof entry === 'string' || entry instanceof URL) {
    const path = String(entry).split(/[?#]/)[0];
    const last = path.split('/').pop();
    let name = last;
    try {
      name = decodeURIComponent(last);
    } catch {
      // keep the raw segment
    }
    return { name: name || String(entry), source: entry };
  }
  throw new TypeError(
    `openCaptures(): file ${i + 1} must be a File, an http(s) URL, or { name, source } ` +
      '(source: a Blob, URL, ArrayBuffer or typed array).',
  );
}

function toSource(source, i) {
  if (source instanceof ArrayBuffer) return new Blob([source]);
  if (ArrayBuffer.isView(source)) {
    return new Blob([new Uint8Array(source.buffer, source.byteOffset, source.byteLength)]);
  }
  if ((typeof Blob !== 'undefined' && source instanceof Blob) || typeof source === 'string' || source instanceof URL) {
    return source;
  }
  throw new TypeError(`openCaptures(): the source of file ${i + 1} is not a Blob, URL, ArrayBuffer or typed array.`);
}

// The rate of a file's rows as the reader gives it (FREQUENCY, else CHANNEL_FREQUENCIES where all
// channels share one), or null.
function rowFrequency(capture) {
  const f = capture.metadata.frequency;
  return Number.isFinite(f) && f > 0 ? f : null;
}

function entryFor(name, capture) {
  const t = capture.time;
  const n = t.length;
  const timed = n > 0 && Number.isFinite(t[0]) && Number.isFinite(t[n - 1]);
  return {
    name,
    kind: capture.kind,
    frames: capture.frame.length,
    frequency: rowFrequency(capture),
    capture,
    error: null,
    baseName: baseName(name, capture.kind),
    timeStamp: capture.metadata.timeStamp.dateTime.trim(),
    group: -1,
    start: timed ? t[0] : null,
    end: timed ? t[n - 1] : null,
  };
}

// The entries of one opened file: itself, and a C3D's parts after it (the capture loses `parts`).
// input: the file's index in the list given, kept on each entry.
function entriesOf(name, capture, input) {
  const { parts, ...own } = capture;
  const list = [{ ...entryFor(name, parts ? own : capture), input }];
  for (const part of parts || []) {
    const named = name.replace(/(\.[^./\\]*)?$/, (ext) => `${part.suffix}${ext}`);
    list.push({ ...entryFor(named, part.capture), input });
  }
  return list;
}

function failedEntry(name, error) {
  return {
    name, kind: null, frames: 0, frequency: null, capture: null, error,
    baseName: baseName(name, null), timeStamp: '', group: -1, start: null, end: null,
  };
}

// Groups of file indices (opened files only): two files are together when their base names are
// equal (ignoring case) or their TIME_STAMP date and time are equal and not empty. The group with
// the most files comes first (a tie: the one with the earliest file); the rest keep file order.
function group(files) {
  const parent = files.map((_, i) => i);
  const find = (i) => (parent[i] === i ? i : (parent[i] = find(parent[i])));
  const byBase = new Map();
  const byStamp = new Map();
  files.forEach((f, i) => {
    if (!f.capture) return;
    for (const [map, key] of [[byBase, f.baseName.toLowerCase()], [byStamp, f.timeStamp]]) {
      if (!key) continue;
      if (map.has(key)) parent[find(i)] = find(map.get(key));
      else map.set(key, i);
    }
  });
  const groups = new Map();
  files.forEach((f, i) => {
    if (!f.capture) return;
    const root = find(i);
    if (!groups.has(root)) groups.set(root, []);
    groups.get(root).push(i);
  });
  const list = [...groups.values()];
  const main = list.reduce((best, g) => (g.length > best.length ? g : best), list[0]);
  return [main, ...list.filter((g) => g !== main)];
}

const quote = (name) => `'${name}'`;

function notices(files, groups) {
  const out = [];
  const main = groups[0];
  const label = files[main[0]].baseName;
  for (const g of groups.slice(1)) {
    const names = g.map((i) => files[i].name);
    const what = names.length === 1 ? 'does' : 'do';
    out.push({
      code: 'NOT_IN_MEASUREMENT',
      files: names,
      message:
        `${names.map(quote).join(', ')} ${what} not belong to the measurement ${quote(label)} ` +
        `(another base name and TIME_STAMP); opened beside it.`,
    });
  }
  files.forEach((f) => {
    if (f.error) {
      out.push({ code: 'FILE_FAILED', files: [f.name], message: `${quote(f.name)} could not be opened: ${f.error.message}` });
    }
  });
  return out;
}

function sampleIndexOf(entry, t) {
  if (entry.start === null || Number.isNaN(t)) return -1;
  const time = entry.capture.time;
  if (t <= entry.start) return 0;
  if (t >= entry.end) return time.length - 1;
  return nearestSample(time, t);
}

// Opens every file in order (one at a time, each through openCapture and so its Worker).
export async function openSet(files, options, openCapture) {
  const { onProgress, signal, ...rest } = options || {};
  if (!Array.isArray(files) || files.length === 0) {
    throw new TypeError('openCaptures() takes a non-empty array of files.');
  }
  const described = files.map(describe);
  const entries = [];
  for (const [index, { name, source }] of described.entries()) {
    if (signal && signal.aborted) throw cancelledError(signal);
    const progress = onProgress ? (p) => onProgress({ index, name, ...p }) : undefined;
    try {
      entries.push(...entriesOf(name, await openCapture(source, { ...rest, signal, onProgress: progress }), index));
    } catch (e) {
      if (e instanceof CaptureError && e.code === 'CANCELLED') throw e;
      if (!(e instanceof CaptureError)) throw e; // a TypeError from a bad source, or a bug
      entries.push({ ...failedEntry(name, e), input: index });
    }
  }
  return setOf(entries);
}

// The measurement of one file already opened (a C3D's parts as its files; a TSV export alone).
export function captureSet(name, capture) {
  return setOf(entriesOf(name, capture, 0));
}

function setOf(entries) {
  const opened = entries.filter((f) => f.capture);
  if (opened.length === 0) {
    const list = entries.map((f) => `${quote(f.name)}: ${f.error.message}`).join(' ');
    const what = entries.length === 1 ? 'The file could not be opened' : `None of the ${entries.length} files could be opened`;
    const error = new CaptureError('NONE_OPENED', `${what}. ${list}`);
    error.errors = entries.map((f) => ({ name: f.name, error: f.error }));
    throw error;
  }
  const groups = group(entries);
  groups.forEach((g, k) => g.forEach((i) => (entries[i].group = k)));
  const timed = opened.filter((f) => f.start !== null);
  const main = entries[groups[0][0]];
  return {
    name: main.baseName,
    timeStamp: main.timeStamp,
    files: entries,
    groups,
    span: timed.length
      ? { start: Math.min(...timed.map((f) => f.start)), end: Math.max(...timed.map((f) => f.end)) }
      : { start: null, end: null },
    notices: notices(entries, groups),
    sampleIndex(file, t) {
      const entry = entries[file];
      return entry ? sampleIndexOf(entry, t) : -1;
    },
    samplesAt(t) {
      return entries.map((entry) => {
        const index = sampleIndexOf(entry, t);
        if (index < 0) return null;
        const clamped = t < entry.start ? 'before' : t > entry.end ? 'after' : null;
        return { index, frame: entry.capture.frame[index], time: entry.capture.time[index], clamped };
      });
    },
  };
}
