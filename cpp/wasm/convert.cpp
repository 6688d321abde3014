#include "convert.h"

#include "sixdof/analysis.h"
#include "sixdof/events.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace sixdof::wasm {

using emscripten::val;

namespace {

template <typename T>
val view(const Array<T>& a) {
  return val(emscripten::typed_memory_view(a.size(), a.data()));
}

val strings(const std::vector<std::string>& items) {
  val out = val::array();
  for (size_t i = 0; i < items.size(); ++i) out.set(i, items[i]);
  return out;
}

// uint64 counts and offsets: exact in a double up to 2^53, far past any file we accept.
double number(uint64_t n) { return static_cast<double>(n); }
double number(int64_t n) { return static_cast<double>(n); }

val to_js(const Metadata& m) {
  val keys = val::array();
  for (size_t i = 0; i < m.keys.size(); ++i) {
    val kv = val::object();
    kv.set("key", m.keys[i].key);
    kv.set("values", strings(m.keys[i].values));
    kv.set("line", number(m.keys[i].line));
    keys.set(i, kv);
  }
  val time_stamp = val::object();
  time_stamp.set("dateTime", m.time_stamp.date_time);
  time_stamp.set("secondsSinceBoot", m.time_stamp.seconds_since_boot);

  val out = val::object();
  out.set("keys", keys);
  out.set("fileVersion", m.file_version);
  out.set("frames", number(m.frames));
  out.set("cameras", number(m.cameras));
  out.set("bodies", number(m.bodies));
  out.set("markers", number(m.markers));
  out.set("analog", number(m.analog));
  out.set("samples", number(m.samples));
  out.set("frequency", m.frequency);
  out.set("analogFrequency", m.analog_frequency);
  out.set("description", m.description);
  out.set("timeStamp", time_stamp);
  out.set("dataIncluded", m.data_included);
  out.set("bodyNames", strings(m.body_names));
  out.set("bodyFilters", strings(m.body_filters));
  out.set("markerNames", strings(m.marker_names));
  out.set("trajectoryTypes", strings(m.trajectory_types));
  out.set("translationOrigin", strings(m.translation_origin));
  out.set("rotationOrigin", strings(m.rotation_origin));
  return out;
}

val to_js(const Body& b) {
  val names = val::array();
  val values = val::array();
  for (size_t i = 0; i < 3; ++i) {
    names.set(i, b.angle_names[i]);
    values.set(i, val::undefined());
  }
  val angles = val::object();
  angles.set("names", names);
  angles.set("values", values);

  val out = val::object();
  out.set("name", b.name);
  out.set("x", val::undefined());
  out.set("y", val::undefined());
  out.set("z", val::undefined());
  out.set("residual", val::undefined());
  out.set("angles", angles);
  out.set("rotation", val::undefined());
  out.set("tracked", val::undefined());
  return out;
}

val to_js(const Marker& mk) {
  val out = val::object();
  out.set("name", mk.name);
  out.set("x", val::undefined());
  out.set("y", val::undefined());
  out.set("z", val::undefined());
  out.set("type", mk.has_type ? val::undefined() : val::null());
  out.set("tracked", val::undefined());
  return out;
}

val to_js(const Segment& s) {
  val out = val::object();
  out.set("name", s.name);
  out.set("x", val::undefined());
  out.set("y", val::undefined());
  out.set("z", val::undefined());
  out.set("quaternion", val::undefined());
  out.set("tracked", val::undefined());
  val angles = val::object();
  angles.set("sequence", std::string(kSegmentSequence));
  val values = val::array();
  for (size_t i = 0; i < 3; ++i) values.set(i, val::undefined());
  angles.set("values", values);
  out.set("angles", angles);
  return out;
}

template <typename T, size_t N>
val numbers(const std::array<T, N>& a) {
  val out = val::array();
  for (size_t i = 0; i < N; ++i) out.set(i, static_cast<double>(a[i]));
  return out;
}

val to_js(const ForcePlate& p) {
  val corners = val::array();
  for (size_t i = 0; i < p.corners.size(); ++i) corners.set(i, numbers(p.corners[i]));
  val out = val::object();
  out.set("name", p.name);
  out.set("type", p.type);
  out.set("model", p.model);
  out.set("corners", corners);
  out.set("length", p.length);
  out.set("width", p.width);
  out.set("offset", numbers(p.offset));
  out.set("coordinates", std::string(to_string(p.coordinates)));
  out.set("force", numbers(p.force));
  out.set("moment", numbers(p.moment));
  out.set("cop", numbers(p.cop));
  return out;
}

}  // namespace

