// A series through a value (events.h detect_crossings): the stretches above it, with the plates'
// minimum durations, and their real edges as rising and falling crossings.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "events_internal.h"
#include "sixdof/events.h"

namespace sixdof::analysis {

namespace {

// Why there is no crossing, as a sentence.
std::string no_crossing(const std::vector<SampleState>& state, const CrossingOptions& o, bool any_stretch) {
  bool above = false, below = false;
  for (SampleState s : state) {
    above = above || s == SampleState::kIn;
    below = below || s == SampleState::kOut;
  }
  char buf[240];
  if (!above || !below) {
    std::snprintf(buf, sizeof buf, "The series is never %s %g: it does not cross it.", above ? "at or below" : "above",
                  o.value);
  } else if (!any_stretch) {
    std::snprintf(buf, sizeof buf, "The series is above %g for less than %g s at a time (the minimum contact).",
                  o.value, o.min_contact);
  } else {
    std::snprintf(buf, sizeof buf, "The series crosses %g%s only at its ends or beside gaps.", o.value,
                  o.rising && o.falling ? "" : o.rising ? " rising" : " falling");
  }
  return buf;
}

}  // namespace

Crossings detect_crossings(const double* values, const double* time, size_t n, const CrossingOptions& options) {
  Crossings out;
  std::vector<SampleState> state(n);
  for (size_t k = 0; k < n; ++k) {
    state[k] = !std::isfinite(values[k])       ? SampleState::kUndefined
               : values[k] > options.value ? SampleState::kIn
                                           : SampleState::kOut;
  }
  const std::vector<Stretch> found = stretches(state, time, options.min_contact, options.min_flight);
  for (const Stretch& s : found) {
    if (options.rising && s.clean_on) out.crossings.push_back({s.on, true});
    if (options.falling && s.clean_off) out.crossings.push_back({s.off, false});
  }
  if (out.crossings.empty()) out.error = no_crossing(state, options, !found.empty());
  return out;
}

std::vector<GaitEvent> crossing_events(const double* values, const double* time, const int32_t* frame, size_t n,
                                       const CrossingOptions& options, const std::string& rising_name,
                                       const std::string& falling_name, std::string* error) {
  const Crossings c = detect_crossings(values, time, n, options);
  if (error) *error = c.error;
  std::vector<GaitEvent> out;
  for (const Crossing& x : c.crossings) {
    const std::string& name = x.rising ? rising_name : falling_name;
    out.push_back(detected_event(name, event_meaning(name).context, time, frame, x.index));
  }
  return out;
}

}  // namespace sixdof::analysis
