// JsMarkerSegments (js_segments.h): the named markers copied in by JS, the segments built by C++.
#include "js_segments.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "buffers.h"
#include "js_analysis.h"

namespace sixdof::wasm {

using emscripten::val;

JsMarkerSegments::JsMarkerSegments(val definitions, val marker_names, double frames) {
  const size_t n = count_of(frames, std::numeric_limits<size_t>::max() / sizeof(double) / 9);
  std::vector<std::string> names;
  const unsigned count = marker_names.isArray() ? marker_names["length"].as<unsigned>() : 0;
  for (unsigned i = 0; i < count; ++i) names.push_back(marker_names[i].as<std::string>());
  const unsigned defs = definitions.isArray() ? definitions["length"].as<unsigned>() : 0;
  for (unsigned i = 0; i < defs; ++i) {
    analysis::SegmentDef d;
    const std::string text = definitions[i].isString() ? definitions[i].as<std::string>() : "";
    if (std::string e = analysis::parse_segment_def(text, &d); !e.empty()) {
      errors_.push_back(e);
      continue;
    }
    defs_.push_back(std::move(d));
  }
  // Each marker a definition names, once, in the capture's order: the capture marker_segment reads.
  std::vector<bool> used(names.size(), false);
  const auto use = [&](const std::string& m) {
    const auto it = std::find(names.begin(), names.end(), m);
    if (it != names.end()) used[static_cast<size_t>(it - names.begin())] = true;
  };
  for (const analysis::SegmentDef& d : defs_) {
    for (const std::string& m : d.cluster) use(m);
    for (const analysis::SegmentPoint* p : {&d.origin, &d.primary.from, &d.primary.to, &d.secondary.from, &d.secondary.to}) {
      for (const std::string& m : p->markers) use(m);
    }
  }
  allocate(&capture_.frame, n);
  for (size_t i = 0; i < n; ++i) capture_.frame[i] = static_cast<int32_t>(i + 1);
  for (unsigned i = 0; i < names.size(); ++i) {
    if (!used[i]) continue;
    Marker m;
    m.name = names[i];
    allocate(&m.x, n);
    allocate(&m.y, n);
    allocate(&m.z, n);
    allocate(&m.tracked, n);
    capture_.markers.push_back(std::move(m));
    indices_.push_back(i);
  }
}

namespace {

// { markers: [{ index, x, y, z, tracked }] }: views of c.markers[k] for each k of `which`, each
// named by its index in the caller's list (`index_of(k)`).
template <typename IndexOf>
val marker_views(const Capture& c, const std::vector<unsigned>& which, IndexOf index_of) {
  val markers = val::array();
  for (unsigned i = 0; i < which.size(); ++i) {
    const Marker& m = c.markers[which[i]];
    val v = val::object();
    v.set("index", index_of(which[i]));
    v.set("x", view(m.x));
    v.set("y", view(m.y));
    v.set("z", view(m.z));
    v.set("tracked", view(m.tracked));
    markers.set(i, v);
  }
  val out = val::object();
  out.set("markers", markers);
  return out;
}

}  // namespace

val JsMarkerSegments::views() {
  std::vector<unsigned> all(capture_.markers.size());
  for (unsigned i = 0; i < all.size(); ++i) all[i] = i;
  return marker_views(capture_, all, [&](unsigned k) { return indices_[k]; });
}

val JsMarkerSegments::run() {
  built_.clear();
  built_.reserve(defs_.size());
  capture_.bodies.clear();
  // Everything is built first, then viewed: an allocation may grow the heap, which detaches every
  // view made before it.
  std::vector<std::string> errors = errors_, warnings;
  std::vector<std::pair<const analysis::SegmentDef*, size_t>> points;  // into capture_.markers
  std::vector<const analysis::SegmentDef*> segments;                   // in built_'s order
  capture_.markers.reserve(capture_.markers.size() + defs_.size());
  for (const analysis::SegmentDef& d : defs_) {
    if (d.is_point()) {  // a virtual marker, for the definitions after it
      std::string error;
      Marker m = analysis::segment_point(capture_, d, &error);
      if (!error.empty()) {
        errors.push_back(error);
        continue;
      }
      capture_.markers.push_back(std::move(m));
      points.emplace_back(&d, capture_.markers.size() - 1);
      continue;
    }
    analysis::MarkerSegment m = analysis::marker_segment(capture_, d);
    if (!m.error.empty()) {
      errors.push_back(m.error);
      continue;
    }
    if (m.collinear) warnings.push_back(analysis::collinear_sentence(d, m));
    capture_.bodies.push_back(std::move(m.body));  // for the points after it; viewed from there
    built_.push_back(std::move(m));
    segments.push_back(&d);
  }
  val bodies = val::array(), out_points = val::array(), out_errors = val::array(), out_warnings = val::array();
  for (unsigned i = 0; i < errors.size(); ++i) out_errors.set(i, errors[i]);
  for (unsigned i = 0; i < warnings.size(); ++i) out_warnings.set(i, warnings[i]);
  for (unsigned i = 0; i < points.size(); ++i) {
    const Marker& p = capture_.markers[points[i].second];
    val v = val::object();
    v.set("name", p.name);
    v.set("definition", analysis::format_segment_def(*points[i].first));
    v.set("x", view(p.x));
    v.set("y", view(p.y));
    v.set("z", view(p.z));
    v.set("tracked", view(p.tracked));
    out_points.set(i, v);
  }
  for (unsigned i = 0; i < built_.size(); ++i) {
    const Body& b = capture_.bodies[i];
    val v = val::object();
    v.set("name", b.name);
    v.set("definition", analysis::format_segment_def(*segments[i]));
    v.set("x", view(b.x));
    v.set("y", view(b.y));
    v.set("z", view(b.z));
    v.set("rotation", view(b.rotation));
    v.set("tracked", view(b.tracked));
    if (!b.residual.empty()) v.set("residual", view(b.residual));  // a cluster's fit
    // The bone's ends in the segment's frame (null with no axes): the viewer draws them as data.
    const auto& f = built_[i].bone_from;
    const auto& t = built_[i].bone_to;
    if (std::isfinite(f[0] + f[1] + f[2] + t[0] + t[1] + t[2])) {
      val bone = val::object(), from = val::array(), to = val::array();
      for (unsigned k = 0; k < 3; ++k) from.set(k, f[k]), to.set(k, t[k]);
      bone.set("from", from);
      bone.set("to", to);
      v.set("bone", bone);
    } else {
      v.set("bone", val::null());
    }
    bodies.set(i, v);
  }
  val out = val::object();
  out.set("bodies", bodies);
  out.set("points", out_points);
  out.set("errors", out_errors);
  out.set("warnings", out_warnings);
  return out;
}

val JsMarkerSegments::derive(std::string spec, double frequency) {
  const size_t n = capture_.frame_count();
  capture_.metadata.frequency = frequency;
  if (capture_.time.size() != n) {  // a low-pass's rate, where the SPEC reads the time
    allocate(&capture_.time, n);
    for (size_t i = 0; i < n; ++i) capture_.time[i] = frequency > 0 ? static_cast<double>(i) / frequency : static_cast<double>(i);
  }
  derived_ = analysis::derive(capture_, spec);
  val out = val::object();
  out.set("spec", spec);
  if (!derived_) {
    out.set("error", error_of(derived_.code, derived_.error, derived_.fields));
    return out;
  }
  const analysis::Derived& d = derived_.derived;
  out.set("error", val::null());
  out.set("name", d.name);
  out.set("heading", d.heading);
  out.set("context", d.context);
  set_columns(out, d);
  return out;
}

JsLowerBody::JsLowerBody(val marker_names, double frames) {
  const size_t n = count_of(frames, std::numeric_limits<size_t>::max() / sizeof(double));
  const unsigned count = marker_names.isArray() ? marker_names["length"].as<unsigned>() : 0;
  for (unsigned i = 0; i < count; ++i) {
    Marker m;
    m.name = marker_names[i].as<std::string>();
    capture_.markers.push_back(std::move(m));
  }
  allocate(&capture_.frame, n);
  // Only the markers whose arrays the template reads (the pelvis's, for its size) are filled.
  for (const std::string& name : analysis::lower_body_reads(capture_)) {
    for (unsigned i = 0; i < capture_.markers.size(); ++i) {
      Marker& m = capture_.markers[i];
      if (m.name != name || !m.x.empty()) continue;
      allocate(&m.x, n);
      allocate(&m.y, n);
      allocate(&m.z, n);
      allocate(&m.tracked, n);
      read_.push_back(i);
    }
  }
}

val JsLowerBody::views() {
  return marker_views(capture_, read_, [](unsigned k) { return k; });
}

val JsLowerBody::run(std::string hip) {
  const analysis::LowerBody t =
      analysis::lower_body_template(capture_, hip == "bell" ? analysis::HipCentre::kBell1990 : analysis::HipCentre::kHarrington2007);
  val defs = val::array(), missing = val::array();
  for (unsigned i = 0; i < t.definitions.size(); ++i) defs.set(i, t.definitions[i]);
  for (unsigned i = 0; i < t.missing.size(); ++i) missing.set(i, t.missing[i]);
  val out = val::object();
  out.set("definitions", defs);
  out.set("missing", missing);
  out.set("pelvisWidth", t.pelvis_width);
  out.set("pelvisDepth", t.pelvis_depth);
  out.set("hipMethod", t.hip_method);
  return out;
}

}  // namespace sixdof::wasm
