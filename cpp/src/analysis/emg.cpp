// EMG (emg.h): the processing chain (mean, band-pass, rectification, envelope or RMS,
// normalisation), onsets from the envelope, and Welch's power spectrum.
#include "sixdof/emg.h"

#include <algorithm>
#include <cctype>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <new>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "analysis_internal.h"
#include "sixdof/analysis.h"

namespace sixdof::analysis {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Two sections in cascade over x[0..n), sample by sample: the same operations on the same operands
// as biquad_pass() of one then the other (so the same numbers), but the second section's work on a
// sample overlaps the first's on the next, where one after the other each waits on its own chain
// of dependent operations. z: the two sections' states. Not inlined: clang 14 with wasm SIMD128
// (-O3, its SLP vectorizer) made a wrong band-pass of it inlined into filtfilt_sections (the SIMD
// module's envelope off SciPy's by 0.6 V; the scalar build and -fno-slp-vectorize were right),
// which tests/web/emg.test.js would show.
__attribute__((noinline)) void run2(const Section& f, const Section& g, double* x, size_t n, bool backward, double z[4]) {
  double f0 = z[0], f1 = z[1], g0 = z[2], g1 = z[3];
  for (size_t j = 0; j < n; ++j) {
    double& v = x[backward ? n - 1 - j : j];
    const double in = v;
    const double y = f.b0 * in + f0;
    f0 = f.b1 * in - f.a1 * y + f1;
    f1 = f.b2 * in - f.a2 * y;
    const double w = g.b0 * y + g0;
    g0 = g.b1 * y - g.a1 * w + g1;
    g1 = g.b2 * y - g.a2 * w;
    v = w;
  }
  z[0] = f0, z[1] = f1, z[2] = g0, z[3] = g1;
}

// Each section's steady state for a unit step into the cascade (scipy's sosfilt_zi): the step's
// steady state of the section (lfilter_zi) scaled by the DC gain of the sections before it.
std::vector<std::array<double, 2>> steady_states(const Section* s, size_t count) {
  std::vector<std::array<double, 2>> zi(count);
  double scale = 1;
  for (size_t i = 0; i < count; ++i) {
    const Section& f = s[i];
    const double c0 = f.b1 - f.a1 * f.b0, c1 = f.b2 - f.a2 * f.b0;
    const double z0 = (c0 + c1) / (1 + f.a1 + f.a2);
    zi[i] = {scale * z0, scale * (c1 - f.a2 * z0)};
    scale *= (f.b0 + f.b1 + f.b2) / (1 + f.a1 + f.a2);
  }
  return zi;
}

// Calls f(begin, end) for each stretch of finite samples of x[0..n).
template <class F>
void for_each_stretch(const double* x, size_t n, F&& f) {
  for (size_t k = 0; k < n;) {
    if (!std::isfinite(x[k])) {
      ++k;
      continue;
    }
    size_t end = k + 1;
    while (end < n && std::isfinite(x[end])) ++end;
    f(k, end);
    k = end;
  }
}

// Samples [begin, end) whose time lies in [from, to] (time increasing).
std::pair<size_t, size_t> time_range(const double* time, size_t n, double from, double to) {
  const size_t b = static_cast<size_t>(std::lower_bound(time, time + n, from) - time);
  const size_t e = static_cast<size_t>(std::upper_bound(time, time + n, to) - time);
  return {b, std::max(b, e)};
}

EmgResult failure(std::string code, std::string message) {
  EmgResult r;
  r.code = std::move(code);
  r.error = std::move(message);
  return r;
}

// The centred moving RMS of x into out: over the finite samples of [k - half, k + half]. The sum
// of squares slides (add the one entering, take off the one leaving) and is summed afresh every
// 1024 samples, so that rounding left by a burst does not grow into the quiet after it.
void moving_rms(const double* x, size_t n, size_t half, double* out) {
  const auto sq = [&](size_t i) { return std::isfinite(x[i]) ? x[i] * x[i] : 0.0; };
  const auto ok = [&](size_t i) { return std::isfinite(x[i]) ? size_t{1} : size_t{0}; };
  double sum = 0;
  size_t count = 0;
  for (size_t k = 0; k < n; ++k) {
    const size_t lo = k > half ? k - half : 0, hi = std::min(n - 1, k + half);
    if (k % 1024 == 0) {
      sum = 0;
      count = 0;
      for (size_t i = lo; i <= hi; ++i) sum += sq(i), count += ok(i);
    } else {
      if (k + half < n) sum += sq(hi), count += ok(hi);
      if (k > half) sum -= sq(lo - 1), count -= ok(lo - 1);
    }
    out[k] = std::isfinite(x[k]) && count ? std::sqrt(std::max(0.0, sum / static_cast<double>(count))) : kNaN;
  }
}

}  // namespace

