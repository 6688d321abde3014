// Derived series: deriveSeries (web/lib: the C++ analysis, in the wasm) on the open capture for a
// SPEC ("velocity:aircraft:10"), kept in the store and plotted after the file's own groups. Of a
// measurement, on the file that holds the items the SPEC names (specFile), on that file's time.
// createDeriver().add(spec) is the one path for window.viewer.derive, the Add form and a link
// (addAll: a link's SPECs, derived as one list where they can be); result(spec) the one way to a
// result not shown. What a result is (kind, items, parts, units, column names) is the C++'s
// answer: nothing here parses a SPEC, a label or a sentence.
import { CaptureError, deriveSeries, specGrammar } from '../../lib/index.js';
import { ANGLE_COLORS, AXIS, paletteColor } from '../theme.js';
import { filledGroup } from './filled.js';

const AXIS_COLORS = [AXIS.x, AXIS.y, AXIS.z];

export const derivedGroupId = (spec) => `derived:${spec}`;

// An item a SPEC names, of a file of `model`, by the C++'s description of it ({ name, type }).
const TYPES = { body: ['body', 'segment'], segment: ['body', 'segment'], marker: ['marker'], plate: ['plate'], channel: ['channel'] };
const holds = (model, file, it) => model.items.some((m) => m.file === file && m.name === it.name && TYPES[it.type]?.includes(m.type));

// The index of the file of `model` whose items a SPEC names: the first, time base first, holding
// every item the C++ finds it naming among the names of all the files; the time base where it
// names none (deriveSeries then says what is unknown) or the model has one file. Rejects with a
// sentence when the items are in different files.
export async function specFile(model, spec) {
  if (model.files.length < 2) return model.base;
  const grammar = await specGrammar();
  const named = (type) => [...new Set(model.items.filter((it) => it.type === type && it.name).map((it) => it.name))].map((name) => ({ name }));
  const plates = named('plate').map(({ name }) => ({ name, force: [-1, -1, -1], moment: [-1, -1, -1], cop: [-1, -1, -1] }));
  const all = { bodies: named('body'), markers: named('marker'), segments: named('segment'), forcePlates: plates, channels: named('channel'), time: [], metadata: {} };
  let items;
  try {
    items = grammar.parse(all, String(spec)).items;
  } catch {
    return model.base;
  }
  const order = [model.base, ...model.files.map((f) => f.index).filter((k) => k !== model.base)];
  const k = order.find((f) => items.every((it) => holds(model, f, it)));
  if (k !== undefined) return k;
  const where = items.map((it) => `${it.name} (${model.files[order.find((f) => holds(model, f, it))].name})`).join(', ');
  throw new Error(`The items of “${spec}” are in different files of the measurement: ${where}. A derived series takes its items from one file.`);
}

// A SPEC of a measurement runs on one file (specFile), whose sentence for an unknown name lists
// that file's items only: the sentence the C++ gives naming the file (err.spec parsed again with
// the file's name), then what the other files hold, a few names each.
const SHOWN_NAMES = 5;
const UNKNOWN = new Set(['UNKNOWN_BODY', 'UNKNOWN_ITEM', 'UNKNOWN_CHANNEL']);
export async function inMeasurement(model, file, err) {
  if (model.files.length < 2 || err?.code !== 'BAD_SPEC' || !UNKNOWN.has(err.reason) || err.spec === undefined) return err;
  const WORDS = { body: 'bodies', segment: 'segments', marker: 'markers', channel: 'channels' };
  const held = model.files.filter((f) => f.index !== file).flatMap((f) => {
    const parts = Object.entries(WORDS).flatMap(([type, word]) => {
      const names = model.items.filter((it) => it.file === f.index && it.type === type && it.name).map((it) => `'${it.name}'`);
      if (!names.length) return [];
      const more = names.length > SHOWN_NAMES ? `, … (${names.length})` : '';
      return [`the ${word} ${names.slice(0, SHOWN_NAMES).join(', ')}${more}`];
    });
    return parts.length ? [`${f.name} has ${parts.join(' and ')}`] : [];
  });
  if (!held.length) return err;
  const grammar = await specGrammar();
  let named = err;
  try {
    grammar.parse(model.files[file].capture, err.spec, { fileName: model.files[file].name });
  } catch (e) {
    named = e;
  }
  return new CaptureError('BAD_SPEC', `${named.message} In this measurement, ${held.join('; ')}.`, { reason: err.reason, fields: err.fields, cause: err });
}

