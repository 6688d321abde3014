// JsAnalysis (js_analysis.h): the item buffers a SPEC reads, derive(), and the result as views;
// JsStatistics: buffers for JS to fill and statistics() over a range of them.
#include "js_analysis.h"

#include <emscripten/val.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <new>
#include <vector>

#include "buffers.h"
#include "convert.h"
#include "js_events.h"

namespace sixdof::wasm {

using emscripten::val;

namespace {

val entry(val p, val v) {
  val e = val::object();
  e.set("path", p);
  e.set("view", v);
  return e;
}

}  // namespace

JsAnalysis::JsAnalysis(val body_names, val marker_names, val segment_names, double frames, double frequency,
                       const std::string& file_name)
    : bodies_(body_names["length"].as<unsigned>()),
      frames_(frames > 0 && frames < 9e15 ? static_cast<size_t>(frames) : 0),
      file_name_(file_name) {
  const unsigned ns = segment_names["length"].as<unsigned>();
  capture_.bodies.resize(bodies_ + ns);
  capture_.segments.resize(ns);
  for (unsigned i = 0; i < bodies_; ++i) capture_.bodies[i].name = body_names[i].as<std::string>();
  for (unsigned i = 0; i < ns; ++i) capture_.bodies[bodies_ + i].name = capture_.segments[i].name = segment_names[i].as<std::string>();
  const unsigned nm = marker_names["length"].as<unsigned>();
  capture_.markers.resize(nm);
  for (unsigned i = 0; i < nm; ++i) capture_.markers[i].name = marker_names[i].as<std::string>();
  capture_.metadata.frequency = frequency;
}

void JsAnalysis::set_channels(val channel_names) {
  const unsigned n = channel_names["length"].as<unsigned>();
  capture_.channels.resize(n);
  for (unsigned i = 0; i < n; ++i) capture_.channels[i].name = channel_names[i].as<std::string>();
}

namespace {

// What a SPEC reads, as a key: SPECs with one key read the same arrays.
std::string uses_key(const analysis::SpecUses& u) {
  std::string key = u.time ? "t" : "";
  for (const analysis::ItemUse& b : u.bodies) key += " b" + std::to_string(b.index) + ":" + std::to_string(b.what);
  for (const analysis::ItemUse& m : u.markers) key += " m" + std::to_string(m.index) + ":" + std::to_string(m.what);
  for (size_t c : u.channels) key += " c" + std::to_string(c);
  return key;
}

}  // namespace

val error_of(const std::string& code, const std::string& message, const std::vector<std::pair<std::string, std::string>>& fields) {
  val e = val::object();
  e.set("code", code);
  e.set("message", message);
  val f = val::object();
  for (const auto& [k, v] : fields) f.set(k, v);
  e.set("fields", f);
  return e;
}

void set_columns(val& out, const analysis::Derived& d) {
  val warnings = val::array(), columns = val::array(), info = val::array(), values = val::array();
  for (unsigned i = 0; i < d.warnings.size(); ++i) warnings.set(i, d.warnings[i]);
  for (unsigned i = 0; i < d.columns.size(); ++i) {
    const analysis::Column& c = d.columns[i];
    columns.set(i, c.name);
    val o = val::object();
    o.set("component", c.component);
    o.set("part", c.part);
    o.set("unit", c.unit);
    info.set(i, o);
  }
  for (unsigned i = 0; i < d.columns.size(); ++i) values.set(i, view(d.columns[i].values));  // views last
  out.set("warnings", warnings);
  out.set("columns", columns);
  out.set("columnInfo", info);
  out.set("values", values);
}

val JsAnalysis::items(const std::vector<analysis::SpecItem>& list) const {
  val out = val::array();
  for (unsigned i = 0; i < list.size(); ++i) {
    const analysis::SpecItem& it = list[i];
    val o = val::object();
    o.set("role", it.role);
    o.set("name", it.name);
    o.set("type", it.plate ? "plate" : it.channel ? "channel" : !it.body ? "marker" : it.index >= bodies_ ? "segment" : "body");
    out.set(i, o);
  }
  return out;
}

void JsAnalysis::set_plates(val channel_names, val plates) {
  const unsigned nc = channel_names["length"].as<unsigned>();
  capture_.channels.resize(nc);
  for (unsigned i = 0; i < nc; ++i) capture_.channels[i].name = channel_names[i].as<std::string>();
  const unsigned np = plates["length"].as<unsigned>();
  capture_.force_plates.resize(np);
  for (unsigned i = 0; i < np; ++i) {
    ForcePlate& p = capture_.force_plates[i];
    p = plate_of(plates[i]);
    const char* groups[3] = {"force", "moment", "cop"};
    std::array<int32_t, 3>* indices[3] = {&p.force, &p.moment, &p.cop};
    for (int g = 0; g < 3; ++g) {
      const val list = plates[i][groups[g]];
      for (unsigned k = 0; k < 3; ++k) {
        const val v = list.isArray() ? list[k] : val::undefined();
        const double x = v.isNumber() ? v.as<double>() : -1;
        (*indices[g])[k] = x >= 0 && x < nc ? static_cast<int32_t>(x) : -1;
      }
    }
  }
}

val JsAnalysis::parse(const std::string& spec) {
  analysis::ParsedSpec p;
  const analysis::SpecError e = analysis::parse_spec(capture_, spec, &p, file_name_);
  val out = val::object();
  out.set("error", e ? error_of(e.code, e.message, e.fields) : val::null());
  if (e) return out;
  out.set("index", static_cast<double>(parsed_.size()));
  out.set("key", uses_key(p.uses));
  out.set("kind", std::string(p.kind->name));
  out.set("items", items(p.items));
  context_.expect(p);
  parsed_.push_back(std::move(p));
  return out;
}

val JsAnalysis::prepare(val indices) {
  free_items();
  analysis::SpecUses all;
  const unsigned count = indices["length"].as<unsigned>();
  for (unsigned i = 0; i < count; ++i) {
    const unsigned k = indices[i].as<unsigned>();
    if (k < parsed_.size()) analysis::merge_uses(&all, parsed_[k].uses);
  }
  using namespace analysis;
  const size_t n = frames_;
  // Every buffer first, then the views: an allocation may grow the heap and detach a view.
  for (const ItemUse& u : all.bodies) {
    if (u.index >= bodies_) {  // a segment: its pose, from which run() makes the body
      Segment& s = capture_.segments[u.index - bodies_];
      allocate(&s.x, n);
      allocate(&s.y, n);
      allocate(&s.z, n);
      allocate(&s.quaternion, 4 * n);
      allocate(&s.tracked, n);
      continue;
    }
    Body& b = capture_.bodies[u.index];
    if (u.what & kUseX) allocate(&b.x, n);
    if (u.what & kUseY) allocate(&b.y, n);
    if (u.what & kUseZ) allocate(&b.z, n);
    if (u.what & kUseRotation) allocate(&b.rotation, 9 * n);
    if (u.what & kUseTracked) allocate(&b.tracked, n);
    if (u.what & kUseAngles) {
      for (auto& a : b.angles) allocate(&a, n);
    }
  }
  for (const ItemUse& u : all.markers) {
    Marker& m = capture_.markers[u.index];
    allocate(&m.x, n);
    allocate(&m.y, n);
    allocate(&m.z, n);
    allocate(&m.tracked, n);
  }
  for (size_t i : all.plates) {  // a plate's force, moment and COP channels
    const ForcePlate& p = capture_.force_plates[i];
    for (const auto* group : {&p.force, &p.moment, &p.cop}) {
      for (int32_t k : *group) {
        if (k >= 0 && static_cast<size_t>(k) < capture_.channels.size()) allocate(&capture_.channels[k].values, n);
      }
    }
  }
  for (size_t c : all.channels) allocate(&capture_.channels[c].values, n);
  const bool new_time = all.time && !time_held_;
  if (new_time) allocate(&capture_.time, n);
  time_held_ = time_held_ || all.time;

  // Every array just allocated, by its path in the capture (convert.h's one table); the others
  // are empty, or the time base JS filled for an earlier prepare().
  uses_ = all;
  segments_ = true;
  val arrays = val::array();
  unsigned k = 0;
  for_each_array(capture_, [&](std::initializer_list<Key> keys, const auto& a) {
    const bool held_time = static_cast<const void*>(&a) == static_cast<const void*>(&capture_.time) && !new_time;
    if (a.size() && !held_time) arrays.set(k++, entry(path_to_js(keys), view(a)));
  });
  val out = val::object();
  out.set("arrays", arrays);
  return out;
}

val JsAnalysis::run(double index) {
  if (segments_) {  // once a prepare()
    for (const analysis::ItemUse& u : uses_.bodies) {
      if (u.index >= bodies_) capture_.bodies[u.index] = analysis::segment_as_body(capture_.segments[u.index - bodies_]);
    }
    segments_ = false;
  }
  val out = val::object();
  if (!(index >= 0 && index < static_cast<double>(parsed_.size()))) {
    out.set("error", error_of("NO_ITEM", "No such parsed SPEC.", {}));
    return out;
  }
  const analysis::ParsedSpec& p = parsed_[static_cast<size_t>(index)];
  result_ = analysis::derive(capture_, p, frames_, &context_);
  const analysis::Derived& d = result_.derived;
  out.set("spec", p.spec);
  out.set("error", result_ ? val::null() : error_of(result_.code, result_.error, result_.fields));
  if (!result_) return out;
  out.set("kind", d.kind);
  out.set("label", d.label);
  out.set("heading", d.heading);
  out.set("name", d.name);
  out.set("of", d.of);
  out.set("subject", d.subject);
  out.set("sequence", d.sequence);
  out.set("sequenceSource", d.sequence_source);
  out.set("context", d.context);
  out.set("items", items(d.items));
  val parts = val::array();
  for (unsigned i = 0; i < d.parts.size(); ++i) {
    const analysis::DerivedPart& part = d.parts[i];
    val o = val::object();
    o.set("name", part.name);
    o.set("title", part.title);
    o.set("unit", part.unit);
    o.set("first", static_cast<double>(part.first));
    o.set("count", static_cast<double>(part.count));
    parts.set(i, o);
  }
  out.set("parts", parts);
  set_columns(out, d);
  return out;
}

void JsAnalysis::free_items() {
  for (Body& b : capture_.bodies) {
    b.x = Array<double>();
    b.y = Array<double>();
    b.z = Array<double>();
    b.rotation = Array<double>();
    b.tracked = Array<uint8_t>();
    for (auto& a : b.angles) a = Array<double>();
  }
  for (Marker& m : capture_.markers) {
    m.x = Array<double>();
    m.y = Array<double>();
    m.z = Array<double>();
    m.tracked = Array<uint8_t>();
  }
  for (Channel& c : capture_.channels) c.values = Array<double>();
  for (Segment& s : capture_.segments) {
    s.x = Array<double>();
    s.y = Array<double>();
    s.z = Array<double>();
    s.quaternion = Array<double>();
    s.tracked = Array<uint8_t>();
  }
  result_ = analysis::DeriveResult();
  uses_ = analysis::SpecUses();
  segments_ = false;
}

void JsAnalysis::release() {
  free_items();
  capture_.time = Array<double>();
  time_held_ = false;
  context_ = analysis::DeriveContext();
  parsed_.clear();
}

val spec_kinds() {
  static const char* const types[] = {"sequence", "cutoff", "frame", "method", "seconds", "wrap", "mass", "choice", "range", "number", "text"};
  val out = val::array();
  const auto& kinds = analysis::spec_kinds();
  for (unsigned i = 0; i < kinds.size(); ++i) {
    const analysis::SpecKind& k = kinds[i];
    val o = val::object(), roles = val::array(), options = val::array(), parts = val::array();
    o.set("name", std::string(k.name));
    o.set("text", std::string(k.text));
    for (unsigned r = 0; r < k.roles.size(); ++r) {
      val role = val::object();
      role.set("name", std::string(k.roles[r].name));
      role.set("text", std::string(k.roles[r].text));
      const analysis::Accepts a = k.roles[r].accepts;
      role.set("accepts", a == analysis::Accepts::kBody ? "body" : a == analysis::Accepts::kPlate ? "plate" : a == analysis::Accepts::kChannel ? "channel" : "point");
      roles.set(r, role);
    }
    for (unsigned n = 0; n < k.options.size(); ++n) {
      const analysis::OptionDef& d = k.options[n];
      val opt = val::object(), choices = val::array();
      opt.set("name", std::string(d.name));
      opt.set("type", std::string(types[static_cast<int>(d.type)]));
      opt.set("text", std::string(d.text));
      opt.set("defaultText", std::string(d.default_text));
      opt.set("implicit", d.implicit ? val(std::string(d.implicit)) : val::null());
      opt.set("keyed", d.keyed);
      unsigned c = 0;
      auto choice = [&](const std::string& value, const std::string& text) {
        val ch = val::object();
        ch.set("value", value);
        ch.set("text", text);
        choices.set(c++, ch);
      };
      if (d.type == analysis::OptionType::kSequence) {
        for (const std::string& s : analysis::sequence_names()) choice(s, s);
      }
      for (const auto& [value, text] : d.choices) choice(value, text);
      opt.set("choices", choices);
      options.set(n, opt);
    }
    for (unsigned p = 0; p < k.parts.size(); ++p) {
      val part = val::object();
      part.set("name", std::string(k.parts[p].name));
      part.set("unit", std::string(k.parts[p].unit));
      part.set("bodiesOnly", k.parts[p].bodies_only);
      parts.set(p, part);
    }
    o.set("roles", roles);
    o.set("options", options);
    o.set("parts", parts);
    o.set("subject", k.subject);
    out.set(i, o);
  }
  return out;
}

val format_spec(val request) {
  analysis::SpecRequest r;
  r.kind = request["kind"].as<std::string>();
  const val items = request["items"];
  const unsigned n = items["length"].as<unsigned>();
  for (unsigned i = 0; i < n; ++i) r.items.push_back(items[i].as<std::string>());
  const val options = request["options"];
  if (!options.isUndefined() && !options.isNull()) {
    const val keys = val::global("Object").call<val>("keys", options);
    const unsigned m = keys["length"].as<unsigned>();
    for (unsigned i = 0; i < m; ++i) {
      const std::string key = keys[i].as<std::string>();
      const val v = options[key];
      r.options.emplace_back(key, v.isUndefined() || v.isNull() ? "" : v.call<std::string>("toString"));
    }
  }
  std::string spec;
  const analysis::SpecError e = analysis::format_spec(r, &spec);
  val out = val::object();
  if (e) out.set("error", error_of(e.code, e.message, e.fields));
  else out.set("spec", spec);
  return out;
}

JsStatistics::JsStatistics(double frames, double columns, bool with_time) {
  // At most what an array of doubles can count (size_t is 32 bits in wasm32).
  const size_t n = count_of(frames, std::numeric_limits<size_t>::max() / sizeof(double)), c = count_of(columns, 64);
  values_.resize(c);
  for (auto& a : values_) allocate(&a, n);
  if (with_time) allocate(&time_, n);
}

val JsStatistics::views() {
  val out = val::object();
  out.set("time", time_.size() ? view(time_) : val::null());
  val values = val::array();
  for (unsigned i = 0; i < values_.size(); ++i) values.set(i, view(values_[i]));
  out.set("values", values);
  return out;
}

val JsStatistics::run(double begin, double end) const {
  val out = val::array();
  for (unsigned i = 0; i < values_.size(); ++i) {
    const Array<double>& v = values_[i];
    const size_t e = count_of(end, v.size()), b = std::min(count_of(begin, v.size()), e);
    const analysis::Stats s = analysis::statistics(v.data(), time_.size() ? time_.data() : nullptr, b, e);
    val o = val::object();
    o.set("count", static_cast<double>(s.count));
    o.set("min", s.min);
    o.set("max", s.max);
    o.set("range", s.range);
    o.set("mean", s.mean);
    o.set("sd", s.sd);
    o.set("rms", s.rms);
    o.set("timeOfMin", s.time_of_min);
    o.set("timeOfMax", s.time_of_max);
    o.set("trackedShare", s.tracked_share);
    o.set("longestGap", static_cast<double>(s.longest_gap));
    o.set("longestGapSeconds", s.longest_gap_seconds);
    out.set(i, o);
  }
  return out;
}

}  // namespace sixdof::wasm
