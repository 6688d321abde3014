// Force-plate analysis (plates.h): baseline, contacts and their figures, free moment, resultant.
// Contacts are the events' stretches (events_internal.h) of the baseline-corrected load.
#include "sixdof/plates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "events_internal.h"

namespace sixdof::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string number(double v, const char* format = "%.1f") {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

double column(const double* c, size_t k) { return c ? c[k] : kNaN; }

// The mean of the finite samples [first, last) of c; NaN with none (or no column).
double mean(const double* c, size_t first, size_t last) {
  if (!c) return kNaN;
  double sum = 0;
  size_t count = 0;
  for (size_t k = first; k < last; ++k) {
    if (std::isfinite(c[k])) sum += c[k], ++count;
  }
  return count ? sum / static_cast<double>(count) : kNaN;
}

// A plate's vertical load at a sample, sign * (Force_Z - its baseline), read off the column (an
// hour of samples is not copied for it).
struct Load {
  const double* fz;
  double sign, base;
  double operator[](size_t k) const { return sign * (fz[k] - base); }
};

// The first sample at or after `from` (before `to`) whose load reaches `level`, and the time the
// load crosses it, linear between that sample and the one before; false where none does.
bool rise_through(const Load& load, const double* time, size_t from, size_t to, double level, size_t* at,
                  double* t) {
  for (size_t k = from; k < to; ++k) {
    if (!(load[k] >= level)) continue;
    *at = k;
    if (k == 0 || !(load[k - 1] < level)) {
      *t = time[k];
    } else {
      const double f = (level - load[k - 1]) / (load[k] - load[k - 1]);
      *t = time[k - 1] + f * (time[k] - time[k - 1]);
    }
    return true;
  }
  return false;
}

void figures(const Load& load, const double* time, size_t n, double weight, ContactFigures* c) {
  const size_t end = c->off < n ? c->off : n - 1;
  c->start = time[c->on];
  c->end = time[end];
  c->duration = c->end - c->start;
  size_t peak = c->on;
  for (size_t k = c->on; k < c->off; ++k) {
    if (load[k] > load[peak]) peak = k;
  }
  c->peak = load[peak];
  c->time_to_peak = time[peak] - c->start;
  c->impulse = 0;
  for (size_t k = c->on; k < end; ++k) {
    if (std::isfinite(load[k]) && std::isfinite(load[k + 1])) c->impulse += 0.5 * (load[k] + load[k + 1]) * (time[k + 1] - time[k]);
  }
  // The first peak: a local maximum over 10 ms either side, reaching a quarter of the peak.
  size_t first = peak;
  for (size_t k = c->on; k < peak; ++k) {
    if (!(load[k] >= 0.25 * c->peak)) continue;
    bool highest = true;
    for (size_t j = k; highest && j-- > c->on && time[k] - time[j] <= 0.01;) highest = !(load[j] > load[k]);
    for (size_t j = k + 1; highest && j < c->off && time[j] - time[k] <= 0.01; ++j) highest = !(load[j] > load[k]);
    if (highest) {
      first = k;
      break;
    }
  }
  c->first_peak = load[first];
  c->first_peak_time = time[first] - c->start;
  size_t i20 = 0, i80 = 0;
  double t20 = 0, t80 = 0;
  c->loading_rate = c->loading_rate_max = kNaN;
  if (rise_through(load, time, c->on, first + 1, 0.2 * c->first_peak, &i20, &t20) &&
      rise_through(load, time, i20, first + 1, 0.8 * c->first_peak, &i80, &t80) && t80 > t20) {
    c->loading_rate = 0.6 * c->first_peak / (t80 - t20);
    double most = -std::numeric_limits<double>::infinity();
    for (size_t k = i20 > 0 ? i20 - 1 : 0; k < i80; ++k) most = std::max(most, (load[k + 1] - load[k]) / (time[k + 1] - time[k]));
    c->loading_rate_max = most;
  }
  if (weight > 0) {
    c->peak_bw = c->peak / weight;
    c->loading_rate_bw = c->loading_rate / weight;
    c->loading_rate_max_bw = c->loading_rate_max / weight;
  }
}

// +1 where the columns' z axis points up in the lab, -1 where down (QTM's local axes).
double up_of(const PlateColumns& plate) {
  if (!plate.local) return 1;
  if (!plate.frame.known) return -1;
  const auto& x = plate.frame.x;
  const auto& y = plate.frame.y;
  return x[0] * y[1] - x[1] * y[0] >= 0 ? 1 : -1;
}

// -1 where the columns give the force on the plate (a load reads down), +1 where the reaction.
double reaction_of(const PlateColumns& plate, const PlateAnalysis& a) { return a.sign * up_of(plate) < 0 ? -1 : 1; }

}  // namespace