const char* emg_signal_name(EmgSignal s) {
  switch (s) {
    case EmgSignal::kFiltered: return "filtered";
    case EmgSignal::kRectified: return "rectified";
    case EmgSignal::kEnvelope: return "envelope";
    case EmgSignal::kRms: return "rms";
  }
  return "envelope";
}

bool butterworth_bandpass(double low, double high, double fs, Section out[2]) {
  if (!std::isfinite(low) || !std::isfinite(high) || !std::isfinite(fs) || !(low > 0) || !(low < high) || !(high < fs / 2)) {
    return false;
  }
  using C = std::complex<double>;
  // scipy: the edges prewarped (fs normalised to 2), the analog prototype's poles
  // -exp(+-i pi / 4) moved to the band (lp2bp_zpk), then the bilinear transform (bilinear_zpk).
  const double w1 = 4 * std::tan(kPi * low / fs), w2 = 4 * std::tan(kPi * high / fs);
  const double bw = w2 - w1, wo2 = w1 * w2;
  const C proto(-std::sqrt(0.5), std::sqrt(0.5));
  const C lp = proto * (bw / 2);
  const C root = std::sqrt(lp * lp - wo2);
  const C analog[2] = {lp + root, lp - root};  // with their conjugates, the band-pass's 4 poles
  C denominator = 1;                           // prod (4 - p) over the 4 poles
  for (const C& p : analog) denominator *= (4.0 - p) * (4.0 - std::conj(p));
  const double gain = bw * bw * (16.0 / denominator).real();
  for (int i = 0; i < 2; ++i) {
    const C z = (4.0 + analog[i]) / (4.0 - analog[i]);
    // Zeros: the analog zeros at 0 go to z = 1, those at infinity to z = -1; one of each here.
    const double g = i == 0 ? gain : 1;
    out[i] = {g, 0, -g, -2 * z.real(), std::norm(z)};
  }
  return true;
}

bool filtfilt_sections(const Section* s, size_t count, double* x, size_t n, size_t padding) {
  if (n <= kFiltfiltPad) return false;
  const size_t pad = std::min(std::max(padding, size_t{1}), n - 1);
  // As filtfilt (kinematics.cpp): scipy's odd extensions kept apart, so x is filtered in place.
  std::vector<double> ends(2 * pad);
  double* const left = ends.data();
  double* const right = left + pad;
  for (size_t i = 0; i < pad; ++i) {
    left[i] = 2 * x[0] - x[pad - i];
    right[i] = 2 * x[n - 1] - x[n - 2 - i];
  }
  const std::vector<std::array<double, 2>> zi = steady_states(s, count);
  // Forward: each section over the whole extended signal in turn (the same numbers as sosfilt's
  // sample by sample: each section's operations on the same operands).
  const double first = left[0];
  if (count == 2) {  // the band-pass
    double z[4] = {zi[0][0] * first, zi[0][1] * first, zi[1][0] * first, zi[1][1] * first};
    run2(s[0], s[1], left, pad, false, z);
    run2(s[0], s[1], x, n, false, z);
    run2(s[0], s[1], right, pad, false, z);
    const double last = right[pad - 1];
    double w[4] = {zi[0][0] * last, zi[0][1] * last, zi[1][0] * last, zi[1][1] * last};
    run2(s[0], s[1], right, pad, true, w);
    run2(s[0], s[1], x, n, true, w);
    return true;
  }
  for (size_t i = 0; i < count; ++i) {
    double z0 = zi[i][0] * first, z1 = zi[i][1] * first;
    biquad_pass(s[i], left, pad, false, z0, z1);
    biquad_pass(s[i], x, n, false, z0, z1);
    biquad_pass(s[i], right, pad, false, z0, z1);
  }
  const double last = right[pad - 1];
  for (size_t i = 0; i < count; ++i) {
    double z0 = zi[i][0] * last, z1 = zi[i][1] * last;
    biquad_pass(s[i], right, pad, true, z0, z1);
    biquad_pass(s[i], x, n, true, z0, z1);
  }
  return true;
}

