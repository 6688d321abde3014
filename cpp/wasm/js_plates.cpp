// JsPlateContacts (js_plates.h): buffers for JS to fill, and the plates' analysis on them.
#include "js_plates.h"

#include <emscripten/val.h>

#include <cmath>
#include <limits>

#include "buffers.h"
#include "js_events.h"

namespace sixdof::wasm {

using emscripten::val;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double number_of(const val& options, const char* name, double fallback) {
  const val v = options[name];
  return v.isNumber() ? v.as<double>() : fallback;
}

val strings(const std::vector<std::string>& items) {
  val out = val::array();
  for (unsigned i = 0; i < items.size(); ++i) out.set(i, items[i]);
  return out;
}

val triple(const std::array<double, 3>& v) {
  val out = val::array();
  for (unsigned i = 0; i < 3; ++i) out.set(i, v[i]);
  return out;
}

// A contact's figures, kFigures numbers in the order js_plates.h gives (JS makes the objects:
// 20,000 contacts of an hour cross as one array, not 300,000 properties).
void append_figures(const analysis::ContactFigures& c, std::vector<double>* out) {
  out->insert(out->end(), {static_cast<double>(c.on), static_cast<double>(c.off), c.start, c.end, c.duration, c.peak, c.peak_bw,
                           c.time_to_peak, c.impulse, c.first_peak, c.first_peak_time, c.loading_rate, c.loading_rate_max,
                           c.loading_rate_bw, c.loading_rate_max_bw});
}

template <typename T>
val view_of(const std::vector<T>& v) {
  return val(emscripten::typed_memory_view(v.size(), v.data()));
}

}  // namespace

JsPlateContacts::JsPlateContacts(val plates, val samples) {
  constexpr size_t kMost = std::numeric_limits<size_t>::max() / sizeof(double);
  const unsigned count = plates.isArray() ? plates["length"].as<unsigned>() : 0;
  plates_.resize(count);
  for (unsigned i = 0; i < count; ++i) {
    const val p = plates[i];
    const ForcePlate fp = plate_of(p);
    Plate& out = plates_[i];
    out.name = fp.name.empty() ? "plate " + std::to_string(i + 1) : fp.name;
    out.local = fp.coordinates != PlateCoordinates::kLab;
    out.frame = analysis::cop_frame(fp);
    const size_t n = count_of(samples[i].isNumber() ? samples[i].as<double>() : 0, kMost);
    allocate(&out.time, n);
    const char* groups[3] = {"force", "moment", "cop"};
    std::array<Array<double>, 3>* arrays[3] = {&out.force, &out.moment, &out.cop};
    for (int g = 0; g < 3; ++g) {
      const val index = p[groups[g]];
      for (unsigned k = 0; k < 3; ++k) {
        const bool has = index.isArray() && index[k].isNumber() && index[k].as<double>() >= 0;
        if (has) allocate(&(*arrays[g])[k], n);
      }
    }
  }
}

val JsPlateContacts::views() {
  val out = val::array();
  for (unsigned i = 0; i < plates_.size(); ++i) {
    const Plate& p = plates_[i];
    val o = val::object();
    const char* groups[3] = {"force", "moment", "cop"};
    const std::array<Array<double>, 3>* arrays[3] = {&p.force, &p.moment, &p.cop};
    for (int g = 0; g < 3; ++g) {
      val list = val::array();
      for (unsigned k = 0; k < 3; ++k) list.set(k, (*arrays[g])[k].size() ? view((*arrays[g])[k]) : val::null());
      o.set(groups[g], list);
    }
    o.set("time", view(p.time));
    out.set(i, o);
  }
  return out;
}