PlateColumns plate_columns(const Capture& capture, size_t index) {
  PlateColumns p;
  if (index >= capture.force_plates.size()) return p;
  const ForcePlate& plate = capture.force_plates[index];
  p.name = plate.name.empty() ? "plate " + std::to_string(index + 1) : plate.name;
  p.local = plate.coordinates != PlateCoordinates::kLab;
  p.frame = cop_frame(plate);
  p.time = capture.time.data();
  p.samples = capture.time.size();
  const auto at = [&](int32_t i) {
    return i >= 0 && static_cast<size_t>(i) < capture.channels.size() && capture.channels[i].values.size() == p.samples
               ? capture.channels[i].values.data()
               : nullptr;
  };
  for (int k = 0; k < 3; ++k) {
    p.force[k] = at(plate.force[k]);
    p.moment[k] = at(plate.moment[k]);
    p.cop[k] = at(plate.cop[k]);
  }
  return p;
}

PlateAnalysis analyse_plate(const PlateColumns& plate, const PlateOptions& o) {
  PlateAnalysis a;
  a.name = plate.name;
  const std::string which = "The plate '" + plate.name + "'";
  const double* fz = plate.force[2];
  const size_t n = plate.samples;
  if (!fz) {
    a.error = which + " has no vertical force (Force_Z) column: its contacts, peaks, impulses and loading rates need it.";
    return a;
  }
  PlateBaseline& b = a.baseline;
  // Quiet is within 20 N of the unloaded level (a plate at rest stays within a few N), or
  // within the threshold where it is lower: a threshold above every load still finds the rest.
  const double quiet = std::min(o.threshold, 20.0);
  const double level = unloaded_level(fz, n, quiet);
  if (!std::isfinite(level)) {
    a.error = which + " has no force samples.";
    return a;
  }
  if (std::isfinite(o.baseline_from) || std::isfinite(o.baseline_to)) {
    const double from = std::isfinite(o.baseline_from) ? o.baseline_from : -std::numeric_limits<double>::infinity();
    const double to = std::isfinite(o.baseline_to) ? o.baseline_to : std::numeric_limits<double>::infinity();
    b.first = static_cast<size_t>(std::lower_bound(plate.time, plate.time + n, from) - plate.time);
    b.last = static_cast<size_t>(std::lower_bound(plate.time, plate.time + n, to) - plate.time);
    if (b.last <= b.first) {
      a.error = which + " has no sample in the baseline window " + number(from, "%g") + " to " + number(to, "%g") + " s.";
      return a;
    }
  } else if (!quiet_window(fz, n, level, quiet, &b.first, &b.last)) {
    a.error = which + " has no quiet stretch to take a baseline from.";
    return a;
  } else {
    b.found = true;
  }
  b.from = plate.time[b.first];
  b.to = plate.time[b.last - 1];
  for (int k = 0; k < 3; ++k) {
    b.force[k] = mean(plate.force[k], b.first, b.last);
    b.moment[k] = mean(plate.moment[k], b.first, b.last);
  }
  if (b.found && b.to - b.from < 0.05) {
    a.warnings.push_back(which + ": its quietest stretch lasts only " + number(b.to - b.from, "%.3f") +
                         " s, so its baseline may hold part of a load; give a quiet window.");
  }
  a.sign = load_sign(fz, n, b.force[2], quiet);
  const Load load{fz, static_cast<double>(a.sign), b.force[2]};
  std::vector<SampleState> state;
  state.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    const double l = load[k];
    if (l > a.highest) a.highest = l;
    state.push_back(l > o.threshold ? SampleState::kIn : SampleState::kOut);
  }
  if (!(a.highest > o.threshold)) {
    a.error = which + ": no sample rises more than the threshold of " + number(o.threshold, "%g") + " N above its baseline (" +
              number(b.force[2]) + " N); the highest load is " + number(a.highest) + " N, so a threshold below that finds contacts.";
    return a;
  }
  for (const Stretch& s : stretches(state, plate.time, o.min_contact, o.min_flight)) {
    ContactFigures c;
    c.on = s.on;
    c.off = s.off;
    figures(load, plate.time, n, o.weight, &c);
    if (c.peak >= o.min_peak) a.contacts.push_back(c);
  }
  if (a.contacts.empty()) {
    a.error = which + ": no load exceeds the threshold of " + number(o.threshold, "%g") + " N above its baseline for " +
              number(o.min_contact, "%g") + " s or more and peaks at " + number(o.min_peak, "%g") + " N or more (the highest is " +
              number(a.highest) + " N).";
  }
  return a;
}

