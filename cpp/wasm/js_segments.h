// analysis::marker_segment() for markers whose arrays live in JS (web/lib/segments.js): the
// definitions are parsed here, the markers they name are found among the capture's names, JS
// fills views of those markers, and run() builds each segment as a body.
#pragma once

#include <emscripten/val.h>

#include <string>
#include <vector>

#include "sixdof/capture.h"
#include "sixdof/marker_segments.h"
#include "sixdof/spec.h"

namespace sixdof::wasm {

class JsMarkerSegments {
 public:
  // definitions: an array of NAME=ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO strings; marker_names: every
  // marker of the capture, in order; frames: its frame count.
  JsMarkerSegments(emscripten::val definitions, emscripten::val marker_names, double frames);

  // { markers: [{ index, x, y, z: Float64Array, tracked: Uint8Array }] }: views of the markers
  // the definitions name (index: into the capture's markers), to fill before any other call.
  emscripten::val views();

  // { bodies: [{ name, x, y, z, rotation (9 per frame, column-major), tracked, definition,
  // residual (a cluster's RMS fit, mm; absent for the others), bone ({ from, to }: the first
  // axis' ends, mm in the segment's frame; null with no axes) }],
  // points: [{ name, x, y, z, tracked, definition }] (NAME=SEGMENT@X,Y,Z: virtual markers),
  // errors: [sentence per definition that gave nothing], warnings: [sentence] }, each definition
  // in order. The arrays are views into this object: copy them before it is deleted.
  emscripten::val run();

  // After run(): the SPEC on the segments built and the markers (analysis::derive), without
  // copying the bodies out to JS and back (the fused job: segmentsFromMarkers' `derive`), on a
  // time base of `frequency` Hz. { spec, error (null or { code, message }), name, heading,
  // context, warnings, columns, columnInfo: [{ component, part, unit }], values: views }; it
  // allocates: the views run() gave, and the last derive()'s, are invalid after it.
  emscripten::val derive(std::string spec, double frequency);

 private:
  std::vector<analysis::SegmentDef> defs_;
  std::vector<std::string> errors_;  // a definition that does not read, or names no such marker
  std::vector<unsigned> indices_;    // of capture.markers_ in the capture's list
  Capture capture_;                  // the named markers only, on `frames` frames
  std::vector<analysis::MarkerSegment> built_;  // what each segment built says; its body moved to capture_.bodies
  analysis::DeriveResult derived_;              // the last derive()'s, which its views show
};

// analysis::lower_body_template() on the capture's marker names, with the arrays of the markers
// it reads (lower_body_reads: the pelvis's) filled by JS.
class JsLowerBody {
 public:
  JsLowerBody(emscripten::val marker_names, double frames);
  // { markers: [{ index, x, y, z, tracked }] }: views to fill before any other call.
  emscripten::val views();
  // { definitions: [text], missing: [sentence], pelvisWidth, pelvisDepth (mm), hipMethod (the
  // regression named, or "the file's own") }; hip: "harrington" (2007) or "bell" (1990).
  emscripten::val run(std::string hip);

 private:
  Capture capture_;
  std::vector<unsigned> read_;
};

}  // namespace sixdof::wasm