EmgResult emg_process(const double* x, const double* time, size_t n, double fs, const EmgOptions& o) {
  if (!(fs > 0) || !std::isfinite(fs)) {
    return failure("NO_RATE", "The channel has no sampling rate (no FREQUENCY key and no Time column with steps).");
  }
  const double nyquist = fs / 2;
  EmgResult out;
  out.high = o.high;
  if (o.band) {
    if (!(o.low > 0) || !(o.low < o.high)) {
      return failure("BAD_BAND", "The band-pass's low edge (" + num(o.low) + " Hz) must be above 0 and below its high edge (" +
                                     num(o.high) + " Hz).");
    }
    if (!(o.high < nyquist)) {
      if (o.high_given) {
        return failure("CUTOFF_TOO_HIGH", "The band-pass's high edge " + num(o.high) +
                                              " Hz must be below half the sampling rate (" + num(nyquist) + " Hz).");
      }
      out.high = 0.95 * nyquist;
      out.warnings.push_back("The band-pass's high edge " + num(o.high) + " Hz is not below half the sampling rate (" +
                             num(nyquist) + " Hz): it was lowered to " + num(out.high) + " Hz.");
      if (!(o.low < out.high)) {
        return failure("BAD_BAND", "The band-pass's low edge (" + num(o.low) + " Hz) must be below " + num(out.high) +
                                       " Hz, 0.95 of half the sampling rate.");
      }
    }
  }
  if (o.signal == EmgSignal::kEnvelope && o.cutoff > 0 && !(o.cutoff < nyquist)) {
    return failure("CUTOFF_TOO_HIGH", "The envelope's low-pass cutoff " + num(o.cutoff) +
                                          " Hz must be below half the sampling rate (" + num(nyquist) + " Hz).");
  }
  const size_t half = std::isfinite(o.window) && o.window > 0 ? static_cast<size_t>(std::min(o.window * fs / 2, 1e12)) : 0;
  if (o.signal == EmgSignal::kRms && half < 1) {
    return failure("BAD_WINDOW", "The RMS window " + num(o.window) + " s holds fewer than 3 samples at " + num(fs) + " Hz.");
  }

  Array<double>& v = out.values;
  if (!v.try_reserve(n)) throw std::bad_alloc();
  v.set_size(n);
  std::copy(x, x + n, v.begin());

  if (o.remove_mean) {
    size_t b = 0, e = n;
    if (std::isfinite(o.mean_from) && std::isfinite(o.mean_to)) std::tie(b, e) = time_range(time, n, o.mean_from, o.mean_to);
    double sum = 0;
    size_t count = 0;
    for (size_t k = b; k < e; ++k) {
      if (std::isfinite(v[k])) sum += v[k], ++count;
    }
    if (!count) {
      return failure("BAD_RANGE", "The baseline " + num(o.mean_from) + "-" + num(o.mean_to) + " s holds no sample of the channel.");
    }
    const double mean = sum / static_cast<double>(count);
    for (double& s : v) s -= mean;
  }

  size_t short_stretches = 0;
  if (o.band) {
    Section sections[2];
    butterworth_bandpass(o.low, out.high, fs, sections);
    const size_t pad = filter_pad(o.low, fs);
    for_each_stretch(v.data(), n, [&](size_t b, size_t e) {
      if (!filtfilt_sections(sections, 2, v.data() + b, e - b, pad)) {
        std::fill(v.begin() + b, v.begin() + e, kNaN);
        ++short_stretches;
      }
    });
  }
  if (o.signal == EmgSignal::kRectified || o.signal == EmgSignal::kEnvelope) {
    for (double& s : v) s = std::abs(s);
  }
  if (o.signal == EmgSignal::kEnvelope && o.cutoff > 0) {
    double* series[1] = {v.data()};
    const StretchFilter f = lowpass_stretches(series, 1, n, o.cutoff, fs);
    // Stretches too short for the band-pass are NaN by now; without it, they are left as they are.
    short_stretches += f.short_stretches;
  }
  if (o.signal == EmgSignal::kRms) {
    Array<double> rms;
    if (!rms.try_reserve(n)) throw std::bad_alloc();
    rms.set_size(n);
    moving_rms(v.data(), n, half, rms.data());
    v = std::move(rms);
  }
  if (short_stretches) {
    out.warnings.push_back(std::to_string(short_stretches) + " stretch" + (short_stretches == 1 ? "" : "es") +
                           " of samples between gaps " + (short_stretches == 1 ? "is" : "are") + " at most " +
                           std::to_string(kFiltfiltPad) + " samples long, too short for the filter.");
  }

  if (o.norm == EmgNorm::kNone) return out;
  double peak = o.peak;
  if (o.norm == EmgNorm::kPeak) {
    size_t b = 0, e = n;
    const bool ranged = std::isfinite(o.norm_from) && std::isfinite(o.norm_to);
    if (ranged) std::tie(b, e) = time_range(time, n, o.norm_from, o.norm_to);
    peak = kNaN;
    for (size_t k = b; k < e; ++k) {
      if (std::isfinite(v[k]) && !(v[k] <= peak)) peak = v[k];
    }
    if (!(peak > 0)) {
      return failure("NO_PEAK", ranged ? "The range " + num(o.norm_from) + "-" + num(o.norm_to) +
                                             " s holds no positive value to normalise to."
                                       : std::string("The result has no positive value to normalise to."));
    }
  } else if (!(peak > 0) || !std::isfinite(peak)) {
    return failure("NO_PEAK", "The peak to normalise to must be a number above 0, not " + num(peak) + ".");
  }
  out.peak = peak;
  const double scale = 100 / peak;
  for (double& s : v) s *= scale;
  return out;
}