double standing_weight(const std::vector<PlateColumns>& plates, const std::vector<PlateAnalysis>& analyses, double from,
                       double to, std::string* error) {
  double weight = 0;
  for (size_t i = 0; i < plates.size() && i < analyses.size(); ++i) {
    const PlateColumns& p = plates[i];
    if (!p.force[2] || analyses[i].baseline.last <= analyses[i].baseline.first) continue;  // no force, or no baseline
    const size_t first = static_cast<size_t>(std::lower_bound(p.time, p.time + p.samples, from) - p.time);
    const size_t last = static_cast<size_t>(std::lower_bound(p.time, p.time + p.samples, to) - p.time);
    const double m = mean(p.force[2], first, last);
    if (!std::isfinite(m)) {
      if (error) *error = "The plate '" + p.name + "' has no sample in the standing range " + number(from, "%g") + " to " + number(to, "%g") + " s.";
      return kNaN;
    }
    weight += analyses[i].sign * (m - analyses[i].baseline.force[2]);
  }
  if (!(weight > 0)) {
    if (error) *error = "The plates carry no weight in the standing range " + number(from, "%g") + " to " + number(to, "%g") + " s.";
    return kNaN;
  }
  return weight;
}

FreeMoment free_moment(const PlateColumns& plate, const PlateAnalysis& a, const PlateOptions& o) {
  FreeMoment out;
  std::string missing;
  const char* names[3][3] = {{"Force_X", "Force_Y", "Force_Z"}, {"Moment_X", "Moment_Y", "Moment_Z"}, {"COP_X", "COP_Y", "COP_Z"}};
  const std::array<const double*, 3>* cols[3] = {&plate.force, &plate.moment, &plate.cop};
  for (int g = 0; g < 3; ++g) {
    for (int k = 0; k < 3; ++k) {
      if (!(*cols[g])[k]) missing += (missing.empty() ? "" : ", ") + std::string(names[g][k]);
    }
  }
  if (!missing.empty()) {
    out.error = "The plate '" + plate.name + "' has no " + missing +
                " column: the free moment needs the force, moment and COP columns (contacts, peaks, impulses and loading rates "
                "need only Force_Z).";
    return out;
  }
  if (a.baseline.last <= a.baseline.first) {  // analyse_plate found no baseline: its error says why
    out.error = a.error;
    return out;
  }
  const size_t n = plate.samples;
  const PlateBaseline& b = a.baseline;
  const auto F = [&](int k, size_t i) { return plate.force[k][i] - b.force[k]; };
  const auto M = [&](int k, size_t i) { return plate.moment[k][i] - b.moment[k]; };
  const auto C = [&](int k, size_t i) { return plate.cop[k][i] / 1000; };  // m
  // Least squares for o from the file's own columns (not zeroed: its COP was found from them):
  // Mx - cy Fz + cz Fy = -oy Fz + oz Fy; My - cz Fx + cx Fz = ox Fz - oz Fx.
  double A[3][3] = {}, r[3] = {};
  size_t used = 0;
  const auto loaded = [&](size_t i) { return a.sign * (plate.force[2][i] - b.force[2]) > o.threshold; };
  // A low load's COP is the file's least sure (QTM puts it at the plate's centre below its own
  // threshold): the fit takes the samples above a tenth of the plate's highest load too.
  const double fit_above = std::max(o.threshold, 0.1 * a.highest);
  const auto fitted = [&](size_t i) { return a.sign * (plate.force[2][i] - b.force[2]) > fit_above; };
  for (size_t i = 0; i < n; ++i) {
    const double fx = plate.force[0][i], fy = plate.force[1][i], fz = plate.force[2][i];
    const double mx = plate.moment[0][i], my = plate.moment[1][i];
    const double cx = C(0, i), cy = C(1, i), cz = C(2, i);
    if (!fitted(i) || !std::isfinite(fx + fy + fz + mx + my + cx + cy + cz)) continue;
    const double rows[2][3] = {{0, -fz, fy}, {fz, 0, -fx}};
    const double rhs[2] = {mx - cy * fz + cz * fy, my - cz * fx + cx * fz};
    for (int e = 0; e < 2; ++e) {
      for (int p = 0; p < 3; ++p) {
        r[p] += rows[e][p] * rhs[e];
        for (int q = 0; q < 3; ++q) A[p][q] += rows[e][p] * rows[e][q];
      }
    }
    ++used;
  }
  std::array<double, 3> origin{0, 0, 0};
  const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                     A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  const double scale = A[0][0] * A[1][1] * std::max(A[2][2], 1e-300);
  if (used >= 3 && std::fabs(det) > 1e-9 * scale) {  // Cramer's rule
    for (int p = 0; p < 3; ++p) {
      double m[3][3];
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m[i][j] = j == p ? r[i] : A[i][j];
      }
      origin[p] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                   m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) / det;
    }
  } else if (used && A[0][0] > 0 && A[1][1] > 0) {  // no horizontal force: oz does not matter, nor is it found
    origin[0] = r[0] / A[0][0];
    origin[1] = r[1] / A[1][1];
  } else {
    out.warnings.push_back("The plate '" + plate.name + "' is never loaded: its free moment is undefined throughout.");
  }
  double sq = 0;
  for (size_t i = 0; i < n; ++i) {
    const double fx = plate.force[0][i], fy = plate.force[1][i], fz = plate.force[2][i];
    const double cx = C(0, i), cy = C(1, i), cz = C(2, i);
    if (!fitted(i) || !std::isfinite(fx + fy + fz + plate.moment[0][i] + plate.moment[1][i] + cx + cy + cz)) continue;
    const double ex = plate.moment[0][i] - ((cy - origin[1]) * fz - (cz - origin[2]) * fy);
    const double ey = plate.moment[1][i] - ((cz - origin[2]) * fx - (cx - origin[0]) * fz);
    sq += ex * ex + ey * ey;
  }
  out.residual = used ? std::sqrt(sq / static_cast<double>(2 * used)) : 0;
  if (out.residual > 1) {
    out.warnings.push_back("The plate '" + plate.name + "': its COP does not follow from its moments about one point (" +
                           number(out.residual, "%.2f") + " N\u00b7m RMS): the free moment is approximate.");
  }
  const double turn = reaction_of(plate, a) * up_of(plate);
  out.tz.assign(n, kNaN);
  for (size_t i = 0; i < n; ++i) {
    if (!loaded(i)) continue;
    out.tz[i] = turn * (M(2, i) - (C(0, i) - origin[0]) * F(1, i) + (C(1, i) - origin[1]) * F(0, i));
  }
  for (double& v : origin) v *= 1000;
  out.origin = origin;
  return out;
}

