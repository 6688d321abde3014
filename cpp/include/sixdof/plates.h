// Force-plate analysis (issue 28): each plate's baseline (every force and moment channel's mean
// over a quiet window), its contacts (stretches of vertical load above a threshold, with the
// events' minimum durations) and per contact the figures a lab reports: start, end, duration,
// peak vertical force (N and body weights), impulse, time to peak, average and instantaneous
// loading rate between 20 % and 80 % of the first peak; the free moment about the vertical at
// the centre of pressure; the resultant of several plates (force and COP) as a series.
//
// Signs, once: the vertical load is the baseline-corrected Force_Z with the sign that makes a
// foot's load positive (found from the data, as the events do: QTM's local plate axes have z down
// and read a load positive, lab axes z up read it negative, since both give the force on the
// plate). The free moment and the resultant are the plate's reaction on the foot, in the lab:
// Tz about the upward vertical, positive anticlockwise seen from above; the resultant's force
// points up under a load.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sixdof/capture.h"
#include "sixdof/events.h"

namespace sixdof::analysis {

// Standard gravity (m/s²): a mass in kg times this is its weight in N.
constexpr double kGravity = 9.80665;

// One plate's columns on its time base; arrays borrowed, null where the file has no such column.
struct PlateColumns {
  std::string name;
  bool local = true;        // the columns are in the plate's own axes (else the lab's)
  CopFrame frame;           // the plate's axes and centre in the lab (cop_frame)
  std::array<const double*, 3> force{{nullptr, nullptr, nullptr}};   // N
  std::array<const double*, 3> moment{{nullptr, nullptr, nullptr}};  // N·m
  std::array<const double*, 3> cop{{nullptr, nullptr, nullptr}};     // mm
  const double* time = nullptr;  // s, increasing
  size_t samples = 0;
};
// The columns of plate `index` of a force capture (its channels and time borrowed).
PlateColumns plate_columns(const Capture& capture, size_t index = 0);

struct PlateOptions {
  double threshold = 20;      // N of vertical load above the baseline
  double min_contact = 0.05;  // s, as ContactOptions
  double min_flight = 0.05;   // s
  double min_peak = 100;      // N: a contact's load reaches this at its peak
  // The quiet window [from, to) in s; NaN: found (the longest stretch within 20 N, or the
  // threshold where lower, of the level the plate sits at most, the median of the densest window
  // that wide as events.h's unloaded level; less a tenth at each end).
  double baseline_from = std::numeric_limits<double>::quiet_NaN();
  double baseline_to = std::numeric_limits<double>::quiet_NaN();
  // The body weight in N (kGravity times a mass, or standing_weight()); NaN: figures in N only.
  double weight = std::numeric_limits<double>::quiet_NaN();
};

struct PlateBaseline {
  std::array<double, 3> force{}, moment{};  // each channel's mean over the window (NaN: no column)
  size_t first = 0, last = 0;               // samples [first, last)
  double from = 0, to = 0;                  // s: time[first], time[last - 1]
  bool found = false;                       // found automatically (else given)
};

struct ContactFigures {
  size_t on = 0, off = 0;    // samples [on, off) above the threshold
  double start = 0, end = 0; // s: time[on], and time[off] (the first sample back below; the last sample if none)
  double duration = 0;       // s: end - start
  double peak = 0;           // N: the greatest vertical load
  double peak_bw = std::numeric_limits<double>::quiet_NaN();  // peak / weight
  double time_to_peak = 0;   // s from start
  double impulse = 0;        // N·s: trapezoid of the vertical load over samples on..off (start to end)
  // The first peak: the first sample of the contact that is a local maximum over 10 ms either
  // side (no sample there higher) and reaches a quarter of the peak; the peak itself where no
  // such sample comes before it (a forefoot strike has no impact peak).
  double first_peak = 0;        // N
  double first_peak_time = 0;   // s from start
  // Between the load's first rise through 20 % and through 80 % of the first peak (times
  // interpolated linearly between samples): average = 0.6 first_peak / (t80 - t20) (N/s);
  // instantaneous = the steepest rise between consecutive samples from the one before the 20 %
  // crossing to the one at the 80 % crossing (N/s), from the samples as the file has them.
  double loading_rate = 0, loading_rate_max = 0;
  double loading_rate_bw = std::numeric_limits<double>::quiet_NaN(), loading_rate_max_bw = std::numeric_limits<double>::quiet_NaN();  // BW/s
};

struct PlateAnalysis {
  std::string name;
  PlateBaseline baseline;
  int sign = 1;                          // vertical load = sign * (Force_Z - baseline.force[2])
  std::vector<ContactFigures> contacts;  // in time order
  double highest = 0;                    // N: the greatest vertical load anywhere
  std::vector<std::string> warnings;     // a short quiet window, ...
  std::string error;                     // a sentence where nothing could be found
};
// The baseline, the sign of a load, the contacts and their figures. `error` says what is wrong:
// no Force_Z column, no finite sample, a baseline window without samples, a threshold above every
// load (naming the highest), no contact that lasts and peaks enough.
PlateAnalysis analyse_plate(const PlateColumns& plate, const PlateOptions& options = {});

// The body weight (N) from a quiet-standing range [from, to) s: the sum over the plates of each
// one's mean vertical load there (the plates' analyses give baseline and sign); NaN with `error`
// where a plate has no sample in the range or the weight is not positive.
double standing_weight(const std::vector<PlateColumns>& plates, const std::vector<PlateAnalysis>& analyses, double from,
                       double to, std::string* error);

// The free moment Tz (N·m, one per sample; see the head of this file for its sign) about the
// vertical at the COP: from the baseline-corrected force and moment and the file's COP, Tz = Mz -
// (cx - ox) Fy + (cy - oy) Fx in the columns' axes, where o is the point the file's moments are
// taken about, found from the file itself (least squares over the samples loaded above the
// threshold and a tenth of the highest load, where the horizontal moments about the COP vanish:
// Mx = (cy - oy) Fz - (cz - oz) Fy, My = (cz - oz) Fx - (cx - ox) Fz; the running sample's plates
// take theirs about a corner, 15.9 mm below the top); NaN where the load is not above the threshold. `error` says which columns are
// missing: it needs Force_X/Y/Z, Moment_X/Y/Z and COP_X/Y/Z.
struct FreeMoment {
  std::vector<double> tz;                  // N·m
  std::array<double, 3> origin{};          // mm, in the columns' axes: where the moments are taken about
  double residual = 0;                     // N·m: the fit's RMS (0 where the COP follows from the moments)
  std::vector<std::string> warnings;
  std::string error;
};
FreeMoment free_moment(const PlateColumns& plate, const PlateAnalysis& analysis, const PlateOptions& options = {});

// The sum of the plates' reactions on the foot, baseline-corrected, in the lab (N), and its COP
// in the lab (mm): the plates' COPs weighted by their vertical loads, over the plates loaded
// above the threshold at that sample (NaN where none is). The plates share one time base.
struct Resultant {
  std::array<std::vector<double>, 3> force;  // N, lab x y z
  std::array<std::vector<double>, 2> cop;    // mm, lab x y
  std::string error;
};
Resultant resultant(const std::vector<PlateColumns>& plates, const std::vector<PlateAnalysis>& analyses,
                    const PlateOptions& options = {});

}  // namespace sixdof::analysis