EventContext channel_side(std::string_view name) {
  bool left = false, right = false;
  for (size_t k = 0; k < name.size();) {
    if (!std::isalnum(static_cast<unsigned char>(name[k]))) {
      ++k;
      continue;
    }
    std::string word;
    for (; k < name.size() && std::isalnum(static_cast<unsigned char>(name[k])); ++k) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(name[k])));
    }
    left = left || word == "l" || word == "left";
    right = right || word == "r" || word == "right";
  }
  return left == right ? EventContext::kGeneral : left ? EventContext::kLeft : EventContext::kRight;
}

Onsets emg_onsets(const double* env, const double* time, const int32_t* frame, size_t n, const std::string& name,
                  const OnsetOptions& o) {
  Onsets out;
  size_t b = 0, e = 0;
  if (std::isfinite(o.from) && std::isfinite(o.to)) {
    std::tie(b, e) = time_range(time, n, o.from, o.to);
  } else {
    const double fs = sampling_rate(time, n);
    const size_t m = std::min(n, std::max<size_t>(2, static_cast<size_t>(std::lround(std::min(o.baseline * fs, 1e12)))));
    const size_t step = std::max<size_t>(1, m / 10);
    double best = kNaN;
    for (size_t s = 0; m && s + m <= n; s += step) {
      double sum = 0;
      for (size_t k = s; k < s + m; ++k) sum += env[k];
      const double mean = sum / static_cast<double>(m);
      if (std::isfinite(mean) && !(mean >= best)) best = mean, b = s, e = s + m;
    }
  }
  double sum = 0;
  size_t count = 0;
  for (size_t k = b; k < e; ++k) {
    if (std::isfinite(env[k])) sum += env[k], ++count;
  }
  if (count < 2) {
    out.error = "The baseline holds fewer than two samples of the envelope: give a window with samples at rest.";
    return out;
  }
  const double mean = sum / static_cast<double>(count);
  double ss = 0;
  for (size_t k = b; k < e; ++k) {
    if (std::isfinite(env[k])) ss += (env[k] - mean) * (env[k] - mean);
  }
  out.baseline_mean = mean;
  out.baseline_sd = std::sqrt(ss / static_cast<double>(count - 1));
  out.threshold = mean + o.k * out.baseline_sd;
  out.baseline_from = time[b];
  out.baseline_to = time[e - 1];
  CrossingOptions c;
  c.value = out.threshold;
  c.min_contact = o.min_time;
  c.min_flight = 0;
  out.events = crossing_events(env, time, frame, n, c, name + " onset", name + " offset", &out.error);
  const EventContext side = channel_side(name);
  for (GaitEvent& e : out.events) e.context = side;  // the muscle's side, not the words "onset", "offset"
  return out;
}