// The short name of column k of a result ("vx", "X", "speed", "distance", "filled").
export const columnLabel = (result, k) => result.columnInfo[k].component;

// The colour the 3D view gives the item a SPEC is about (velocity:X: X; relative:A:B: B, the body
// described; the C++ says which: result.subject), so that its plot's swatch names the same thing;
// undefined where the SPEC is about several items (distance, angle3), names none, or the item has
// no colour. `what`: a result, or a SPEC (parsed on that file's capture).
export async function subjectColor(model, file, what) {
  let r = what;
  if (typeof what === 'string') {
    const grammar = await specGrammar();
    try {
      const parsed = grammar.parse(model.files[file].capture, what);
      r = { ...parsed, subject: grammar.kind(parsed.kind).subject };
    } catch {
      return undefined;
    }
  }
  const it = r.items?.[r.subject];
  return it && model.items.find((m) => m.file === file && m.name === it.name && TYPES[it.type]?.includes(m.type))?.color;
}

function seriesColor(result, k, own) {
  const n = result.columns.length;
  if (n === 1) return own;
  const part = result.parts.find((p) => k >= p.first && k < p.first + p.count);
  const j = k - (part?.first ?? 0);
  if (part?.name === 'angles') return ANGLE_COLORS[j % 3];
  if (result.parts.length > 1) return AXIS_COLORS[j % 3];
  return n <= 3 ? AXIS_COLORS[k] : paletteColor(k);
}

// The parts of a result that are plotted (the 0/1 "filled" flags are not), each with its unit.
const plotted = (result) => result.parts.filter((p) => p.unit);

// The plot group of result number `index` of the store's derived list; its card is named by the
// result's label ("aircraft velocity, unfiltered, mm/s"), one series per column, on the unit of
// its parts ("mm, deg" for a pose: derivedGroups plots it as two). `result` stays on the group.
export function derivedGroup(result, index) {
  if (result.kind === 'filled') return filledGroup(result, index); // measured solid, filled dashed
  const own = result.color ?? paletteColor(index);
  return {
    id: derivedGroupId(result.spec),
    quantity: 'derived',
    title: '', // the label says what it is, unit included
    unit: [...new Set(plotted(result).map((p) => p.unit))].join(', '),
    spec: result.spec,
    result,
    // file: undefined = the time base; context: the side it is of ('Left', 'Right'; a joint), else ''
    item: { id: `d${index}`, label: result.label, color: own, file: result.file, context: result.context ?? '' },
    series: result.columns.map((_, k) => ({
      label: columnLabel(result, k),
      values: result.values[k],
      color: seriesColor(result, k, own),
    })),
  };
}

// The plots of result number `index`: derivedGroup's one, but a result of several parts (a pose:
// a relative pose, a body gap-filled) as one card per part, its position (mm; id derivedGroupId)
// and its angles (deg; that id + '#angles'), each on an axis of its own unit, titled by the part
// and named by the result's heading. Both cards are the one SPEC's (its remove button removes
// both); viewer.stats and custom plots take derivedGroup's whole.
export function derivedGroups(result, index) {
  const whole = derivedGroup(result, index);
  const parts = plotted(result);
  if (parts.length < 2) return [whole];
  const perColumn = whole.series.length / parts.reduce((n, p) => n + p.count, 0); // filled: measured and filled
  return parts.map((p, i) => ({
    ...whole,
    id: i === 0 ? whole.id : `${whole.id}#${p.name}`,
    title: p.title,
    unit: p.unit,
    item: { ...whole.item, label: result.heading },
    series: whole.series.slice(p.first * perColumn, (p.first + p.count) * perColumn),
    ...(whole.statsSeries && { statsSeries: whole.statsSeries.slice(p.first, p.first + p.count) }),
  }));
}

