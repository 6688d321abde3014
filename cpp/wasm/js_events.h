// analysis::plate_events() for a plate whose arrays live in JS (web/lib/events.js): the plate's
// vertical force, centre of pressure and time base, and the foot markers of the 3D capture given
// with it, which C++ picks by name. JS fills the views, then run() finds the contacts.
#pragma once

#include <emscripten/val.h>

#include <string>
#include <vector>

#include "sixdof/array.h"
#include "sixdof/events.h"

namespace sixdof::wasm {

// The ForcePlate fields the COP's frame is made of (name, coordinates, corners), from the JS
// object the reader gave (js_plates.cpp reads them too).
ForcePlate plate_of(const emscripten::val& plate);

class JsPlateEvents {
 public:
  // plate: the capture's ForcePlate as JS holds it ({ name, corners: [[x, y, z] x4], coordinates:
  // 'local' | 'lab' | 'unknown' }); samples: the plate's; marker_names: every marker of the 3D
  // capture (an array of strings, may be empty), frames its frame count.
  JsPlateEvents(emscripten::val plate, double samples, emscripten::val marker_names, double frames);

  // { vertical, copX, copY, time: Float64Array; frame: Int32Array; markerTime: Float64Array
  // (null without foot markers); markers: [{ index, x, y: Float64Array, tracked: Uint8Array }] }
  // for the foot markers (index: into the 3D capture's markers): views to fill before any other
  // call into the module.
  emscripten::val views();

  // { events: [{ name, context, time, frame, source }], warning: string | null }.
  emscripten::val run(double threshold, double min_contact, double min_flight, double min_peak);

 private:
  std::string name_;
  analysis::CopFrame cop_frame_;
  Array<double> vertical_, cop_x_, cop_y_, time_, marker_time_;
  Array<int32_t> frame_;
  struct Foot {
    unsigned index;
    analysis::EventContext side;
    Array<double> x, y;
    Array<uint8_t> tracked;
  };
  std::vector<Foot> feet_;
};

// analysis::marker_events() on markers whose arrays live in JS (web/lib/events.js): C++ picks the
// heel, toe and pelvis markers by name (given, else guessed), JS fills the views of those, then
// run() finds the contacts.
class JsMarkerEvents {
 public:
  // marker_names: every marker of the 3D capture (an array of strings); given: { leftHeel,
  // rightHeel, leftToe, rightToe: string, pelvis: string[] } (any may be absent: guessed);
  // frames: the capture's frame count.
  JsMarkerEvents(emscripten::val marker_names, emscripten::val given, double frames);

  // { error: string | null (a given marker not in the file: nothing to fill), time: Float64Array,
  // frame: Int32Array, markers: [{ index, x, y, z: Float64Array, tracked: Uint8Array }] } (index:
  // into the capture's markers): views to fill before any other call into the module.
  emscripten::val views();

  // { events: [{ name, context, time, frame, source }], warnings: string[], error: string | null,
  // progression: { x, y, name, treadmill } | null }.
  emscripten::val run(double min_contact, double min_flight);

 private:
  analysis::GaitMarkerPick pick_;
  Array<double> time_;
  Array<int32_t> frame_;
  struct Path {
    int index;
    Array<double> x, y, z;
    Array<uint8_t> tracked;
  };
  std::vector<Path> paths_;  // each marker the pick uses, once
  analysis::MarkerPath path(int index) const;
};

// analysis::crossing_events() on a series JS fills: { values, time: Float64Array, frame:
// Int32Array } views, then run() gives { events: [...], error: string | null }.
class JsCrossings {
 public:
  explicit JsCrossings(double samples);
  emscripten::val views();
  // has_frame false: the frame is the sample number, from 1.
  emscripten::val run(double value, bool rising, bool falling, double min_contact, double min_flight,
                      const std::string& rising_name, const std::string& falling_name, bool has_frame);

 private:
  Array<double> values_, time_;
  Array<int32_t> frame_;
};

// [{ name, context, role, time, frame, source }]: the one shape every detector's events cross in
// (js_events.cpp, js_emg.cpp).
emscripten::val events_val(const std::vector<analysis::GaitEvent>& events);

// { role: 'contact' | 'off' | 'other', context: 'Left' | 'Right' | 'General' }: what an event's
// name says (analysis::event_meaning), for a name the user types.
emscripten::val event_meaning(const std::string& name);

// analysis::find_cycles of events [{ name, context, time }] (JS objects): { cycles: [{ start, end,
// middle (null where none), context }], error: string | null }.
emscripten::val find_cycles(emscripten::val events, const std::string& by, const std::string& middle);

// Series on one time base over cycles at `points` points (analysis::normalise_cycle), and their
// mean and SD at each point (analysis::ensemble), for JS to fill.
class JsCycles {
 public:
  JsCycles(double samples, double cycles, double series);
  // { values: [Float64Array per series], time: Float64Array (their time base), starts, ends:
  // Float64Array (s, a cycle each) }: views to fill before any other call into the module.
  emscripten::val views();
  // Per series { curves: Float64Array (cycles x points, cycle by cycle), mean, sd: Float64Array
  // (points), count: Uint32Array (size_t is 32 bits in wasm32), min, max, minAt, maxAt:
  // Float64Array (cycles: analysis::cycle_extremes of the series' own samples, at in % of the
  // cycle) }: views, valid until the next
  // call into the module (JS slices them).
  emscripten::val run(double points);

 private:
  std::vector<Array<double>> values_;
  Array<double> time_, starts_, ends_;
  struct Out {
    Array<double> curves, mean, sd, min, max, min_at, max_at;
    Array<size_t> count;
  };
  std::vector<Out> out_;
};

}  // namespace sixdof::wasm