namespace {

// |X_k|^2 for k = 0..m/2 of the DFT of x[0..m): radix 2 where m is a power of two, else directly.
void power_spectrum(const std::vector<double>& x, std::vector<std::complex<double>>* work, std::vector<double>* out) {
  using C = std::complex<double>;
  const size_t m = x.size();
  std::vector<C>& a = *work;
  a.assign(x.begin(), x.end());
  out->resize(m / 2 + 1);
  if ((m & (m - 1)) == 0) {
    for (size_t i = 1, j = 0; i < m; ++i) {  // bit reversal
      size_t bit = m >> 1;
      for (; j & bit; bit >>= 1) j ^= bit;
      j ^= bit;
      if (i < j) std::swap(a[i], a[j]);
    }
    for (size_t len = 2; len <= m; len <<= 1) {
      const size_t h = len / 2;
      for (size_t k = 0; k < h; ++k) {
        const C w = std::polar(1.0, -2 * kPi * static_cast<double>(k) / static_cast<double>(len));
        for (size_t i = k; i < m; i += len) {
          const C t = w * a[i + h];
          a[i + h] = a[i] - t;
          a[i] += t;
        }
      }
    }
    for (size_t k = 0; k <= m / 2; ++k) (*out)[k] = std::norm(a[k]);
    return;
  }
  for (size_t k = 0; k <= m / 2; ++k) {
    C s = 0;
    for (size_t j = 0; j < m; ++j) s += x[j] * std::polar(1.0, -2 * kPi * static_cast<double>((j * k) % m) / static_cast<double>(m));
    (*out)[k] = std::norm(s);
  }
}

}  // namespace

Spectrum welch(const double* x, size_t n, double fs, size_t nperseg) {
  Spectrum out;
  if (!(fs > 0) || !std::isfinite(fs)) {
    out.error = "The channel has no sampling rate for a spectrum.";
    return out;
  }
  if (n < 2) {
    out.error = "A spectrum needs at least 2 samples; the range holds " + std::to_string(n) + ".";
    return out;
  }
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(x[k])) {
      out.error = "The range holds a gap (a sample with no value): choose a range without one for the spectrum.";
      return out;
    }
  }
  size_t m = nperseg ? nperseg : 256;
  if (m > n) {
    if (nperseg) out.warnings.push_back("The range holds " + std::to_string(n) + " samples, fewer than " + std::to_string(m) + " per segment: one segment of " + std::to_string(n) + ".");
    m = n;
  }
  if (m < 2) m = 2;
  const size_t overlap = m / 2, step = m - overlap;
  const size_t segments = (n - overlap) / step;
  std::vector<double> win(m);
  double wsum = 0;
  for (size_t i = 0; i < m; ++i) {
    win[i] = 0.5 - 0.5 * std::cos(2 * kPi * static_cast<double>(i) / static_cast<double>(m));
    wsum += win[i] * win[i];
  }
  const double scale = 1 / (fs * wsum);
  out.power.assign(m / 2 + 1, 0);
  std::vector<double> seg(m), p;
  std::vector<std::complex<double>> work;
  for (size_t s = 0; s < segments; ++s) {
    const double* q = x + s * step;
    double mean = 0;
    for (size_t i = 0; i < m; ++i) mean += q[i];
    mean /= static_cast<double>(m);
    for (size_t i = 0; i < m; ++i) seg[i] = (q[i] - mean) * win[i];
    power_spectrum(seg, &work, &p);
    for (size_t k = 0; k < p.size(); ++k) out.power[k] += p[k];
  }
  // One-sided: every bin but 0 (and m / 2 where m is even) counts its negative frequency too.
  const size_t bins = out.power.size();
  out.frequency.resize(bins);
  double total = 0, moment = 0;
  for (size_t k = 0; k < bins; ++k) {
    const bool doubled = k > 0 && !(m % 2 == 0 && k == bins - 1);
    out.power[k] *= scale * (doubled ? 2 : 1) / static_cast<double>(segments);
    out.frequency[k] = static_cast<double>(k) * fs / static_cast<double>(m);
    total += out.power[k];
    moment += out.frequency[k] * out.power[k];
  }
  out.nperseg = m;
  out.segments = segments;
  if (total > 0) {
    out.mean_frequency = moment / total;
    double run = 0;
    for (size_t k = 0; k < bins; ++k) {
      run += out.power[k];
      if (run >= total / 2) {
        out.median_frequency = out.frequency[k];
        break;
      }
    }
  }
  return out;
}

}  // namespace sixdof::analysis