val skeleton(const Capture& c) {
  val events = val::array();
  for (size_t i = 0; i < c.events.size(); ++i) {
    val e = val::object();
    e.set("name", c.events[i].name);
    e.set("frame", number(c.events[i].frame));
    e.set("time", c.events[i].time);
    // What the name says (analysis::event_meaning): the side, and a contact, an off or neither.
    const analysis::EventMeaning meaning = analysis::event_meaning(c.events[i].name);
    e.set("context", std::string(analysis::context_name(meaning.context)));
    e.set("role", std::string(analysis::role_name(meaning.role)));
    e.set("source", std::string(analysis::source_name(analysis::EventSource::kFile)));
    events.set(i, e);
  }
  val warnings = val::array();
  for (size_t i = 0; i < c.warnings.size(); ++i) {
    val w = val::object();
    w.set("code", std::string(to_string(c.warnings[i].code)));
    w.set("line", number(c.warnings[i].line));
    w.set("message", c.warnings[i].message);
    warnings.set(i, w);
  }
  val bodies = val::array();
  for (size_t i = 0; i < c.bodies.size(); ++i) bodies.set(i, to_js(c.bodies[i]));
  val markers = val::array();
  for (size_t i = 0; i < c.markers.size(); ++i) markers.set(i, to_js(c.markers[i]));
  val channels = val::array();
  for (size_t i = 0; i < c.channels.size(); ++i) {
    val ch = val::object();
    ch.set("name", c.channels[i].name);
    ch.set("values", val::undefined());
    channels.set(i, ch);
  }
  val segments = val::array();
  for (size_t i = 0; i < c.segments.size(); ++i) segments.set(i, to_js(c.segments[i]));
  val plates = val::array();
  for (size_t i = 0; i < c.force_plates.size(); ++i) plates.set(i, to_js(c.force_plates[i]));

  val out = val::object();
  out.set("kind", std::string(to_string(c.kind)));
  out.set("metadata", to_js(c.metadata));
  out.set("events", events);
  out.set("warnings", warnings);
  out.set("frame", val::undefined());
  out.set("time", val::undefined());
  out.set("bodies", bodies);
  out.set("markers", markers);
  out.set("channels", channels);
  out.set("segments", segments);
  out.set("skeletonName", c.skeleton_name);
  out.set("forcePlates", plates);
  out.set("typeNames", strings(c.type_names));
  return out;
}

val path_to_js(std::initializer_list<Key> path) {
  val p = val::array();
  unsigned k = 0;
  for (const Key& key : path) p.set(k++, key.to_js());
  return p;
}

SegmentAngles segment_angles(const Capture& c) {
  analysis::Sequence seq;
  analysis::parse_sequence(kSegmentSequence, &seq);
  SegmentAngles out;
  out.reserve(c.segments.size());
  for (const Segment& s : c.segments) out.push_back(analysis::segment_angles(s, seq));
  return out;
}

val array_views(const Capture& c, const SegmentAngles& angles) {
  val out = val::array();
  unsigned n = 0;
  for_each_array(c, angles, [&](std::initializer_list<Key>, const auto& a) { out.set(n++, view(a)); });
  return out;
}

val array_paths(const Capture& c, const SegmentAngles& angles) {
  val out = val::array();
  unsigned n = 0;
  for_each_array(c, angles, [&](std::initializer_list<Key> path, const auto&) { out.set(n++, path_to_js(path)); });
  return out;
}

val error(const Error& e) {
  if (!e) return val::null();
  val out = val::object();
  out.set("code", std::string(to_string(e.code)));
  out.set("line", number(e.line));
  out.set("column", e.column);
  out.set("offset", number(e.offset));
  out.set("message", e.message);
  return out;
}

}  // namespace sixdof::wasm
