// Relative pose, the zero-lag Butterworth filter, velocity and acceleration by central
// differences on the real time base, distance and angle (angular velocity: angular_velocity.cpp).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <new>
#include <string>
#include <vector>

#include "analysis_internal.h"
#include "pairs.h"
#include "sixdof/analysis.h"

namespace sixdof::analysis {

namespace {

bool point_ok(const PointRef& p, size_t k) {
  return (!p.tracked || p.tracked[k]) && std::isfinite(p.x[k]) && std::isfinite(p.y[k]) && std::isfinite(p.z[k]);
}

// Arrays of `frames` elements, not yet written: every caller writes each element once (the
// first touch of fresh pages is the cost that counts at a million frames).
void unwritten(Array<double>& a, size_t frames) {
  if (!a.try_reserve(frames)) throw std::bad_alloc();
  a.set_size(frames);
}

void unwritten3(Vector3Series& s, size_t frames) {
  for (auto& a : s.v) unwritten(a, frames);
}

Vector3Series nan_series(size_t frames) {
  Vector3Series s;
  unwritten3(s, frames);
  for (auto& a : s.v) std::fill(a.begin(), a.end(), kNaN);
  return s;
}

// The median step of the time base over consecutive increasing finite times; 0 if none.
double median_step(const double* time, size_t frames) {
  std::vector<double> dt;
  dt.reserve(frames);
  for (size_t k = 1; k < frames; ++k) {
    const double d = time[k] - time[k - 1];
    if (std::isfinite(d) && d > 0) dt.push_back(d);
  }
  if (dt.empty()) return 0;
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  return dt[dt.size() / 2];
}

std::string hz(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The low-pass for options.cutoff at options.fs, or at the rate of the median step of `time`,
// and its padding (filter_pad).
bool design_filter(const KinematicsOptions& options, const double* time, size_t frames, Biquad* bq,
                   size_t* pad, std::vector<std::string>* warnings) {
  const double fs = options.fs > 0 ? options.fs : sampling_rate(time, frames);
  if (butterworth_lowpass(options.cutoff, fs, bq)) {
    *pad = filter_pad(options.cutoff, fs);
    return true;
  }
  warnings->push_back("The cutoff " + hz(options.cutoff) + " Hz is not between 0 and half the sampling rate (" +
                      hz(fs / 2) + " Hz): nothing was filtered.");
  return false;
}

}  // namespace

double sampling_rate(const double* time, size_t frames) {
  const double step = median_step(time, frames);
  return step > 0 ? 1 / step : 0;
}

bool grid_time(const double* time, size_t frames, double fs, std::vector<double>* out) {
  if (!(fs > 0) || !std::isfinite(fs)) return false;
  size_t first = 0;
  while (first < frames && !std::isfinite(time[first])) ++first;
  if (first == frames) return false;
  const double t0 = time[first];
  // j rounded to a whole by adding and taking away 1.5 * 2^52 (past 2^51 periods the distance
  // comes out 0 or 1: the grid, or the column as it is), not by std::nearbyint, a libm call on
  // x86-64: the check took 5 ms a million frames with it, 1.4 natively without.
  constexpr double kRound = 6755399441055744.0;
  const auto whole = [&](double t) { return ((t - t0) * fs + kRound) - kRound; };
  // The largest distance from the grid, in periods, in one pass.
  double off = 0;
  for (size_t k = first; k < frames; ++k) {
    const double d = std::abs((time[k] - t0) * fs - whole(time[k]));
    off = d > off ? d : off;  // NaN (an untracked time) compares false: skipped
  }
  if (!(off <= 0.01) || off <= 1e-9) return false;
  out->resize(frames);
  for (size_t k = 0; k < frames; ++k) (*out)[k] = std::isfinite(time[k]) ? t0 + whole(time[k]) / fs : time[k];
  return true;
}

PointRef point_of(const Body& b) { return {b.x.data(), b.y.data(), b.z.data(), b.tracked.data()}; }
PointRef point_of(const Marker& m) { return {m.x.data(), m.y.data(), m.z.data(), m.tracked.data()}; }

RelativePose relative_pose(const Body& a, const Body& b, double max_deviation) {
  const size_t frames = std::min(a.tracked.size(), b.tracked.size());
  RelativePose out;
  out.position = nan_series(frames);
  Rotations& r = out.rotation;
  r.matrix.resize(9 * frames);
  std::fill(r.matrix.begin(), r.matrix.end(), kNaN);
  r.deviation.resize(frames);
  std::fill(r.deviation.begin(), r.deviation.end(), kNaN);
  r.valid.resize(frames);
  const PointRef pa = point_of(a), pb = point_of(b);
  for (size_t k = 0; k < frames; ++k) {
    if (!point_ok(pa, k) || !point_ok(pb, k)) continue;
    const Projection ra = project_rotation(a.rotation.data() + 9 * k, max_deviation);
    const Projection rb = project_rotation(b.rotation.data() + 9 * k, max_deviation);
    if (!ra.valid || !rb.valid) {
      ++r.degenerate;
      continue;
    }
    const Eigen::Map<const Eigen::Matrix3d> ma(ra.r.data()), mb(rb.r.data());
    Eigen::Map<Eigen::Matrix3d>(r.matrix.data() + 9 * k) = ma.transpose() * mb;
    const Eigen::Vector3d p = ma.transpose() * Eigen::Vector3d(pb.x[k] - pa.x[k], pb.y[k] - pa.y[k], pb.z[k] - pa.z[k]);
    for (int i = 0; i < 3; ++i) out.position.v[i][k] = p[i];
    r.deviation[k] = std::max(ra.deviation, rb.deviation);
    r.valid[k] = 1;
  }
  return out;
}

bool butterworth_lowpass(double cutoff, double fs, Biquad* out) {
  if (!std::isfinite(cutoff) || !std::isfinite(fs) || !(cutoff > 0) || !(cutoff < fs / 2)) return false;
  // Bilinear transform of s^2 + sqrt(2) s + 1 with the cutoff prewarped, as scipy's butter.
  const double k = std::tan(kPi * cutoff / fs);
  const double k2 = k * k, r2 = std::sqrt(2.0);
  const double norm = 1 / (1 + r2 * k + k2);
  out->b0 = k2 * norm;
  out->b1 = 2 * out->b0;
  out->b2 = out->b0;
  out->a1 = 2 * (k2 - 1) * norm;
  out->a2 = (1 - r2 * k + k2) * norm;
  return true;
}

size_t filter_pad(double cutoff, double fs) {
  const double periods = 2 * fs / cutoff;  // filtfilt takes at most the stretch's length - 1
  return periods > kFiltfiltPad ? static_cast<size_t>(std::ceil(std::min(periods, 1e9))) : kFiltfiltPad;
}

bool filtfilt(const Biquad& f, double* x, size_t n, size_t padding) {
  if (n <= kFiltfiltPad) return false;
  const size_t pad = std::min(std::max(padding, size_t{1}), n - 1);
  // scipy's odd extension by `pad` samples at each end, kept apart so that x is filtered in
  // place: left, x, right forward; then right, x backward (the left pad's output is dropped).
  std::vector<double> ends(2 * pad);
  double* const left = ends.data();
  double* const right = left + pad;
  for (size_t i = 0; i < pad; ++i) {
    left[i] = 2 * x[0] - x[pad - i];
    right[i] = 2 * x[n - 1] - x[n - 2 - i];
  }
  // The steady state of a unit step (scipy's sosfilt_zi), scaled by the first sample.
  const double c0 = f.b1 - f.a1 * f.b0, c1 = f.b2 - f.a2 * f.b0;
  const double zi0 = (c0 + c1) / (1 + f.a1 + f.a2);
  const double zi1 = c1 - f.a2 * zi0;
  double z0 = zi0 * left[0], z1 = zi1 * left[0];
  biquad_pass(f, left, pad, false, z0, z1);
  biquad_pass(f, x, n, false, z0, z1);
  biquad_pass(f, right, pad, false, z0, z1);
  z0 = zi0 * right[pad - 1];
  z1 = zi1 * right[pad - 1];
  biquad_pass(f, right, pad, true, z0, z1);
  biquad_pass(f, x, n, true, z0, z1);
  return true;
}

StretchFilter lowpass_stretches(double* const* series, size_t count, size_t frames, double cutoff, double fs) {
  StretchFilter out;
  Biquad bq;
  if (!butterworth_lowpass(cutoff, fs, &bq)) return out;
  out.ok = true;
  const size_t pad = filter_pad(cutoff, fs);
  const auto defined = [&](size_t k) {
    for (size_t c = 0; c < count; ++c) {
      if (!std::isfinite(series[c][k])) return false;
    }
    return true;
  };
  for (size_t k = 0; k < frames;) {
    if (!defined(k)) {
      ++k;
      continue;
    }
    size_t end = k + 1;
    while (end < frames && defined(end)) ++end;
    if (end - k > kFiltfiltPad) {
      for (size_t c = 0; c < count; ++c) filtfilt(bq, series[c] + k, end - k, pad);
      out.longest = std::max(out.longest, end - k);
    } else {
      ++out.short_stretches;
    }
    k = end;
  }
  return out;
}

Kinematics kinematics(const PointRef& p, const double* time, size_t frames, const KinematicsOptions& options,
                      bool want_acceleration) {
  Kinematics out;
  kinematics(p, time, frames, options, want_acceleration, &out);
  return out;
}

namespace {

// Three-point derivatives on the real steps over frames i0..i1-1 (each with both neighbours in
// the stretch): exact for quadratics; with equal steps v is (p+ - p-) / 2h and a is
// (p+ - 2p + p-) / h^2. A frame's h2 and d2 are the next frame's h1 and d1 (the same operations
// on the same operands), so each is computed once. kOut: KinematicsOutput bits.
template <unsigned kOut>
void differences_one(const double* const q[3], const double* time, size_t i0, size_t i1, Kinematics* out) {
  double* v[3] = {out->velocity.v[0].data(), out->velocity.v[1].data(), out->velocity.v[2].data()};
  double* a[3] = {out->acceleration.v[0].data(), out->acceleration.v[1].data(), out->acceleration.v[2].data()};
  double* speed = out->speed.data();
  double h1 = time[i0] - time[i0 - 1];
  const double r1 = 1 / h1;
  double d1[3];
  for (int c = 0; c < 3; ++c) d1[c] = (q[c][i0] - q[c][i0 - 1]) * r1;
  for (size_t i = i0; i < i1; ++i) {
    const double h2 = time[i + 1] - time[i], h = h1 + h2;
    const double r2 = 1 / h2, rh = 1 / h;
    double s2 = 0;
    for (int c = 0; c < 3; ++c) {
      const double d2 = (q[c][i + 1] - q[c][i]) * r2;
      const double vc = (h2 * d1[c] + h1 * d2) * rh;
      if (kOut & kVelocity) v[c][i] = finite_or_nan(vc);
      if (kOut & kSpeed) s2 += vc * vc;
      if (kOut & kAcceleration) a[c][i] = finite_or_nan(2 * (d2 - d1[c]) * rh);
      d1[c] = d2;
    }
    if (kOut & kSpeed) speed[i] = finite_or_nan(std::sqrt(s2));
    h1 = h2;
  }
}

// The same two frames at a time (without the carry), the last odd frame by differences_one.
template <unsigned kOut>
void differences(const double* const q[3], const double* time, size_t i0, size_t i1, Kinematics* out) {
  double* v[3] = {out->velocity.v[0].data(), out->velocity.v[1].data(), out->velocity.v[2].data()};
  double* a[3] = {out->acceleration.v[0].data(), out->acceleration.v[1].data(), out->acceleration.v[2].data()};
  size_t i = i0;
  for (; i + 1 < i1; i += 2) {
    const F2 t0 = load2(time + i);
    const F2 h1 = t0 - load2(time + i - 1), h2 = load2(time + i + 1) - t0, h = h1 + h2;
    const F2 r1 = 1 / h1, r2 = 1 / h2, rh = 1 / h;
    F2 s2 = {0, 0};
    for (int c = 0; c < 3; ++c) {
      const F2 p0 = load2(q[c] + i);
      const F2 d1 = (p0 - load2(q[c] + i - 1)) * r1, d2 = (load2(q[c] + i + 1) - p0) * r2;
      const F2 vc = (h2 * d1 + h1 * d2) * rh;
      if (kOut & kVelocity) store2(v[c] + i, finite_or_nan2(vc));
      if (kOut & kSpeed) s2 += vc * vc;
      if (kOut & kAcceleration) store2(a[c] + i, finite_or_nan2(2 * (d2 - d1) * rh));
    }
    if (kOut & kSpeed) store2(out->speed.data() + i, finite_or_nan2(F2{std::sqrt(s2[0]), std::sqrt(s2[1])}));
  }
  if (i < i1) differences_one<kOut>(q, time, i, i1, out);
}

using Differences = void (*)(const double* const[3], const double*, size_t, size_t, Kinematics*);
constexpr Differences kDifferences[8] = {differences<0>, differences<1>, differences<2>, differences<3>,
                                         differences<4>, differences<5>, differences<6>, differences<7>};

}  // namespace

void kinematics(const PointRef& p, const double* time, size_t frames, const KinematicsOptions& options,
                bool want_acceleration, Kinematics* result) {
  Kinematics& out = *result;
  out.short_stretches = 0;
  out.filter_ok = true;
  out.warnings.clear();
  const unsigned outputs = options.outputs & kAllKinematics & (want_acceleration ? kAllKinematics : ~unsigned(kAcceleration));
  const bool want_v = outputs & kVelocity, want_s = outputs & kSpeed, want_a = outputs & kAcceleration;
  auto size3 = [&](Vector3Series& s, bool want) {
    if (want) unwritten3(s, frames);
    else for (auto& a : s.v) a.clear();
  };
  size3(out.velocity, want_v);
  size3(out.acceleration, want_a);
  if (want_s) unwritten(out.speed, frames);
  else out.speed.clear();
  auto undefined = [&](size_t i) {
    for (int c = 0; c < 3; ++c) {
      if (want_v) out.velocity.v[c][i] = kNaN;
      if (want_a) out.acceleration.v[c][i] = kNaN;
    }
    if (want_s) out.speed[i] = kNaN;
  };

  // Filtered coordinates where asked (new arrays); else the capture's own.
  const double* src[3] = {p.x, p.y, p.z};
  std::array<Array<double>, 3>& filtered = out.position;
  Biquad bq{};
  size_t pad = kFiltfiltPad;
  const bool filter = options.cutoff > 0;
  if (filter) out.filter_ok = design_filter(options, time, frames, &bq, &pad, &out.warnings);
  for (int c = 0; c < 3; ++c) {
    if (filter && out.filter_ok) {
      unwritten(filtered[c], frames);
      std::copy(src[c], src[c] + frames, filtered[c].begin());
    } else {
      filtered[c].clear();
    }
  }

  // Stretches: consecutive defined frames with strictly increasing finite time.
  const Differences differences_of = kDifferences[outputs];
  double longest_filtered = 0;  // s, the longest stretch filtered
  size_t k = 0;
  while (k < frames) {
    if (!point_ok(p, k) || !std::isfinite(time[k])) {
      undefined(k++);
      continue;
    }
    size_t end = k + 1;
    while (end < frames && point_ok(p, end) && std::isfinite(time[end]) && time[end] > time[end - 1]) ++end;
    const size_t n = end - k;
    undefined(k);  // a stretch's first and last frames have one neighbour only
    undefined(end - 1);
    const double* q[3] = {src[0], src[1], src[2]};
    if (filter && out.filter_ok) {
      if (n > kFiltfiltPad) {
        for (int c = 0; c < 3; ++c) filtfilt(bq, filtered[c].data() + k, n, pad);
        longest_filtered = std::max(longest_filtered, time[end - 1] - time[k]);
      } else {
        ++out.short_stretches;
      }
      for (int c = 0; c < 3; ++c) q[c] = filtered[c].data();
    }
    if (n > 2) differences_of(q, time, k + 1, end - 1, &out);
    k = end;
  }
  // Under one period of the cutoff in the longest stretch, what passes is little but its trend
  // (a near-constant line), so the result carries a warning saying so.
  if (longest_filtered > 0 && options.cutoff * longest_filtered < 1) {
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.3g", longest_filtered);
    out.warnings.push_back("The cutoff " + hz(options.cutoff) + " Hz is below one cycle over the longest tracked stretch (" +
                           secs + " s): the filter leaves little but each stretch's trend.");
  }
  if (out.short_stretches) {
    out.warnings.push_back(std::to_string(out.short_stretches) + " tracked stretch" +
                           (out.short_stretches == 1 ? " is" : "es are") + " at most " +
                           std::to_string(kFiltfiltPad) + " frames long, too short for the filter: left unfiltered.");
  }
}

Array<double> distance(const PointRef& p, const PointRef& q, size_t frames) {
  Array<double> out(frames);
  for (size_t k = 0; k < frames; ++k) {
    out[k] = point_ok(p, k) && point_ok(q, k)
                 ? std::sqrt((p.x[k] - q.x[k]) * (p.x[k] - q.x[k]) + (p.y[k] - q.y[k]) * (p.y[k] - q.y[k]) +
                             (p.z[k] - q.z[k]) * (p.z[k] - q.z[k]))
                 : kNaN;
    if (!std::isfinite(out[k])) out[k] = kNaN;
  }
  return out;
}

Array<double> angle3(const PointRef& p, const PointRef& q, const PointRef& r, size_t frames) {
  Array<double> out(frames);
  for (size_t k = 0; k < frames; ++k) {
    out[k] = kNaN;
    if (!point_ok(p, k) || !point_ok(q, k) || !point_ok(r, k)) continue;
    const Eigen::Vector3d u(p.x[k] - q.x[k], p.y[k] - q.y[k], p.z[k] - q.z[k]);
    const Eigen::Vector3d v(r.x[k] - q.x[k], r.y[k] - q.y[k], r.z[k] - q.z[k]);
    const double nu = u.norm(), nv = v.norm();
    if (!(nu > 0) || !(nv > 0) || !std::isfinite(nu) || !std::isfinite(nv)) continue;
    // atan2 of the scaled vectors: accurate at 0 and 180 degrees, where acos is not.
    const Eigen::Vector3d a = u / nu, b = v / nv;
    out[k] = std::atan2(a.cross(b).norm(), a.dot(b)) * kDeg;
  }
  return out;
}

}  // namespace sixdof::analysis
