// EMG beside its envelope (the emg SPEC of deriveSeries): onsets and offsets where an envelope
// rises above its baseline, and the Welch power spectrum of a channel over a range, computed by
// the C++ (cpp/include/sixdof/emg.h) in the wasm module of this thread, which gets a copy of the
// series.
import { withModule } from './derive.js';

const ONSET_DEFAULTS = { k: 3, minTime: 0.025, baseline: 0.5 };

// Resolves to { events, threshold, baselineMean, baselineSd, baselineFrom, baselineTo, error }:
// where `envelope` (a Float64Array on `time`, s; an emg SPEC's column) rises above the baseline's
// mean + k SD (`k` 3, the SD of the sample) for at least `minTime` s (0.025): an event
// '<name> onset' at the first sample above and '<name> offset' at the first back at or below
// ({ name, context, role, time, frame, source: 'detected' }; frame `frame`'s, else the sample
// number from 1). The baseline: [from, to] s where both are given, else the quietest `baseline`
// s (0.5) of the envelope. error says why there is none.
export async function emgOnsets(envelope, time, given = {}) {
  const o = { ...ONSET_DEFAULTS, ...given };
  const frame = o.frame ?? null;
  if (!(time instanceof Float64Array) || !(envelope instanceof Float64Array) || envelope.length !== time.length ||
      (frame && frame.length !== time.length)) {
    throw new TypeError('emgOnsets() takes a Float64Array envelope and its Float64Array time base, of one length.');
  }
  const range = Number.isFinite(o.from) && Number.isFinite(o.to);
  return withModule((module) => {
    const job = new module._Emg(time.length);
    try {
      const v = job._views();
      v.values.set(envelope);
      v.time.set(time);
      if (frame) v.frame.set(frame);
      return job._onsets(String(o.name ?? 'EMG'), Number(o.k), Number(o.minTime), range ? o.from : NaN, range ? o.to : NaN,
        Number(o.baseline), !!frame);
    } finally {
      job.delete();
    }
  });
}

// Resolves to { frequency, power (Float64Arrays: Hz, the unit squared per Hz), meanFrequency,
// medianFrequency, nperseg, segments, warnings, error }: scipy.signal.welch(values[begin:end],
// rate) with SciPy's defaults (Hann window, `nperseg` 256 or the range's length if shorter, half
// overlap, each segment's mean taken off, one-sided density, the segments' mean); the mean
// frequency sum(f P) / sum(P), the median the first f where the running sum of P reaches half.
// error (with empty arrays) for fewer than 2 samples or a gap (NaN) in the range.
export async function welchSpectrum(values, { rate, begin = 0, end, nperseg = 0 } = {}) {
  if (!(values instanceof Float64Array)) throw new TypeError('welchSpectrum() takes a Float64Array series.');
  if (!(rate > 0)) throw new TypeError('welchSpectrum() needs the series\' sampling rate: { rate } in Hz.');
  const stop = Math.max(0, Math.min(values.length, Math.floor(end ?? values.length) || 0));
  const start = Math.max(0, Math.min(stop, Math.floor(begin) || 0));
  return withModule((module) => {
    const job = new module._Emg(stop - start);
    try {
      job._views().values.set(values.subarray(start, stop));
      const r = job._spectrum(0, stop - start, rate, Math.max(0, Math.floor(nperseg) || 0));
      // The views are valid until the next call into the module: sliced now.
      return { ...r, frequency: r.frequency.slice(), power: r.power.slice() };
    } finally {
      job.delete();
    }
  });
}
