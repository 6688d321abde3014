// The stretch machinery shared by the event detectors (events.cpp, crossings.cpp,
// marker_events.cpp): not part of the public contract.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sixdof/events.h"

namespace sixdof::analysis {

// Lower case with spaces, '_', '-' and '.' taken out: "Right Foot Strike" -> "rightfootstrike".
std::string squeezed(std::string_view s);
bool starts(const std::string& s, std::string_view prefix);
// The side a squeezed name starts with ("left...", "right...", or one letter l/r before the
// rest), and the rest of the name; kGeneral (and all of it) where none.
EventContext side_of(const std::string& s, std::string* rest);

// A detected event (source kDetected) named `name` with `context`, at sample k of a time base
// whose frame numbers are `frame` (null: k + 1): what plates, markers and crossings give.
inline GaitEvent detected_event(std::string name, EventContext context, const double* time, const int32_t* frame, size_t k) {
  GaitEvent e;
  e.name = std::move(name);
  e.context = context;
  e.time = time[k];
  e.frame = frame ? frame[k] : static_cast<int64_t>(k + 1);
  e.source = EventSource::kDetected;
  return e;
}

// What one sample says: inside a stretch (a plate loaded, a series above a value, a marker
// moving back), outside it, or undefined (NaN, a gap).
enum class SampleState : int8_t { kOut = 0, kIn = 1, kUndefined = -1 };

// Samples [on, off) inside; clean_on where the sample before `on` is a defined kOut (the stretch
// starts at a real edge, not at the first sample or after a gap), clean_off where `off` is.
struct Stretch {
  size_t on = 0, off = 0;
  bool clean_on = false, clean_off = false;
};

// The stretches of `state` on `time` (increasing): a spell outside (or undefined) shorter than
// min_flight s does not end a stretch; then stretches shorter than min_contact s are dropped
// (a stretch that runs to the end lasts until the last sample).
std::vector<Stretch> stretches(const std::vector<SampleState>& state, const double* time, double min_contact,
                               double min_flight);

// A plate's unloaded level: the median of the finite samples in the densest window `width` wide
// (NaN with none); and +1 where the samples more than `threshold` from `level` lie above it more
// than below (summed distance), else -1 (detect_contacts, plates.cpp).
double resting_level(const double* v, size_t n, double width);
int load_sign(const double* v, size_t n, double level, double threshold);
// resting_level of at most 65,536 samples evenly strided through v.
double unloaded_level(const double* v, size_t n, double width);
// The quiet window [first, last): the longest run of samples within `band` of `level`, less a
// tenth at each end (where a load begins or ends); false where there is none.
bool quiet_window(const double* v, size_t n, double level, double band, size_t* first, size_t* last);
// The level a plate rests at, as its baseline is taken (plates.h): the mean of v's finite samples
// over the quiet window about unloaded_level(v, n, band); that level where there is no window.
double baseline_level(const double* v, size_t n, double band);

}  // namespace sixdof::analysis