Resultant resultant(const std::vector<PlateColumns>& plates, const std::vector<PlateAnalysis>& analyses, const PlateOptions& o) {
  Resultant out;
  if (plates.empty() || analyses.size() != plates.size()) {
    out.error = "The resultant needs at least one plate.";
    return out;
  }
  const size_t n = plates[0].samples;
  for (const PlateColumns& p : plates) {
    if (p.samples != n) {
      out.error = "The plates '" + plates[0].name + "' and '" + p.name + "' do not share one time base (" + std::to_string(n) +
                  " and " + std::to_string(p.samples) + " samples).";
      return out;
    }
    if (!p.force[0] || !p.force[1] || !p.force[2]) {
      out.error = "The plate '" + p.name + "' lacks a Force_X, _Y or _Z column: the resultant needs all three.";
      return out;
    }
    if (p.local && !p.frame.known) {
      out.error = "The plate '" + p.name + "' is in its own axes, and its corners do not give them: the resultant needs them.";
      return out;
    }
  }
  for (auto& f : out.force) f.assign(n, 0);
  for (auto& c : out.cop) c.assign(n, 0);
  std::vector<double> weight(n, 0);
  for (size_t i = 0; i < plates.size(); ++i) {
    const PlateColumns& p = plates[i];
    const PlateAnalysis& a = analyses[i];
    const double s = reaction_of(p, a);
    const CopFrame& fr = p.frame;
    // The columns' axes in the lab: x, y and z = x × y (identity for lab data).
    std::array<std::array<double, 3>, 3> axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    if (p.local) {
      axes[0] = fr.x;
      axes[1] = fr.y;
      axes[2] = {fr.x[1] * fr.y[2] - fr.x[2] * fr.y[1], fr.x[2] * fr.y[0] - fr.x[0] * fr.y[2], fr.x[0] * fr.y[1] - fr.x[1] * fr.y[0]};
    }
    for (size_t k = 0; k < n; ++k) {
      double f[3];
      for (int j = 0; j < 3; ++j) f[j] = s * (p.force[j][k] - a.baseline.force[j]);
      for (int j = 0; j < 3; ++j) out.force[j][k] += axes[0][j] * f[0] + axes[1][j] * f[1] + axes[2][j] * f[2];
      const double load = a.sign * (p.force[2][k] - a.baseline.force[2]);
      if (!(load > o.threshold)) continue;
      const double u = column(p.cop[0], k), v = column(p.cop[1], k);
      const double x = p.local ? fr.origin[0] + fr.x[0] * u + fr.y[0] * v : u;
      const double y = p.local ? fr.origin[1] + fr.x[1] * u + fr.y[1] * v : v;
      out.cop[0][k] += load * x;
      out.cop[1][k] += load * y;
      weight[k] += load;
    }
  }
  for (size_t k = 0; k < n; ++k) {
    for (auto& c : out.cop) c[k] = weight[k] > 0 ? c[k] / weight[k] : kNaN;
  }
  return out;
}

}  // namespace sixdof::analysis
