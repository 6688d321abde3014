// Derived series: deriveSeries (web/lib: the C++ analysis, in the wasm) on the open capture for a
// SPEC ("velocity:aircraft:10"), kept in the store and plotted after the file's own groups. Of a
// measurement, on the file that holds the items the SPEC names (specFile), on that file's time.
// createDeriver().add(spec) is the one path for window.viewer.derive, the Add form and a link
// (addAll: a link's SPECs, derived as one list where they can be).
import { CaptureError, deriveSeries } from '../../lib/index.js';
import { ANGLE_COLORS, AXIS, paletteColor } from '../theme.js';
import { filledGroup, isFilledSpec } from './filled.js';

const AXIS_COLORS = [AXIS.x, AXIS.y, AXIS.z];

export const derivedGroupId = (spec) => `derived:${spec}`;

const NAMED_TYPES = new Set(['body', 'segment', 'marker']);

// The index of the file of `model` whose items a SPEC names: the first, time base first, holding
// every part of the SPEC that names a body, segment or marker of any file (the other parts are
// options: a cutoff, a sequence). Throws a sentence when the names are in different files.
export function specFile(model, spec) {
  const names = model.files.map((f) => new Set(model.items.filter((it) => it.file === f.index && NAMED_TYPES.has(it.type) && it.name).map((it) => it.name)));
  const named = String(spec).split(':').slice(1).filter((p) => names.some((s) => s.has(p)));
  const order = [model.base, ...model.files.map((f) => f.index).filter((k) => k !== model.base)];
  const k = order.find((f) => named.every((p) => names[f].has(p)));
  if (k !== undefined) return k;
  const where = named.map((p) => `${p} (${model.files[names.findIndex((s) => s.has(p))].name})`).join(', ');
  throw new Error(`The items of “${spec}” are in different files of the measurement: ${where}. A derived series takes its items from one file.`);
}

// A SPEC of a measurement runs on one file (specFile: the time base where it names no item of
// any), whose sentence for an unknown name lists that file's items only ("… of this file; its
// bodies are none and its markers …"): the same error naming the file and what the others hold,
// a few names each.
const SHOWN_NAMES = 5;
export function inMeasurement(model, file, err) {
  if (model.files.length < 2 || err?.code !== 'BAD_SPEC' || !/ this file/.test(err.message)) return err;
  const TYPES = { body: 'bodies', segment: 'segments', marker: 'markers' };
  const held = model.files.filter((f) => f.index !== file).flatMap((f) => {
    const parts = Object.entries(TYPES).flatMap(([type, word]) => {
      const names = model.items.filter((it) => it.file === f.index && it.type === type && it.name).map((it) => `'${it.name}'`);
      if (!names.length) return [];
      const more = names.length > SHOWN_NAMES ? `, … (${names.length})` : '';
      return [`the ${word} ${names.slice(0, SHOWN_NAMES).join(', ')}${more}`];
    });
    return parts.length ? [`${f.name} has ${parts.join(' and ')}`] : [];
  });
  if (!held.length) return err;
  const name = model.files[file].name;
  return new CaptureError('BAD_SPEC', `${err.message.replace(/ this file/g, ` this file (${name})`)} In this measurement, ${held.join('; ')}.`, { cause: err });
}

// The part of a column name after its SPEC ("velocity:aircraft x" -> "x"); a one-column SPEC's
// column (named as the SPEC) by its kind ("distance:P:Q" -> "distance"); the whole name else.
export function columnLabel(spec, column) {
  if (column === spec) return spec.startsWith('angle3:') ? 'angle' : spec.split(':')[0];
  return column.startsWith(`${spec} `) ? column.slice(spec.length + 1) : column;
}

// The colour the 3D view gives the item a SPEC is about (velocity:X: X; relative:A:B: B, the body
// described), so that its plot's swatch names the same thing; undefined where the SPEC is about
// several items (distance, angle3) or the item has no colour.
const SUBJECT_PART = { angles: 1, velocity: 1, speed: 1, acceleration: 1, angvel: 1, relative: 2 };
export function subjectColor(model, file, spec) {
  const parts = String(spec).split(':');
  const name = parts[SUBJECT_PART[parts[0]]];
  if (name === undefined) return undefined;
  return model.items.find((it) => it.file === file && NAMED_TYPES.has(it.type) && it.name === name)?.color;
}

function seriesColor(kind, k, n, own) {
  if (n === 1) return own;
  if (kind === 'angles') return ANGLE_COLORS[k % 3];
  if (kind === 'relative') return k < 3 ? AXIS_COLORS[k] : ANGLE_COLORS[(k - 3) % 3];
  return n <= 3 ? AXIS_COLORS[k] : paletteColor(k);
}

// The y axis' unit of each SPEC kind (cpp/include/sixdof/analysis.h), so that a derived plot's
// axes line up with the file's plots.
const UNITS = {
  angles: 'deg',
  relative: 'mm, deg', // derivedGroups plots it as two, 'mm' and 'deg'
  velocity: 'mm/s',
  speed: 'mm/s',
  acceleration: 'mm/s²',
  angvel: 'deg/s',
  distance: 'mm',
  angle3: 'deg',
};

