// The peak of an EMG signal in a maximal voluntary contraction trial (issue 28), the usual MVC
// normalisation: the trial's emg SPEC without its normalisation, derived by the C++ on the MVC
// file's channel of the same name. Its peak (peak=) and the file's name (mvc=) then make the SPEC
// that gives the trial in % MVC, its label naming the file ("% MVC (peak 0.52 in mvc_01_a.tsv)").
import { deriveSeries, openCapture } from '../../lib/index.js';
import { sourceName } from './source.js';

// Resolves to { peak, name (the file's, as mvc= takes it: no ':') } of `spec` (an emg SPEC, not
// normalised) on the file `source`; rejects with the C++'s sentence naming that file where it has
// no such channel, or with one where the signal there is never above 0.
export async function mvcPeak(source, spec) {
  const name = sourceName(source);
  const capture = await openCapture(source);
  const r = await deriveSeries(capture, spec, { fileName: name });
  let peak = -Infinity;
  for (const v of r.values[0]) if (v > peak) peak = v;
  if (!(peak > 0)) throw new Error(`The MVC trial ${name} gives no peak for ${r.label}: its signal is never above 0.`);
  return { peak, name: name.replace(/:/g, '_') };
}
