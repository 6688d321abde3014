// JsPlateEvents, JsMarkerEvents, JsCrossings (js_events.h): buffers for JS to fill, and
// analysis::plate_events(), marker_events() and crossing_events() on them.
#include "js_events.h"

#include <emscripten/val.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "buffers.h"

namespace sixdof::wasm {

using emscripten::val;

ForcePlate plate_of(const val& p) {
  ForcePlate plate;
  if (p["name"].isString()) plate.name = p["name"].as<std::string>();
  const std::string coordinates = p["coordinates"].isString() ? p["coordinates"].as<std::string>() : "";
  plate.coordinates = coordinates == "lab" ? PlateCoordinates::kLab : coordinates == "local" ? PlateCoordinates::kLocal : PlateCoordinates::kUnknown;
  const val corners = p["corners"];
  for (unsigned i = 0; i < 4 && corners.isArray() && i < corners["length"].as<unsigned>(); ++i) {
    for (unsigned k = 0; k < 3; ++k) {
      const val v = corners[i][k];
      plate.corners[i][k] = v.isNumber() ? v.as<double>() : std::nan("");
    }
  }
  return plate;
}


// [{ name, context, role, time, frame, source }]: the one shape every detector's events cross in.
val events_val(const std::vector<analysis::GaitEvent>& events) {
  val list = val::array();
  for (unsigned i = 0; i < events.size(); ++i) {
    const analysis::GaitEvent& e = events[i];
    val v = val::object();
    v.set("name", e.name);
    v.set("context", std::string(analysis::context_name(e.context)));
    v.set("role", std::string(analysis::role_name(analysis::event_meaning(e.name).role)));
    v.set("time", e.time);
    v.set("frame", static_cast<double>(e.frame));
    v.set("source", std::string(analysis::source_name(e.source)));
    list.set(i, v);
  }
  return list;
}

JsPlateEvents::JsPlateEvents(val plate_object, double samples, val marker_names, double frames) {
  const ForcePlate plate = plate_of(plate_object);
  name_ = plate.name;
  cop_frame_ = analysis::cop_frame(plate);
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
  const analysis::PlateForce plate{name_, cop_frame_, vertical_.data(), cop_x_.data(), cop_y_.data(), time_.data(), frame_.data(), time_.size()};
  std::string warning;
  val out = val::object();
  out.set("events", events_val(analysis::plate_events(plate, &feet, o, &warning)));
  out.set("warning", warning.empty() ? val::null() : val(warning));
  return out;
}

namespace {

std::string string_of(const val& v) { return v.isString() ? v.as<std::string>() : std::string(); }

analysis::GaitMarkerNames names_of(const val& given) {
  analysis::GaitMarkerNames names;
  if (given.isUndefined() || given.isNull()) return names;
  names.heel[0] = string_of(given["leftHeel"]);
  names.heel[1] = string_of(given["rightHeel"]);
  names.toe[0] = string_of(given["leftToe"]);
  names.toe[1] = string_of(given["rightToe"]);
  const val pelvis = given["pelvis"];
  const unsigned n = pelvis.isArray() ? pelvis["length"].as<unsigned>() : 0;
  for (unsigned i = 0; i < n; ++i) names.pelvis.push_back(string_of(pelvis[i]));
  return names;
}

}  // namespace

JsMarkerEvents::JsMarkerEvents(val marker_names, val given, double frames) {
  constexpr size_t kMost = std::numeric_limits<size_t>::max() / sizeof(double);
  const size_t n = count_of(frames, kMost);
  std::vector<std::string> names;
  const unsigned count = marker_names.isArray() ? marker_names["length"].as<unsigned>() : 0;
  for (unsigned i = 0; i < count; ++i) names.push_back(string_of(marker_names[i]));
  pick_ = analysis::pick_gait_markers(names, names_of(given));
  if (!pick_.error.empty()) return;
  allocate(&time_, n);
  allocate(&frame_, n);
  std::vector<int> used(pick_.pelvis);
  for (int s = 0; s < 2; ++s) used.insert(used.end(), {pick_.heel[s], pick_.toe[s]});
  for (int i : used) {
    if (i < 0 || std::any_of(paths_.begin(), paths_.end(), [&](const Path& p) { return p.index == i; })) continue;
    Path p{i, {}, {}, {}, {}};
    for (Array<double>* a : {&p.x, &p.y, &p.z}) allocate(a, n);
    allocate(&p.tracked, n);
    paths_.push_back(std::move(p));
  }
}

val JsMarkerEvents::views() {
  val out = val::object();
  out.set("error", pick_.error.empty() ? val::null() : val(pick_.error));
  out.set("time", view(time_));
  out.set("frame", view(frame_));
  val markers = val::array();
  for (unsigned i = 0; i < paths_.size(); ++i) {
    val m = val::object();
    m.set("index", paths_[i].index);
    m.set("x", view(paths_[i].x));
    m.set("y", view(paths_[i].y));
    m.set("z", view(paths_[i].z));
    m.set("tracked", view(paths_[i].tracked));
    markers.set(i, m);
  }
  out.set("markers", markers);
  return out;
}

analysis::MarkerPath JsMarkerEvents::path(int index) const {
  for (const Path& p : paths_) {
    if (p.index == index) return {p.x.data(), p.y.data(), p.z.data(), p.tracked.data()};
  }
  return {};
}

val JsMarkerEvents::run(double min_contact, double min_flight) {
  analysis::MarkerEvents m;
  if (pick_.error.empty()) {
    analysis::ContactOptions o;
    o.min_contact = min_contact;
    o.min_flight = min_flight;
    analysis::GaitMarkers g;
    g.time = time_.data();
    g.frame = frame_.data();
    g.frames = time_.size();
    for (int s = 0; s < 2; ++s) g.heel[s] = path(pick_.heel[s]), g.toe[s] = path(pick_.toe[s]);
    for (int i : pick_.pelvis) g.pelvis.push_back(path(i));
    m = analysis::marker_events(g, o);
  } else {
    m.error = pick_.error;
  }
  val out = val::object();
  out.set("events", events_val(m.events));
  val warnings = val::array();
  for (unsigned i = 0; i < m.warnings.size(); ++i) warnings.set(i, m.warnings[i]);
  out.set("warnings", warnings);
  out.set("error", m.error.empty() ? val::null() : val(m.error));
  if (m.progression.name.empty()) {
    out.set("progression", val::null());
  } else {
    val p = val::object();
    p.set("x", m.progression.x);
    p.set("y", m.progression.y);
    p.set("name", m.progression.name);
    p.set("treadmill", m.progression.treadmill);
    out.set("progression", p);
  }
  return out;
}

JsCrossings::JsCrossings(double samples) {
  const size_t n = count_of(samples, std::numeric_limits<size_t>::max() / sizeof(double));
  allocate(&values_, n);
  allocate(&time_, n);
  allocate(&frame_, n);
}

val JsCrossings::views() {
  val out = val::object();
  out.set("values", view(values_));
  out.set("time", view(time_));
  out.set("frame", view(frame_));
  return out;
}

val JsCrossings::run(double value, bool rising, bool falling, double min_contact, double min_flight,
                     const std::string& rising_name, const std::string& falling_name, bool has_frame) {
  const analysis::CrossingOptions o{value, rising, falling, min_contact, min_flight};
  std::string error;
  const std::vector<analysis::GaitEvent> events = analysis::crossing_events(
      values_.data(), time_.data(), has_frame ? frame_.data() : nullptr, time_.size(), o, rising_name, falling_name, &error);
  val out = val::object();
  out.set("events", events_val(events));
  out.set("error", error.empty() ? val::null() : val(error));
  return out;
}

namespace {

analysis::EventContext context_of(const std::string& s) {
  return s == "Left" ? analysis::EventContext::kLeft : s == "Right" ? analysis::EventContext::kRight : analysis::EventContext::kGeneral;
}

}  // namespace

val event_meaning(const std::string& name) {
  const analysis::EventMeaning m = analysis::event_meaning(name);
  val out = val::object();
  out.set("role", std::string(analysis::role_name(m.role)));
  out.set("context", std::string(analysis::context_name(m.context)));
  return out;
}

val find_cycles(val events, const std::string& by, const std::string& middle) {
  std::vector<analysis::GaitEvent> list;
  const unsigned n = events.isArray() ? events["length"].as<unsigned>() : 0;
  for (unsigned i = 0; i < n; ++i) {
    const val e = events[i];
    analysis::GaitEvent g;
    g.name = e["name"].as<std::string>();
    g.time = e["time"].as<double>();
    g.context = e["context"].isString() ? context_of(e["context"].as<std::string>()) : analysis::event_meaning(g.name).context;
    list.push_back(std::move(g));
  }
  const analysis::Cycles c = analysis::find_cycles(list, by, middle);
  val cycles = val::array();
  for (unsigned i = 0; i < c.cycles.size(); ++i) {
    const analysis::Cycle& cy = c.cycles[i];
    val v = val::object();
    v.set("start", cy.start);
    v.set("end", cy.end);
    v.set("middle", cy.middle >= 0 ? val(cy.middle) : val::null());
    v.set("context", std::string(analysis::context_name(cy.context)));
    cycles.set(i, v);
  }
  val out = val::object();
  out.set("cycles", cycles);
  out.set("error", c.error.empty() ? val::null() : val(c.error));
  return out;
}

JsCycles::JsCycles(double samples, double cycles, double series) {
  constexpr size_t kMost = std::numeric_limits<size_t>::max() / sizeof(double);
  const size_t n = count_of(samples, kMost), c = count_of(cycles, kMost);
  values_.resize(count_of(series, 4096));
  for (auto& v : values_) allocate(&v, n);
  allocate(&time_, n);
  allocate(&starts_, c);
  allocate(&ends_, c);
}

val JsCycles::views() {
  val out = val::object();
  val values = val::array();
  for (unsigned i = 0; i < values_.size(); ++i) values.set(i, view(values_[i]));
  out.set("values", values);
  out.set("time", view(time_));
  out.set("starts", view(starts_));
  out.set("ends", view(ends_));
  return out;
}

val JsCycles::run(double points_given) {
  const size_t points = count_of(points_given, 100000), cycles = starts_.size();
  out_.resize(values_.size());
  // Every series' results first, then the views: an allocation may grow the heap, which detaches
  // every view made before it (many series of many cycles did).
  for (size_t s = 0; s < values_.size(); ++s) {
    Out& o = out_[s];
    allocate(&o.curves, cycles * points);
    for (size_t i = 0; i < cycles; ++i) {
      analysis::normalise_cycle(values_[s].data(), time_.data(), time_.size(), starts_[i], ends_[i], points,
                                o.curves.data() + i * points);
    }
    for (Array<double>* a : {&o.min, &o.max, &o.min_at, &o.max_at}) allocate(a, cycles);
    for (size_t i = 0; i < cycles; ++i) {
      const analysis::CycleExtremes x = analysis::cycle_extremes(values_[s].data(), time_.data(), time_.size(), starts_[i], ends_[i]);
      o.min[i] = x.min, o.max[i] = x.max, o.min_at[i] = x.min_at, o.max_at[i] = x.max_at;
    }
    allocate(&o.mean, points);
    allocate(&o.sd, points);
    allocate(&o.count, points);
    analysis::ensemble(o.curves.data(), cycles, points, o.mean.data(), o.sd.data(), o.count.data());
  }
  val list = val::array();
  for (size_t s = 0; s < out_.size(); ++s) {
    const Out& o = out_[s];
    val v = val::object();
    v.set("curves", view(o.curves));
    v.set("mean", view(o.mean));
    v.set("sd", view(o.sd));
    v.set("count", view(o.count));
    v.set("min", view(o.min));
    v.set("max", view(o.max));
    v.set("minAt", view(o.min_at));
    v.set("maxAt", view(o.max_at));
    list.set(static_cast<unsigned>(s), v);
  }
  return list;
}

}  // namespace sixdof::wasm