// The plot group of result number `index` of the store's derived list; its card is named by the
// result's label ("aircraft velocity, unfiltered, mm/s"), one series per column.
export function derivedGroup(result, index) {
  if (isFilledSpec(result.spec)) return filledGroup(result, index, columnLabel); // measured solid, filled dashed
  const kind = result.spec.split(':')[0];
  const n = result.columns.length;
  const own = result.color ?? paletteColor(index);
  return {
    id: derivedGroupId(result.spec),
    quantity: 'derived',
    title: '', // the label says what it is, unit included
    unit: UNITS[kind] ?? '',
    spec: result.spec,
    item: { id: `d${index}`, label: result.label, color: own, file: result.file }, // file: undefined = the time base
    series: result.columns.map((c, k) => ({
      label: columnLabel(result.spec, c),
      values: result.values[k],
      color: seriesColor(kind, k, n, own),
    })),
  };
}

// The plots of result number `index`: derivedGroup's one, but a pose as two, its position (mm; id
// derivedGroupId) and its angles (deg; that id + '#angles'), each on an axis of its own unit: on
// one axis 20 degrees were a flat line beside 400 mm. A pose: a relative pose, or a body gap-filled
// (its measured and filled series, two per column). Both cards are the one SPEC's (its remove
// button removes both); viewer.stats and custom plots take derivedGroup's whole.
export function derivedGroups(result, index) {
  const whole = derivedGroup(result, index);
  const kind = result.spec.split(':')[0];
  const perColumn = kind === 'filled' ? 2 : 1;
  if (!(kind === 'relative' || kind === 'filled') || whole.series.length !== 6 * perColumn) return [whole];
  // "aircraft in gimbal, XYZ", "aircraft gap-filled (linear, rotation by SLERP, gaps up to 0.5 s)"
  const [, label = result.label, convention = ''] = result.label.match(/^(.*): position mm, angles (.*?) ?deg$/) ?? [];
  const part = (suffix, title, unit, series, stats) => ({ ...whole, id: whole.id + suffix, title, unit, item: { ...whole.item, label }, series, ...(stats && { statsSeries: stats }) });
  const cut = 3 * perColumn;
  const angles = convention ? `Angles ${convention}` : 'Angles'; // "Angles XYZ (the file's own)"
  return [
    part('', 'Position', 'mm', whole.series.slice(0, cut), whole.statsSeries?.slice(0, 3)),
    part('#angles', angles, 'deg', whole.series.slice(cut), whole.statsSeries?.slice(3)),
  ];
}

// add(spec, { reveal, notify }) resolves to the deriveSeries result once it is in the store (and
// its plot brought into sight unless reveal is false), or rejects with the error, whose sentence
// the notice shows unless notify is false (the Add form says it beside itself); the capture stays
// open either way. Calls are answered in the order made.
export function createDeriver({ store, notice }) {
  let chain = Promise.resolve();
  const queued = []; // SPECs asked for and not answered yet, in order
  const listed = new Map(); // SPEC -> Promise of its result from addAll's list, for add() to take

  function add(spec, { reveal = true, notify = true } = {}) {
    const model = store.model;
    spec = String(spec ?? '');
    if (!model) return Promise.reject(new Error('Open a capture before adding a derived series.'));
    queued.push(spec);
    const settle = () => queued.splice(queued.indexOf(spec), 1);
    let fresh = false;
    let file = model.base; // the file the SPEC runs on
    const job = chain
      .then(() => {
        const fromList = listed.get(spec);
        listed.delete(spec);
        const shown = store.derived.find((d) => d.spec === spec);
        fresh = !shown;
        if (shown) return shown;
        file = specFile(model, spec);
        // A skeleton's segments are bodies to a SPEC (the C++ makes their rotations).
        return (fromList ?? deriveSeries(model.files[file].capture, spec)).then((r) => Object.assign(r, { file, color: subjectColor(model, file, spec) }));
      })
      .then(
        (result) => {
          settle();
          if (store.model !== model) return result;
          store.addDerived(result);
          if (fresh && result.warnings?.length) notice.show(result.label, result.warnings.join(' '), 'info');
          if (reveal) store.reveal(derivedGroupId(result.spec));
          return result;
        },
        (failure) => {
          const err = inMeasurement(model, file, failure);
          settle();
          if (store.model === model && notify) notice.show(`Could not add “${spec}”`, err?.message ?? String(err), 'error');
          throw err;
        },
      );
    chain = job.catch(() => null);
    return job;
  }

  // add() of each SPEC, in order (the promises of each), with the SPECs of one file derived as one
  // list first (deriveSeries of an array: the time base and the arrays SPECs share copied once, a
  // point's velocity and acceleration computed together); where the list fails (a SPEC that does
  // not fit the file), each is derived on its own, so that the others still open. A link's path.
  function addAll(specs, options) {
    const model = store.model;
    const byFile = new Map();
    for (const spec of new Set(specs.map(String))) {
      if (!model || store.derived.some((d) => d.spec === spec) || listed.has(spec)) continue;
      let file;
      try {
        file = specFile(model, spec);
      } catch {
        continue; // add() says why
      }
      byFile.set(file, [...(byFile.get(file) ?? []), spec]);
    }
    for (const [file, list] of byFile) {
      if (list.length < 2) continue;
      const capture = model.files[file].capture;
      const all = deriveSeries(capture, list);
      list.forEach((spec, i) => listed.set(spec, all.then((results) => results[i], () => deriveSeries(capture, spec))));
    }
    return specs.map((spec) => add(spec, options));
  }

  return {
    add,
    addAll,
    remove: (spec) => store.removeDerived(spec),
    // The SPECs shown, then those still being computed: what a share link keeps.
    get specs() {
      return [...store.derived.map((d) => d.spec), ...queued.filter((s) => !store.derived.some((d) => d.spec === s))];
    },
  };
}
