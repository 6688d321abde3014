// JsPlateEvents (js_events.h): buffers for JS to fill, and analysis::plate_events() on them.
#include "js_events.h"

#include <emscripten/val.h>

#include <limits>

#include "buffers.h"

namespace sixdof::wasm {

using emscripten::val;

JsPlateEvents::JsPlateEvents(const std::string& plate_name, double samples, val marker_names, double frames)
    : name_(plate_name) {
  constexpr size_t kMost = std::numeric_limits<size_t>::max() / sizeof(double);
  const size_t n = count_of(samples, kMost), m = count_of(frames, kMost);
  for (Array<double>* a : {&vertical_, &cop_x_, &cop_y_, &time_}) allocate(a, n);
  allocate(&frame_, n);
  const unsigned count = marker_names.isArray() ? marker_names["length"].as<unsigned>() : 0;
  for (unsigned i = 0; i < count; ++i) {
    const analysis::EventContext side = analysis::foot_marker_side(marker_names[i].as<std::string>());
    if (side == analysis::EventContext::kGeneral) continue;
    Foot f{i, side, {}, {}, {}};
    allocate(&f.x, m);
    allocate(&f.y, m);
    allocate(&f.tracked, m);
    feet_.push_back(std::move(f));
  }
  if (!feet_.empty()) allocate(&marker_time_, m);
}

val JsPlateEvents::views() {
  val out = val::object();
  out.set("vertical", view(vertical_));
  out.set("copX", view(cop_x_));
  out.set("copY", view(cop_y_));
  out.set("time", view(time_));
  out.set("frame", view(frame_));
  out.set("markerTime", feet_.empty() ? val::null() : view(marker_time_));
  val markers = val::array();
  for (unsigned i = 0; i < feet_.size(); ++i) {
    val f = val::object();
    f.set("index", feet_[i].index);
    f.set("x", view(feet_[i].x));
    f.set("y", view(feet_[i].y));
    f.set("tracked", view(feet_[i].tracked));
    markers.set(i, f);
  }
  out.set("markers", markers);
  return out;
}

val JsPlateEvents::run(double threshold, double min_contact, double min_flight, double min_peak) {
  analysis::ContactOptions o;
  o.threshold = threshold;
  o.min_contact = min_contact;
  o.min_flight = min_flight;
  o.min_peak = min_peak;
  analysis::FootMarkers feet;
  feet.time = marker_time_.data();
  feet.frames = marker_time_.size();
  for (const Foot& f : feet_) feet.markers.push_back({f.side, f.x.data(), f.y.data(), f.tracked.data()});
  const analysis::PlateForce plate{name_, vertical_.data(), cop_x_.data(), cop_y_.data(), time_.data(), frame_.data(), time_.size()};
  std::string warning;
  const std::vector<analysis::GaitEvent> events = analysis::plate_events(plate, &feet, o, &warning);
  val list = val::array();
  for (unsigned i = 0; i < events.size(); ++i) {
    const analysis::GaitEvent& e = events[i];
    val v = val::object();
    v.set("name", e.name);
    v.set("context", std::string(analysis::context_name(e.context)));
    v.set("time", e.time);
    v.set("frame", static_cast<double>(e.frame));
    v.set("source", std::string(analysis::source_name(e.source)));
    list.set(i, v);
  }
  val out = val::object();
  out.set("events", list);
  out.set("warning", warning.empty() ? val::null() : val(warning));
  return out;
}

}  // namespace sixdof::wasm