val JsPlateContacts::run(val options) {
  analysis::PlateOptions o;
  o.threshold = number_of(options, "threshold", o.threshold);
  o.min_contact = number_of(options, "minContact", o.min_contact);
  o.min_flight = number_of(options, "minFlight", o.min_flight);
  o.min_peak = number_of(options, "minPeak", o.min_peak);
  o.baseline_from = number_of(options, "baselineFrom", kNaN);
  o.baseline_to = number_of(options, "baselineTo", kNaN);
  o.weight = number_of(options, "weight", kNaN);
  const double standing_from = number_of(options, "standingFrom", kNaN);
  const double standing_to = number_of(options, "standingTo", kNaN);

  std::vector<analysis::PlateColumns> columns;
  for (const Plate& p : plates_) {
    analysis::PlateColumns c;
    c.name = p.name;
    c.local = p.local;
    c.frame = p.frame;
    for (int k = 0; k < 3; ++k) {
      c.force[k] = p.force[k].size() ? p.force[k].data() : nullptr;
      c.moment[k] = p.moment[k].size() ? p.moment[k].data() : nullptr;
      c.cop[k] = p.cop[k].size() ? p.cop[k].data() : nullptr;
    }
    c.time = p.time.data();
    c.samples = p.time.size();
    columns.push_back(c);
  }
  std::vector<analysis::PlateAnalysis> analyses;
  for (const analysis::PlateColumns& c : columns) analyses.push_back(analysis::analyse_plate(c, o));
  std::string weight_error;
  if (std::isfinite(standing_from) && std::isfinite(standing_to)) {
    o.weight = analysis::standing_weight(columns, analyses, standing_from, standing_to, &weight_error);
    for (size_t i = 0; i < columns.size(); ++i) analyses[i] = analysis::analyse_plate(columns[i], o);
  }
  figures_.assign(analyses.size(), {});
  for (size_t i = 0; i < analyses.size(); ++i) {
    for (const analysis::ContactFigures& c : analyses[i].contacts) append_figures(c, &figures_[i]);
  }
  moments_.clear();
  for (size_t i = 0; i < columns.size(); ++i) moments_.push_back(analysis::free_moment(columns[i], analyses[i], o));
  resultant_ = analysis::resultant(columns, analyses, o);

  // Everything that allocates first; the views of the series last (JS slices them at once).
  val out = val::object();
  out.set("weight", o.weight > 0 ? o.weight : kNaN);
  out.set("weightError", weight_error.empty() ? val::null() : val(weight_error));
  val list = val::array();
  for (unsigned i = 0; i < analyses.size(); ++i) {
    const analysis::PlateAnalysis& a = analyses[i];
    val p = val::object();
    p.set("name", a.name);
    val b = val::object();
    const bool has_baseline = a.baseline.last > a.baseline.first;
    b.set("force", triple(a.baseline.force));
    b.set("moment", triple(a.baseline.moment));
    b.set("from", has_baseline ? a.baseline.from : kNaN);
    b.set("to", has_baseline ? a.baseline.to : kNaN);
    b.set("found", a.baseline.found);
    p.set("baseline", has_baseline ? b : val::null());
    p.set("sign", a.sign);
    p.set("highest", a.highest);
    p.set("warnings", strings(a.warnings));
    p.set("error", a.error.empty() ? val::null() : val(a.error));
    const analysis::FreeMoment& m = moments_[i];
    val fm = val::object();
    fm.set("origin", triple(m.origin));
    fm.set("residual", m.residual);
    fm.set("warnings", strings(m.warnings));
    fm.set("error", m.error.empty() ? val::null() : val(m.error));
    p.set("freeMoment", fm);
    list.set(i, p);
  }
  out.set("plates", list);
  out.set("resultantError", resultant_.error.empty() ? val::null() : val(resultant_.error));
  val series = val::object();
  val tz = val::array();
  val contacts = val::array();
  val resultant = val::null();
  if (resultant_.error.empty()) resultant = val::array();
  series.set("freeMoment", tz);
  series.set("contacts", contacts);
  series.set("resultant", resultant);
  out.set("series", series);
  for (unsigned i = 0; i < moments_.size(); ++i) tz.set(i, moments_[i].tz.empty() ? val::null() : view_of(moments_[i].tz));
  for (unsigned i = 0; i < figures_.size(); ++i) contacts.set(i, view_of(figures_[i]));
  if (resultant_.error.empty()) {
    for (unsigned k = 0; k < 3; ++k) resultant.set(k, view_of(resultant_.force[k]));
    for (unsigned k = 0; k < 2; ++k) resultant.set(3 + k, view_of(resultant_.cop[k]));
  }
  return out;
}

}  // namespace sixdof::wasm
