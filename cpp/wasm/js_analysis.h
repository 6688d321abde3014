// sixdof::analysis::derive() for a capture whose arrays live in JS, as the bindings expose it
// (bindings.cpp). Built from the names and the frame count only; each derive copies in just the
// arrays its SPEC reads (web/lib/derive.js) and frees them after. JsStatistics: statistics() of
// columns that JS copies in.
#pragma once

#include <emscripten/val.h>

#include <string>
#include <vector>

#include "sixdof/analysis.h"
#include "sixdof/capture.h"

namespace sixdof::wasm {

class JsAnalysis {
 public:
  // body_names, marker_names, segment_names: arrays of strings in capture order; frequency: the
  // file's FREQUENCY (NaN where it has none), which the low-pass filter uses. Segments are bodies
  // to a SPEC (analysis::segment_as_body): a SPEC naming one reads the segment's arrays.
  JsAnalysis(emscripten::val body_names, emscripten::val marker_names, emscripten::val segment_names, double frames,
             double frequency);

  // For a SPEC: { error: sentence } where it names no valid item, sequence or option; else
  // { error: null, arrays: [{ path, view }] }: for each array the SPEC reads, its path in the JS
  // capture (["bodies", 0, "x"], ["bodies", 1, "angles", "values", 2], ["time"], ...) and a
  // Float64Array/Uint8Array view of a buffer of its length in the heap, for JS to fill with
  // view.set(array) before any other call into the module. Frees the previous buffers first.
  emscripten::val prepare(const std::string& spec);

  // derive() on the prepared buffers: { spec, label, warnings, error, columns, values }, values
  // being views of the result columns, valid until the next call into the module (JS slices
  // them). error is null on success, else the sentence (columns and values then empty).
  emscripten::val run(const std::string& spec);

  // Frees the buffers and the result.
  void release();

 private:
  Capture capture_;  // names and metadata; arrays only while prepared; bodies, then one per segment
  size_t bodies_;    // the capture's own bodies (the first bodies_ of capture_.bodies)
  size_t frames_;
  analysis::SpecUses uses_;
  analysis::DeriveResult result_;
};

// analysis::statistics() of `columns` series of `frames` values on one time base, for JS to fill.
class JsStatistics {
 public:
  // Allocates the buffers (not zeroed); with_time false: times of min and max are NaN and the
  // longest gap in seconds 0.
  JsStatistics(double frames, double columns, bool with_time);

  // { time: Float64Array (null without time or frames), values: [Float64Array per column] }:
  // views of the buffers, for JS to fill before any other call into the module.
  emscripten::val views();

  // One object per column over frames [begin, end) of the buffers (clamped): { count, min, max,
  // range, mean, sd, rms, timeOfMin, timeOfMax, trackedShare, longestGap, longestGapSeconds }.
  emscripten::val run(double begin, double end) const;

 private:
  std::vector<Array<double>> values_;
  Array<double> time_;
};

}  // namespace sixdof::wasm
