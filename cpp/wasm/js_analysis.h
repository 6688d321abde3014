// sixdof::analysis::derive() for a capture whose arrays live in JS, as the bindings expose it
// (bindings.cpp). Built from the names and the frame count only; JS copies in just the arrays
// the next SPECs read (web/lib/derive.js: those that read the same arrays together), and they are
// freed after. JsStatistics: statistics() of columns that JS copies in.
#pragma once

#include <emscripten/val.h>

#include <string>
#include <utility>
#include <vector>

#include "sixdof/analysis.h"
#include "sixdof/spec.h"
#include "sixdof/capture.h"

namespace sixdof::wasm {

// A SPEC's error as JS reads it: { code, message, fields }.
emscripten::val error_of(const std::string& code, const std::string& message,
                         const std::vector<std::pair<std::string, std::string>>& fields);
// A derive's columns on `out` as JS reads them: warnings, columns (names), columnInfo ({ component,
// part, unit } each) and values (views of d's columns, made last: nothing is allocated in the
// wasm heap after them).
void set_columns(emscripten::val& out, const analysis::Derived& d);

class JsAnalysis {
 public:
  // body_names, marker_names, segment_names: arrays of strings in capture order; frequency: the
  // file's FREQUENCY (NaN where it has none), which the low-pass filter uses; file_name: named in
  // sentences ("this file (walk.tsv)"), "" for "this file". Segments are bodies to a SPEC
  // (analysis::segment_as_body): a SPEC naming one reads the segment's arrays.
  JsAnalysis(emscripten::val body_names, emscripten::val marker_names, emscripten::val segment_names, double frames,
             double frequency, const std::string& file_name);

  // The capture's channel names (an array of strings) and force plates (capture.forcePlates: {
  // name, coordinates, corners, force, moment, cop: channel indices }), for the plate SPECs (grf,
  // freemoment), which read the plate's channels.
  void set_plates(emscripten::val channel_names, emscripten::val plates);
  // The capture's channels (an array of strings in capture order), which emg SPECs name: an
  // analog file's. Before parse().
  void set_channels(emscripten::val channel_names);

  // Parses a SPEC, once: { error, index, key, kind, items }. error: { code, message, fields }
  // where it names no valid item, sequence or option, else null; index: the SPEC's number for
  // prepare() and run(); SPECs of one key read the same arrays (prepare them together); items:
  // [{ role, name, type: 'body' | 'segment' | 'marker' | 'plate' |
  // 'channel' }]. A valid SPEC is announced to the
  // context, which computes a point's differences once for the velocity, speed and acceleration
  // SPECs of one ITEM[:HZ].
  emscripten::val parse(const std::string& spec);

  // For the parsed SPECs (an array of parse()'s indices) to run next: { arrays }: for each array
  // they read, its path in the JS capture (["bodies", 0, "x"], ["time"], ...) and a
  // Float64Array/Uint8Array view of a buffer of its length in the heap, for JS to fill with
  // view.set(array) before any other call into the module. Frees the previous SPECs' buffers
  // first, but the time base: filled once, it is kept until release() (and not listed again).
  emscripten::val prepare(emscripten::val indices);

  // derive() of a prepared SPEC (by parse()'s index): { spec, error, kind, label, heading, name,
  // of, subject, sequence, sequenceSource, items, parts, warnings, columns, columnInfo, values },
  // values being views of the result columns, valid until the next call into the module (JS
  // slices them); error as parse()'s (the others then absent).
  emscripten::val run(double index);

  // Frees every buffer, the parsed SPECs, the result and what the context carries.
  void release();

 private:
  Capture capture_;  // names and metadata; arrays only while prepared; bodies, then one per segment
  size_t bodies_;    // the capture's own bodies (the first bodies_ of capture_.bodies)
  size_t frames_;
  std::string file_name_;
  void free_items();  // the buffers but the time base's, and the result
  emscripten::val items(const std::vector<analysis::SpecItem>& list) const;

  std::vector<analysis::ParsedSpec> parsed_;  // every SPEC parse() took, by index
  analysis::SpecUses uses_;        // what the prepared SPECs read together
  bool segments_ = false;          // uses_'s segments are still to be made bodies (in run())
  bool time_held_ = false;         // capture_.time is allocated (and filled by JS)
  analysis::DeriveContext context_;  // the time base's grid; a point's differences, once
  analysis::DeriveResult result_;
};

// The table of SPEC kinds (analysis::spec_kinds) as JS data: [{ name, text, roles: [{ name,
// text, accepts: 'body' | 'point' | 'channel' }], options: [{ name, type, text, defaultText, choices: [{
// value, text }], implicit, keyed }], parts: [{ name, unit, bodiesOnly }], subject }]; a sequence
// option's choices are the 24 sequences.
emscripten::val spec_kinds();
// analysis::format_spec of { kind, items: [names], options: { name: value } }: { spec } or
// { error: { code, message, fields } }.
emscripten::val format_spec(emscripten::val request);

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
