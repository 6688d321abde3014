// EMG onsets and the Welch spectrum (sixdof/emg.h) of a series whose arrays live in JS
// (web/lib/emg.js): JS fills the views, then onsets() or spectrum() runs on them.
#pragma once

#include <emscripten/val.h>

#include <string>

#include "sixdof/array.h"
#include "sixdof/emg.h"

namespace sixdof::wasm {

class JsEmg {
 public:
  explicit JsEmg(double samples);
  // { values, time: Float64Array; frame: Int32Array }: views to fill before any other call.
  emscripten::val views();
  // analysis::emg_onsets of the values (an envelope) on the time base: { events, threshold,
  // baselineMean, baselineSd, baselineFrom, baselineTo, error }; from/to NaN: the quietest
  // `baseline` s; has_frame false: the frame is the sample number, from 1.
  emscripten::val onsets(const std::string& name, double k, double min_time, double from, double to, double baseline,
                         bool has_frame) const;
  // analysis::welch of values [begin, end) at fs: { frequency, power (views, valid until the next
  // call into the module: JS slices them), meanFrequency, medianFrequency, nperseg, segments,
  // warnings, error }.
  emscripten::val spectrum(double begin, double end, double fs, double nperseg);

 private:
  Array<double> values_, time_;
  Array<int32_t> frame_;
  analysis::Spectrum spectrum_;  // the last spectrum(), which its views show
};

}  // namespace sixdof::wasm
