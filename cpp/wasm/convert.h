// Conversions from the capture model to JS values for the bindings (bindings.cpp), and the one
// table of the order in which a capture's arrays cross to JS (for_each_array), with each skeleton
// segment's XYZ angles (analysis::segment_angles) crossing among them.
#pragma once

#include <emscripten/val.h>

#include <array>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "sixdof/capture.h"
#include "sixdof/errors.h"

namespace sixdof::wasm {

// A path segment: a key or an index.
struct Key {
  const char* name = nullptr;
  size_t index = 0;
  Key(const char* n) : name(n) {}  // NOLINT: keys and indices read alike in the table
  Key(size_t i) : index(i) {}      // NOLINT
  emscripten::val to_js() const { return name ? emscripten::val(std::string(name)) : emscripten::val(static_cast<double>(index)); }
};

// Each segment's angles in XYZ (degrees; R = Rx Ry Rz, QTM's roll, pitch, yaw), one per
// c.segments, as analysis::segment_angles computes them: segments[i].angles.values in JS.
using SegmentAngles = std::vector<std::array<Array<double>, 3>>;
SegmentAngles segment_angles(const Capture& c);
constexpr const char* kSegmentSequence = "XYZ";

// The one table: every array of a capture in the order it crosses to JS, with its path in the
// skeleton. f(path, array) for each. angles: segment_angles(c), or empty for a capture whose
// segments' angles do not cross (the analysis' inputs, js_analysis.cpp).
template <class F>
void for_each_array(const Capture& c, const SegmentAngles& angles, F&& f) {
  f({"frame"}, c.frame);
  f({"time"}, c.time);
  for (size_t i = 0; i < c.bodies.size(); ++i) {
    const Body& b = c.bodies[i];
    f({"bodies", i, "x"}, b.x);
    f({"bodies", i, "y"}, b.y);
    f({"bodies", i, "z"}, b.z);
    f({"bodies", i, "residual"}, b.residual);
    for (size_t k = 0; k < 3; ++k) f({"bodies", i, "angles", "values", k}, b.angles[k]);
    f({"bodies", i, "rotation"}, b.rotation);
    f({"bodies", i, "tracked"}, b.tracked);
  }
  for (size_t i = 0; i < c.markers.size(); ++i) {
    const Marker& m = c.markers[i];
    f({"markers", i, "x"}, m.x);
    f({"markers", i, "y"}, m.y);
    f({"markers", i, "z"}, m.z);
    f({"markers", i, "tracked"}, m.tracked);
    if (m.has_type) f({"markers", i, "type"}, m.type);
  }
  for (size_t i = 0; i < c.segments.size(); ++i) {
    const Segment& s = c.segments[i];
    f({"segments", i, "x"}, s.x);
    f({"segments", i, "y"}, s.y);
    f({"segments", i, "z"}, s.z);
    f({"segments", i, "quaternion"}, s.quaternion);
    f({"segments", i, "tracked"}, s.tracked);
    if (i < angles.size()) {
      for (size_t k = 0; k < 3; ++k) f({"segments", i, "angles", "values", k}, angles[i][k]);
    }
  }
  for (size_t i = 0; i < c.channels.size(); ++i) f({"channels", i, "values"}, c.channels[i].values);
}

// The capture's own arrays only (no segment angles).
template <class F>
void for_each_array(const Capture& c, F&& f) {
  for_each_array(c, SegmentAngles(), std::forward<F>(f));
}

// A path as JS reads it: ["bodies", 0, "x"].
emscripten::val path_to_js(std::initializer_list<Key> path);

// The capture without its arrays: each array is `undefined` (a marker's type is null where it
// has none), to be filled from array_views in the order of array_paths. A segment's angles are
// { sequence: "XYZ", values: [3 arrays] }.
emscripten::val skeleton(const Capture& c);

// Views of every array of c in the heap, in for_each_array's order: valid until the next call
// into the module (a memory growth detaches them).
emscripten::val array_views(const Capture& c, const SegmentAngles& angles);

// Where each array of array_views goes in the skeleton: a path of keys and indices, such as
// ["bodies", 0, "angles", "values", 2]. JS reads this instead of writing the order again.
emscripten::val array_paths(const Capture& c, const SegmentAngles& angles);

// null, or { code, line, column, offset, message }.
emscripten::val error(const Error& e);

}  // namespace sixdof::wasm
