// Force-plate analysis (cpp/include/sixdof/plates.h) for captures the JS holds: every force
// plate's columns copied into this thread's wasm module, then each plate's baseline, contacts
// and per-contact figures, its free moment, and the resultant of all the plates, as
// `sixdof contacts` gives them.
import { withModule } from './derive.js';

const DEFAULTS = { threshold: 20, minContact: 0.05, minFlight: 0.05, minPeak: 100 };
// The numbers of a contact as the binding lays them out (cpp/wasm/js_plates.h).
const FIGURES = ['on', 'off', 'start', 'end', 'duration', 'peak', 'peakBW', 'timeToPeak', 'impulse', 'firstPeak', 'firstPeakTime',
  'loadingRate', 'loadingRateMax', 'loadingRateBW', 'loadingRateMaxBW'];

function contactsOf(flat) {
  const out = [];
  for (let k = 0; k < flat.length; k += FIGURES.length) {
    const c = {};
    FIGURES.forEach((name, j) => (c[name] = flat[k + j]));
    out.push(c);
  }
  return out;
}
const G = 9.80665;

// NaN for a number not given, for the binding's options.
const given = (v) => (typeof v === 'number' && Number.isFinite(v) ? v : NaN);

function check(options) {
  const pairs = [['baseline', options.baseline], ['standing', options.standing]];
  for (const [name, r] of pairs) {
    if (r !== undefined && r !== null && !(Array.isArray(r) && r.length === 2 && r[0] < r[1])) {
      throw new TypeError(`plateContacts() takes ${name}: [from, to] in seconds with from < to.`);
    }
  }
  if (options.mass !== undefined && options.standing) {
    throw new TypeError('plateContacts() takes a mass or a standing range, not both.');
  }
  if (options.mass !== undefined && !(options.mass > 0)) throw new TypeError('plateContacts() takes a mass in kg above 0.');
}

// Resolves to { weight, plates: [{ file, name, baseline, sign, highest, contacts, warnings,
// error, freeMoment: { origin, residual, warnings, error, values } }], resultant: { error,
// force: [fx, fy, fz], cop: [x, y] } }: see index.d.ts.
export async function plateContacts(captures, options = {}) {
  const o = { ...DEFAULTS, ...options };
  check(o);
  const list = Array.isArray(captures) ? captures : [captures];
  const plates = [];
  list.forEach((capture, file) => {
    for (const plate of capture.forcePlates ?? []) plates.push({ capture, plate, file });
  });
  return withModule((module) => {
    const job = new module._PlateContacts(plates.map((p) => p.plate), plates.map((p) => p.capture.time.length));
    try {
      // The views are valid until the next call into the module: fill them all first.
      const views = job._views();
      plates.forEach(({ capture, plate }, i) => {
        const v = views[i];
        v.time.set(capture.time);
        for (const group of ['force', 'moment', 'cop']) {
          v[group].forEach((view, k) => {
            const values = view && capture.channels[plate[group][k]]?.values;
            if (view) (values && values.length === view.length ? view.set(values) : view.fill(NaN));
          });
        }
      });
      const r = job._run({
        threshold: o.threshold,
        minContact: o.minContact,
        minFlight: o.minFlight,
        minPeak: o.minPeak,
        baselineFrom: given(o.baseline?.[0]),
        baselineTo: given(o.baseline?.[1]),
        weight: o.mass > 0 ? o.mass * G : NaN,
        standingFrom: given(o.standing?.[0]),
        standingTo: given(o.standing?.[1]),
      });
      // The series are views into the job: copied before anything else calls into the module.
      const tz = r.series.freeMoment.map((v) => (v ? v.slice() : null));
      const figures = r.series.contacts.map((v) => v.slice());
      const res = r.series.resultant ? r.series.resultant.map((v) => v.slice()) : null;
      return {
        weight: Number.isFinite(r.weight) ? r.weight : null,
        weightError: r.weightError,
        plates: r.plates.map((p, i) => ({ file: plates[i].file, ...p, contacts: contactsOf(figures[i]), freeMoment: { ...p.freeMoment, values: tz[i] } })),
        resultant: { error: r.resultantError, force: res ? res.slice(0, 3) : null, cop: res ? res.slice(3) : null },
      };
    } finally {
      job.delete();
    }
  });
}
