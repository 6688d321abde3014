// Derived series: deriveSeries (web/lib: the C++ analysis, in the wasm) on the open capture for a
// SPEC ("velocity:aircraft:10"), kept in the store and plotted after the file's own groups.
// createDeriver().add(spec) is the one path for window.viewer.derive, the Add form and a link.
import { deriveSeries } from '../../lib/index.js';
import { ANGLE_COLORS, AXIS, paletteColor } from '../theme.js';
import { filledGroup, isFilledSpec } from './filled.js';
import { withSegmentsAsBodies } from './model-kinds.js';

const AXIS_COLORS = [AXIS.x, AXIS.y, AXIS.z];

export const derivedGroupId = (spec) => `derived:${spec}`;

// The part of a column name after its SPEC ("velocity:aircraft x" -> "x"); a one-column SPEC's
// column (named as the SPEC) by its kind ("distance:P:Q" -> "distance"); the whole name else.
export function columnLabel(spec, column) {
  if (column === spec) return spec.startsWith('angle3:') ? 'angle' : spec.split(':')[0];
  return column.startsWith(`${spec} `) ? column.slice(spec.length + 1) : column;
}

function seriesColor(kind, k, n, index) {
  if (n === 1) return paletteColor(index);
  if (kind === 'angles') return ANGLE_COLORS[k % 3];
  if (kind === 'relative') return k < 3 ? AXIS_COLORS[k] : ANGLE_COLORS[(k - 3) % 3];
  return n <= 3 ? AXIS_COLORS[k] : paletteColor(k);
}

// The y axis' unit of each SPEC kind (cpp/include/sixdof/analysis.h), so that a derived plot's
// axes line up with the file's plots.
const UNITS = {
  angles: 'deg',
  relative: 'mm, deg',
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
  return {
    id: derivedGroupId(result.spec),
    quantity: 'derived',
    title: '', // the label says what it is, unit included
    unit: UNITS[kind] ?? '',
    spec: result.spec,
    item: { id: `d${index}`, label: result.label, color: paletteColor(index) },
    series: result.columns.map((c, k) => ({
      label: columnLabel(result.spec, c),
      values: result.values[k],
      color: seriesColor(kind, k, n, index),
    })),
  };
}

// add(spec, { reveal }) resolves to the deriveSeries result once it is in the store (and its plot
// brought into sight unless reveal is false), or rejects with the error, whose sentence the
// notice shows; the capture stays open either way. Calls are answered in the order made.
export function createDeriver({ store, notice }) {
  let chain = Promise.resolve();
  const queued = []; // SPECs asked for and not answered yet, in order

  function add(spec, { reveal = true } = {}) {
    const model = store.model;
    spec = String(spec ?? '');
    if (!model) return Promise.reject(new Error('Open a capture before adding a derived series.'));
    queued.push(spec);
    const settle = () => queued.splice(queued.indexOf(spec), 1);
    let fresh = false;
    const job = chain
      .then(() => {
        const shown = store.derived.find((d) => d.spec === spec);
        fresh = !shown;
        return shown ?? deriveSeries(withSegmentsAsBodies(model.capture), spec); // segments as bodies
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
        (err) => {
          settle();
          if (store.model === model) notice.show(`Could not add “${spec}”`, err?.message ?? String(err), 'error');
          throw err;
        },
      );
    chain = job.catch(() => null);
    return job;
  }

  return {
    add,
    remove: (spec) => store.removeDerived(spec),
    // The SPECs shown, then those still being computed: what a share link keeps.
    get specs() {
      return [...store.derived.map((d) => d.spec), ...queued.filter((s) => !store.derived.some((d) => d.spec === s))];
    },
  };
}
