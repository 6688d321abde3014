// EMG (any analog channel) as labs process it (issue 28): the mean removed, a zero-lag
// Butterworth band-pass, full-wave rectification, then a linear envelope (a zero-lag low-pass) or
// a centred moving RMS; normalised to a peak; onsets and offsets where the envelope rises above a
// baseline's mean + k SD; and the Welch power spectrum with its mean and median frequency. Each
// step is SciPy's or numpy's (scripts/make-analysis-golden.py writes the oracle the tests read):
//
//   band-pass   scipy.signal.butter(2, [low, high], 'bandpass', fs=fs, output='sos') (a 4th-order
//               filter: 2 poles per edge), run by sosfiltfilt with padlen filter_pad(low, fs);
//   envelope    butterworth_lowpass (butter(2, cutoff, fs=fs)) by filtfilt, padlen filter_pad;
//   RMS         sqrt of the mean of x^2 over the 2 * floor(window * fs / 2) + 1 samples centred
//               on each (fewer at the ends: those in the file);
//   Welch       scipy.signal.welch's defaults: window 'hann' (periodic), nperseg 256 (the whole
//               range where it is shorter), noverlap nperseg / 2, nfft nperseg, detrend
//               'constant', one-sided, scaling 'density' (V^2/Hz), average 'mean'.
//
// Samples are one channel's on its own time base (an analog file's rate); NaN samples stay NaN and
// each stretch of finite samples is filtered on its own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/analysis.h"
#include "sixdof/array.h"
#include "sixdof/events.h"

namespace sixdof::analysis {

enum class EmgSignal : uint8_t {
  kFiltered,   // mean removed and band-passed, signed
  kRectified,  // ... and full-wave rectified
  kEnvelope,   // ... and low-passed: the linear envelope
  kRms,        // the moving RMS of the band-passed signal
};
const char* emg_signal_name(EmgSignal s);  // "filtered", "rectified", "envelope", "rms"

enum class EmgNorm : uint8_t {
  kNone,
  kPeak,   // the result's own peak (over the range [norm_from, norm_to] s where given)
  kValue,  // a peak given (an MVC trial's): `peak`
};

struct EmgOptions {
  EmgSignal signal = EmgSignal::kEnvelope;
  // The mean removed: over [mean_from, mean_to] s where both are finite, else over every sample;
  // remove_mean false: none.
  bool remove_mean = true;
  double mean_from = std::numeric_limits<double>::quiet_NaN(), mean_to = std::numeric_limits<double>::quiet_NaN();
  // The band-pass edges (Hz); band false: none. A high edge at or above half the rate is lowered
  // to 0.95 of it with a warning when high_given is false (the default 450 Hz on a 500 Hz file);
  // given, it is an error.
  bool band = true;
  double low = 20, high = 450;
  bool high_given = false;
  double cutoff = 6;      // Hz: the envelope's low-pass; 0: none
  double window = 0.05;   // s: the RMS window
  EmgNorm norm = EmgNorm::kNone;
  double norm_from = std::numeric_limits<double>::quiet_NaN(), norm_to = std::numeric_limits<double>::quiet_NaN();
  double peak = std::numeric_limits<double>::quiet_NaN();  // kValue's
};

struct EmgResult {
  Array<double> values;  // one per sample; in % of `peak` where normalised
  double high = 0;       // Hz: the band-pass's high edge as used
  double peak = std::numeric_limits<double>::quiet_NaN();  // what it was divided by (the unnormalised unit)
  std::vector<std::string> warnings;
  std::string code;   // "" on success: BAD_BAND, CUTOFF_TOO_HIGH, BAD_WINDOW, NO_RATE, NO_PEAK, BAD_RANGE
  std::string error;  // one sentence
  explicit operator bool() const { return code.empty(); }
};
// `time` (s, increasing) is read for the windows given in seconds; fs is the channel's rate.
EmgResult emg_process(const double* x, const double* time, size_t n, double fs, const EmgOptions& options);

// The band-pass's sections: scipy's butter(2, [low, high], 'bandpass', fs=fs, output='sos') as
// the same filter (poles and zeros; SciPy pairs them differently, which changes only rounding);
// false where not 0 < low < high < fs / 2.
using Section = Biquad;  // one second-order section, as butterworth_lowpass's (analysis.h)
bool butterworth_bandpass(double low, double high, double fs, Section out[2]);
// sosfiltfilt(sos, x, padlen=min(pad, n - 1)) of sections in cascade over x[0..n) in place
// (scipy's odd extension and sosfilt_zi initial state); false (x unchanged) where n <= 9.
bool filtfilt_sections(const Section* sections, size_t count, double* x, size_t n, size_t pad);

// ---- Onsets -----------------------------------------------------------------------------------

struct OnsetOptions {
  double k = 3;             // SDs above the baseline's mean
  double min_time = 0.025;  // s above the threshold, at least
  // The baseline: [from, to] s where both are finite; else the quietest `baseline` s of the
  // envelope (the window of lowest mean among those starting every tenth of it).
  double from = std::numeric_limits<double>::quiet_NaN(), to = std::numeric_limits<double>::quiet_NaN();
  double baseline = 0.5;
};
// The side a channel's name says in a word of its own, "L" or "Left", "R" or "Right", any case,
// between spaces, underscores or other signs ("EMG R VL", "L_TA", "right gastroc"): Left or
// Right; General where it says neither or both ("LAT", "Rectus" say none).
EventContext channel_side(std::string_view name);

struct Onsets {
  std::vector<GaitEvent> events;  // "<name> onset" (the first sample above), "<name> offset" (the
                                  // first back at or below), source kDetected, in time order
  double threshold = std::numeric_limits<double>::quiet_NaN();
  double baseline_mean = std::numeric_limits<double>::quiet_NaN(), baseline_sd = std::numeric_limits<double>::quiet_NaN();
  double baseline_from = 0, baseline_to = 0;  // s, as used
  std::string error;  // a sentence where there is no onset (or no baseline)
};
// On an envelope (emg_process's); `frame` may be null (the sample number from 1). The events'
// context is the channel's side (channel_side of `name`).
Onsets emg_onsets(const double* envelope, const double* time, const int32_t* frame, size_t n, const std::string& name,
                  const OnsetOptions& options = {});

// ---- Spectrum ---------------------------------------------------------------------------------

struct Spectrum {
  std::vector<double> frequency, power;  // Hz, V^2/Hz (the channel's unit squared per Hz)
  double mean_frequency = std::numeric_limits<double>::quiet_NaN();    // sum f P / sum P
  double median_frequency = std::numeric_limits<double>::quiet_NaN();  // the first f where the
                                                                       // running sum of P reaches half
  size_t nperseg = 0, segments = 0;
  std::string error;  // a sentence: too few samples, a gap (NaN) in the range
  std::vector<std::string> warnings;
};
// x[0..n): the samples of the range. nperseg 0: the default (256, at most n).
Spectrum welch(const double* x, size_t n, double fs, size_t nperseg = 0);

}  // namespace sixdof::analysis
