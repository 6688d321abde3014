// When a force plate is loaded, and its contacts: the C++'s answer (web/lib plateContacts,
// cpp/include/sixdof/plates.h), asked once when a model opens (preparePlateLoads), so that the 3D
// view's arrows and COP path, its framing, Info's Loaded share and its per-contact table all read
// one rule. The C++ finds the plate's unloaded level (its baseline: the mean Force_Z over its
// quietest stretch) and the way a load moves Force_Z (an unzeroed plate rests at -56 N or +15 N;
// a load is negative on the plate in lab axes, positive in the plate's z-down axes or as the
// reaction). A plate is loaded where its load is more than the threshold beyond that level for
// MIN_LOADED_S or longer: a shorter spell is an empty plate's noise (the running trial's Left plate
// crosses 20 N for 1-7 samples at 2400 Hz a hundred times), not a load. Its contacts, for the
// table, are the C++'s own, with their defaults (50 ms long, 100 N at the peak).

import { plateContacts } from '../../lib/index.js';

export const LOAD_THRESHOLD_N = 20; // QTM's own COP threshold, and plateContacts' default
export const MIN_LOADED_S = 0.01; // a load lasts at least this long, first loaded sample to last

const loads = new WeakMap(); // plate -> its load (givePlateLoad)

// Nothing is loaded: a plate without a vertical force, or one not measured.
const unmeasured = () => ({ unloaded: NaN, sign: 1, onPlate: 1, threshold: LOAD_THRESHOLD_N, mask: new Uint8Array(0), loaded: () => false, share: 0, contacts: [], error: null });

// Plate `plate` of `capture` (its forcePlates entry): { unloaded (N: the C++'s baseline Force_Z;
// NaN without one), sign (+1 or -1: the way a load moves Force_Z), onPlate (+1 where Force_Z is the
// force on the plate, -1 where it is the reaction on the body: the sign a load has in that case,
// lab Z up or plate z down, against the one found), threshold, loaded(i), mask (a Uint8Array: 1
// where loaded; empty without a level), share (% of samples loaded), contacts (the C++'s figures
// of each contact: web/lib plateContacts), error (the C++'s sentence where it found no contact) }.
// A plate preparePlateLoads has not measured is loaded nowhere.
export function plateLoad(capture, plate) {
  return loads.get(plate) ?? unmeasured();
}

// Keeps plate `plate`'s load from the C++'s answers: `spells` the plate's plateContacts result
// for the loaded rule (its contacts the loaded spells), `contacts` its result with the C++'s
// defaults (the table's), of the same baseline.
export function givePlateLoad(capture, plate, spells, contacts = spells) {
  const n = capture.time.length;
  const unloaded = spells.baseline ? spells.baseline.force[2] : NaN;
  if (!Number.isFinite(unloaded)) {
    loads.set(plate, { ...unmeasured(), error: spells.error ?? null });
    return;
  }
  const mask = new Uint8Array(n);
  let loaded = 0;
  for (const c of spells.contacts) {
    mask.fill(1, c.on, c.off);
    loaded += c.off - c.on;
  }
  // The force on the plate pushes down: -Z in the lab, +z in a plate's axes (z down).
  const onPlateSign = plate.coordinates === 'lab' ? -1 : 1;
  loads.set(plate, {
    unloaded,
    sign: spells.sign,
    onPlate: spells.sign === onPlateSign ? 1 : -1,
    threshold: LOAD_THRESHOLD_N,
    mask,
    loaded: (i) => mask[i] === 1,
    share: n ? (100 * loaded) / n : 0,
    contacts: contacts.contacts,
    error: contacts.error ?? null,
  });
}

// The C++'s stretch runs from its first loaded sample to the first one after it: MIN_LOADED_S
// from first loaded sample to last is one sample more. Half a sample's margin keeps the times'
// rounding off the edge (at 2400 Hz, 25 samples are a load and 24 are not).
function spellOptions(capture) {
  const t = capture.time;
  const step = t.length > 1 ? (t[t.length - 1] - t[0]) / (t.length - 1) : 0;
  return { threshold: LOAD_THRESHOLD_N, minContact: MIN_LOADED_S + step / 2, minFlight: 0, minPeak: 0 };
}

// Resolves when every plate of `captures` has its load (plateLoad), found by the C++: its loaded
// spells and its contacts, each capture's plates in one call each.
export async function preparePlateLoads(captures) {
  for (const capture of captures) {
    if (!capture.forcePlates?.length) continue;
    const spells = await plateContacts(capture, spellOptions(capture));
    const contacts = await plateContacts(capture);
    capture.forcePlates.forEach((plate, k) => givePlateLoad(capture, plate, spells.plates[k], contacts.plates[k]));
  }
}
