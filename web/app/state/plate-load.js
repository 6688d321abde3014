// When a force plate is loaded: its vertical force (Force_Z, in the lab's or the plate's axes, as
// the reader says) more than a threshold beyond the plate's unloaded level, in the direction a
// load goes. Exports differ in both: an unzeroed plate rests at -56 N or +15 N, and a load is
// negative (the force on the plate, lab Z up) or positive (plate z down, or the reaction), so
// both are found from the samples as the C++ contact detection finds them (cpp/src/analysis/
// events.cpp resting_level and load_sign). A spell beyond the threshold shorter than
// MIN_LOADED_S is an empty plate's noise (the running trial's Left plate crosses 20 N for 1-7
// samples at 2400 Hz a hundred times), not a load. The 3D view's arrows, its framing and Info's
// Loaded share all ask this, so they agree.

export const LOAD_THRESHOLD_N = 20; // QTM's own COP threshold, and detectEvents' default
export const MIN_LOADED_S = 0.01; // a load lasts at least this long
const SAMPLES_FOR_LEVEL = 200000; // the unloaded level from about this many samples (sorted)

// The median of the samples in the densest window `width` wide of the finite samples of `v`
// (every stride-th): where the plate rests.
function restingLevel(v, width) {
  const stride = Math.max(1, Math.ceil(v.length / SAMPLES_FOR_LEVEL));
  const s = [];
  for (let i = 0; i < v.length; i += stride) if (Number.isFinite(v[i])) s.push(v[i]);
  if (!s.length) return NaN;
  const sorted = Float64Array.from(s).sort();
  let best = 0;
  let count = 0;
  for (let i = 0, j = 0; i < sorted.length; i++) {
    while (j < sorted.length && sorted[j] - sorted[i] <= width) j++;
    if (j - i > count) [best, count] = [i, j - i];
  }
  return sorted[best + Math.floor(count / 2)];
}

// +1 where the samples beyond the threshold lie above `level` more than below it (summed
// distance), -1 where below; `fallback` where none is beyond it.
function loadSign(v, level, threshold, fallback) {
  let above = 0;
  let below = 0;
  for (let i = 0; i < v.length; i++) {
    const d = v[i] - level;
    if (d > threshold) above += d;
    else if (-d > threshold) below -= d;
  }
  if (above === below) return fallback;
  return below > above ? -1 : 1;
}

// 1 where sign * (v - level) > threshold for a spell of at least `minSeconds` on `time`, else 0.
function loadedMask(v, time, level, sign, threshold, minSeconds) {
  const mask = new Uint8Array(v.length);
  for (let i = 0; i < v.length;) {
    if (!(sign * (v[i] - level) > threshold)) {
      i++;
      continue;
    }
    let end = i + 1;
    while (end < v.length && sign * (v[end] - level) > threshold) end++;
    if (time[end - 1] - time[i] >= minSeconds - 1e-9) mask.fill(1, i, end);
    i = end;
  }
  return mask;
}

const cache = new WeakMap(); // plate -> Map(threshold -> load)

// Plate `plate` of `capture` (its forcePlates entry): { unloaded (N, NaN without samples), sign
// (+1 or -1: the way a load moves Force_Z), onPlate (+1 where Force_Z is the force on the plate,
// -1 where it is the reaction on the body: the sign a load has in that case, lab Z up or plate z
// down, against the one found), threshold, loaded(i) (beyond the threshold, for MIN_LOADED_S or
// longer), mask (a Uint8Array: 1 where loaded; empty without a level), share (% of samples
// loaded) }. Without a vertical force column nothing is loaded.
// Found once per plate and threshold.
export function plateLoad(capture, plate, threshold = LOAD_THRESHOLD_N) {
  let byThreshold = cache.get(plate);
  if (!byThreshold) cache.set(plate, (byThreshold = new Map()));
  let load = byThreshold.get(threshold);
  if (load) return load;
  const v = plate.force?.[2] >= 0 ? capture.channels[plate.force[2]]?.values : null;
  // The force on the plate pushes down: -Z in the lab, +z in a plate's axes (z down).
  const onPlateSign = plate.coordinates === 'lab' ? -1 : 1;
  const unloaded = v ? restingLevel(v, threshold) : NaN;
  const sign = Number.isFinite(unloaded) ? loadSign(v, unloaded, threshold, onPlateSign) : onPlateSign;
  const mask = Number.isFinite(unloaded) ? loadedMask(v, capture.time, unloaded, sign, threshold, MIN_LOADED_S) : new Uint8Array(0);
  let n = 0;
  for (let i = 0; i < mask.length; i++) n += mask[i];
  load = { unloaded, sign, onPlate: sign === onPlateSign ? 1 : -1, threshold, mask, loaded: (i) => mask[i] === 1, share: mask.length ? (100 * n) / mask.length : 0 };
  byThreshold.set(threshold, load);
  return load;
}
