// sixdof::analysis::derive() for a capture whose arrays live in JS, as the bindings expose it
// (bindings.cpp). Built from the names and the frame count only; JS copies in just the arrays
// the next SPECs read (web/lib/derive.js: those that read the same arrays together), and they are
// freed after. JsStatistics: statistics() of columns that JS copies in.
#pragma once

#include <emscripten/val.h>

#include <string>
#include <vector>

#include "sixdof/analysis.h"
#include "sixdof/spec.h"
#include "sixdof/capture.h"

namespace sixdof::wasm {

class JsAnalysis {
 public:
  // body_names, marker_names, segment_names: arrays of strings in capture order; frequency: the
  // file's FREQUENCY (NaN where it has none), which the low-pass filter uses. Segments are bodies
  // to a SPEC (analysis::segment_as_body): a SPEC naming one reads the segment's arrays.
  JsAnalysis(emscripten::val body_names, emscripten::val marker_names, emscripten::val segment_names, double frames,
             double frequency);

  // For a SPEC still to come: { error, key }: error the sentence where it names no valid item,
  // sequence or option, else null; SPECs of one key read the same arrays (prepare them together).
  // A valid SPEC is announced to the context, which computes a point's differences once for the
  // velocity, speed and acceleration SPECs of one ITEM[:HZ].
  emscripten::val uses(const std::string& spec);

  // For the SPECs (an array of strings) to run next: { arrays }: for each array the valid ones
  // read (uses() gives the sentence of the others), its path in the JS capture (["bodies", 0, "x"], ["bodies", 1, "angles", "values", 2], ["time"], ...) and a
  // Float64Array/Uint8Array view of a buffer of its length in the heap, for JS to fill with
  // view.set(array) before any other call into the module. Frees the previous SPECs' buffers
  // first, but the time base: filled once, it is kept until release() (and not listed again).
  emscripten::val prepare(emscripten::val specs);

  // derive() of one of the prepared SPECs: { spec, label, warnings, error, columns, values },
  // values being views of the result columns, valid until the next call into the module (JS
  // slices them). error is null on success, else the sentence (columns and values then empty).
  emscripten::val run(const std::string& spec);

  // Frees every buffer, the result and what the context carries.
  void release();

 private:
  Capture capture_;  // names and metadata; arrays only while prepared; bodies, then one per segment
  size_t bodies_;    // the capture's own bodies (the first bodies_ of capture_.bodies)
  size_t frames_;
  void free_items();  // the buffers but the time base's, and the result

  analysis::SpecUses uses_;        // what the prepared SPECs read together
  bool segments_ = false;          // uses_'s segments are still to be made bodies (in run())
  bool time_held_ = false;         // capture_.time is allocated (and filled by JS)
  analysis::DeriveContext context_;  // the time base's grid; a point's differences, once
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