// add(spec, { reveal, notify }) resolves to the deriveSeries result once it is in the store (and
// its plot brought into sight unless reveal is false), or rejects with the error, whose sentence
// the notice shows unless notify is false (the Add form says it beside itself); the capture stays
// open either way. Calls are answered in the order made. result(spec) is the one way to a SPEC's
// result for the open capture (custom plots, the convention select): computed once per capture,
// whether shown or not; its `file` says which file of a measurement it ran on, its `color` the
// colour of the item it is about.
export function createDeriver({ store, notice }) {
  let chain = Promise.resolve();
  const queued = []; // SPECs asked for and not answered yet, in order
  const listed = new Map(); // SPEC -> Promise of its result from addAll's list, for result() to take
  let cache = new Map(); // SPEC -> Promise of its result, for `cached`
  let cached = null; // the model the cache is of

  function result(spec, model = store.model) {
    spec = String(spec ?? '');
    if (!model) return Promise.reject(new Error('Open a capture before adding a derived series.'));
    if (cached !== model) {
      cache = new Map();
      cached = model;
    }
    const shown = store.model === model && store.derived.find((d) => d.spec === spec);
    if (shown) return Promise.resolve(shown);
    if (!cache.has(spec)) {
      const fromList = listed.get(spec);
      listed.delete(spec);
      cache.set(spec, (async () => {
        const file = await specFile(model, spec); // rejects where the items are in different files
        // A skeleton's segments are bodies to a SPEC (the C++ makes their rotations).
        const r = await (fromList ?? deriveSeries(model.files[file].capture, spec)).catch((e) => {
          throw Object.assign(e, { file });
        });
        return Object.assign(r, { file, color: await subjectColor(model, file, r) });
      })());
    }
    return cache.get(spec);
  }

  function add(spec, { reveal = true, notify = true } = {}) {
    const model = store.model;
    spec = String(spec ?? '');
    if (!model) return Promise.reject(new Error('Open a capture before adding a derived series.'));
    queued.push(spec);
    const settle = () => queued.splice(queued.indexOf(spec), 1);
    let fresh = false;
    const job = chain
      .then(() => {
        fresh = !store.derived.some((d) => d.spec === spec);
        return result(spec, model);
      })
      .then(
        (r) => {
          settle();
          if (store.model !== model) return r;
          store.addDerived(r);
          if (fresh && r.warnings?.length) notice.show(r.label, r.warnings.join(' '), 'info');
          if (reveal) store.reveal(derivedGroupId(r.spec));
          return r;
        },
        async (failure) => {
          const err = await inMeasurement(model, failure?.file ?? model.base, failure);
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
    const listing = (async () => {
      const byFile = new Map();
      for (const spec of new Set(specs.map(String))) {
        if (!model || store.derived.some((d) => d.spec === spec) || listed.has(spec) || (cached === model && cache.has(spec))) continue;
        const file = await specFile(model, spec).catch(() => null); // add() says why
        if (file !== null) byFile.set(file, [...(byFile.get(file) ?? []), spec]);
      }
      for (const [file, list] of byFile) {
        if (list.length < 2) continue;
        const capture = model.files[file].capture;
        const all = deriveSeries(capture, list);
        list.forEach((spec, i) => listed.set(spec, all.then((results) => results[i], () => deriveSeries(capture, spec))));
      }
    })();
    chain = chain.then(() => listing); // the adds below wait for the list
    return specs.map((spec) => add(spec, options));
  }

  return {
    add,
    addAll,
    result,
    remove: (spec) => store.removeDerived(spec),
    // The SPECs shown, then those still being computed: what a share link keeps.
    get specs() {
      return [...store.derived.map((d) => d.spec), ...queued.filter((s) => !store.derived.some((d) => d.spec === s))];
    },
  };
}
