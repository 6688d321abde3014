// The sample of a time series nearest a time, in its two forms: clamped to the ends (a file's
// sample at any time of a measurement; a video frame's), or none outside the samples by more
// than half a sample (a compared trial, which may end before or start after the open one).
// times: seconds, ascending. A tie goes to the earlier sample; of equal times, the first.

// The index of the sample nearest t, clamped to the first and last; -1 for no samples or a t
// that is not a number.
export function nearestSample(times, t) {
  const n = times.length;
  if (!n || Number.isNaN(t)) return -1;
  let lo = 0;
  let hi = n - 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (times[mid] < t) lo = mid + 1;
    else hi = mid;
  }
  return lo > 0 && t - times[lo - 1] <= times[lo] - t ? lo - 1 : lo;
}

// As nearestSample, but -1 when t lies before the first or after the last sample by more than
// half the mean sample interval (or is not finite).
export function sampleWithin(times, t) {
  const n = times.length;
  if (!n || !Number.isFinite(t)) return -1;
  const half = n > 1 ? (times[n - 1] - times[0]) / (n - 1) / 2 : 0;
  return t < times[0] - half || t > times[n - 1] + half ? -1 : nearestSample(times, t);
}
