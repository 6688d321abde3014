// JsEmg (js_emg.h): buffers for JS to fill, emg_onsets() and welch() over them.
#include "js_emg.h"

#include <emscripten/val.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "buffers.h"
#include "js_events.h"

namespace sixdof::wasm {

using emscripten::val;

JsEmg::JsEmg(double samples) {
  const size_t n = count_of(samples, std::numeric_limits<size_t>::max() / sizeof(double));
  allocate(&values_, n);
  allocate(&time_, n);
  allocate(&frame_, n);
}

val JsEmg::views() {
  val out = val::object();
  out.set("values", view(values_));
  out.set("time", view(time_));
  out.set("frame", view(frame_));
  return out;
}

val JsEmg::onsets(const std::string& name, double k, double min_time, double from, double to, double baseline,
                  bool has_frame) const {
  analysis::OnsetOptions o;
  o.k = k;
  o.min_time = min_time;
  o.from = from;
  o.to = to;
  o.baseline = baseline;
  const analysis::Onsets r =
      analysis::emg_onsets(values_.data(), time_.data(), has_frame ? frame_.data() : nullptr, values_.size(), name, o);
  val out = val::object();
  out.set("events", events_val(r.events));
  out.set("threshold", r.threshold);
  out.set("baselineMean", r.baseline_mean);
  out.set("baselineSd", r.baseline_sd);
  out.set("baselineFrom", r.baseline_from);
  out.set("baselineTo", r.baseline_to);
  out.set("error", r.error.empty() ? val::null() : val(r.error));
  return out;
}

val JsEmg::spectrum(double begin, double end, double fs, double nperseg) {
  const size_t e = count_of(end, values_.size()), b = std::min(count_of(begin, values_.size()), e);
  spectrum_ = analysis::welch(values_.data() + b, e - b, fs, count_of(nperseg, values_.size()));
  const analysis::Spectrum& s = spectrum_;
  val out = val::object(), warnings = val::array();
  for (unsigned i = 0; i < s.warnings.size(); ++i) warnings.set(i, s.warnings[i]);
  out.set("meanFrequency", s.mean_frequency);
  out.set("medianFrequency", s.median_frequency);
  out.set("nperseg", static_cast<double>(s.nperseg));
  out.set("segments", static_cast<double>(s.segments));
  out.set("warnings", warnings);
  out.set("error", s.error.empty() ? val::null() : val(s.error));
  // The views last: nothing is allocated in the heap after them.
  out.set("frequency", val(emscripten::typed_memory_view(s.frequency.size(), s.frequency.data())));
  out.set("power", val(emscripten::typed_memory_view(s.power.size(), s.power.data())));
  return out;
}

}  // namespace sixdof::wasm
