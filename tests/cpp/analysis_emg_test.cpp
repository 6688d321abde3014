// The EMG chain (emg.h) against SciPy and numpy (scripts/make-emg-golden.py wrote
// golden/analysis/emg.json from the synthetic recording tests/data/emg/emg_01_a.tsv): band-pass,
// envelope, RMS, Welch; onsets against the same rule in numpy and against the bursts' known
// times; normalisation; the sentences for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "sixdof/emg.h"
#include "sixdof/spec.h"
#include "test_util.h"

namespace sixdof::analysis {
namespace {

const nlohmann::json& golden() {
  static const nlohmann::json g = nlohmann::json::parse(test::read_file(test::data_path("golden/analysis/emg.json")));
  return g;
}

const Capture& recording(const char* file = "emg/emg_01_a.tsv") {
  static std::vector<std::pair<std::string, Capture>> held;
  for (const auto& [f, c] : held) {
    if (f == file) return c;
  }
  ParseResult r = test::parse_file(file);
  EXPECT_FALSE(r.error) << r.error.message;
  held.emplace_back(file, std::move(r.capture));
  return held.back().second;
}

const Channel& channel(const Capture& c, const std::string& name) {
  for (const Channel& ch : c.channels) {
    if (ch.name == name) return ch;
  }
  ADD_FAILURE() << "no channel " << name;
  return c.channels.at(0);
}

EmgResult process(const std::string& name, EmgSignal signal, const char* file = "emg/emg_01_a.tsv") {
  const Capture& c = recording(file);
  EmgOptions o;
  o.signal = signal;
  const Channel& ch = channel(c, name);
  return emg_process(ch.values.data(), c.time.data(), ch.values.size(), c.metadata.frequency, o);
}

// Every sample, the ends included (the same odd padding and initial state), within 1e-9 of the
// signal's peak: SciPy pairs the band-pass's poles and zeros into other sections (the same filter,
// other rounding), and the golden data holds 12 significant digits.
void expect_series(const Array<double>& got, const std::vector<double>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  double peak = 0;
  for (double v : want) peak = std::max(peak, std::abs(v));
  ASSERT_GT(peak, 0) << what;
  size_t bad = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    if (!(std::abs(got[i] - want[i]) <= 1e-9 * peak) && bad++ < 5) ADD_FAILURE() << what << " sample " << i << ": " << got[i] << " vs " << want[i];
  }
  EXPECT_EQ(bad, 0u) << what;
}

TEST(AnalysisEmg, TheChainMatchesScipy) {
  const auto& g = golden()["channels"];
  ASSERT_EQ(recording().metadata.frequency, 2000);
  const auto& vl = g["EMG R VL"];
  expect_series(process("EMG R VL", EmgSignal::kFiltered).values, vl["filtered"], "filtered");
  expect_series(process("EMG R VL", EmgSignal::kEnvelope).values, vl["envelope"], "envelope");
  expect_series(process("EMG R VL", EmgSignal::kRms).values, vl["rms"], "rms");
  expect_series(process("EMG R BF", EmgSignal::kEnvelope).values, g["EMG R BF"]["envelope"], "BF envelope");
  const EmgResult rect = process("EMG R VL", EmgSignal::kRectified);
  const std::vector<double> filtered = vl["filtered"];
  for (size_t i = 0; i < filtered.size(); i += 97) EXPECT_NEAR(rect.values[i], std::abs(filtered[i]), 1e-9);
  EXPECT_TRUE(rect.warnings.empty());
}

TEST(AnalysisEmg, TheHighEdgeIsLoweredBelowNyquistWithAWarning) {
  const auto& g = golden()["low_rate"];
  const EmgResult r = process("EMG L TA", EmgSignal::kFiltered, "emg/emg_02_a.tsv");
  ASSERT_TRUE(r) << r.error;
  EXPECT_DOUBLE_EQ(r.high, g["high"].get<double>());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "The band-pass's high edge 450 Hz is not below half the sampling rate (250 Hz): it was lowered to 237.5 Hz.");
  expect_series(r.values, g["filtered"], "500 Hz filtered");
  // Given, the same edge is an error.
  const Capture& c = recording("emg/emg_02_a.tsv");
  EmgOptions o;
  o.high_given = true;
  const EmgResult e = emg_process(c.channels[0].values.data(), c.time.data(), c.time.size(), 500, o);
  EXPECT_EQ(e.code, "CUTOFF_TOO_HIGH");
  EXPECT_EQ(e.error, "The band-pass's high edge 450 Hz must be below half the sampling rate (250 Hz).");
}

TEST(AnalysisEmg, OnsetsMatchNumpyAndTheBursts) {
  const Capture& c = recording();
  for (const auto& [name, g] : golden()["channels"].items()) {
    const EmgResult env = process(name, EmgSignal::kEnvelope);
    const Onsets on = emg_onsets(env.values.data(), c.time.data(), c.frame.data(), c.time.size(), name);
    ASSERT_TRUE(on.error.empty()) << on.error;
    const auto& want = g["onsets"];
    EXPECT_NEAR(on.threshold, want["threshold"].get<double>(), 1e-9 * on.threshold) << name;
    EXPECT_NEAR(on.baseline_sd, want["sd"].get<double>(), 1e-8 * on.baseline_sd) << name;
    EXPECT_DOUBLE_EQ(on.baseline_from, want["baseline"][0].get<double>()) << name;
    ASSERT_EQ(on.events.size(), want["events"].size()) << name;
    for (size_t i = 0; i < on.events.size(); ++i) {
      const std::string kind = want["events"][i][0];
      const size_t k = want["events"][i][1];
      EXPECT_EQ(on.events[i].name, name + " " + kind);
      EXPECT_EQ(on.events[i].frame, static_cast<int64_t>(k + 1)) << name << " " << kind;  // SAMPLE counts from 1
      EXPECT_EQ(on.events[i].source, EventSource::kDetected);
    }
    // Against what the recording was made of: each burst's onset within 60 ms before it starts
    // (the envelope's 6 Hz low-pass rises ahead of it, zero-lag) and its offset within 60 ms after.
    const auto& bursts = g["bursts"];
    ASSERT_EQ(on.events.size(), 2 * bursts.size());
    for (size_t b = 0; b < bursts.size(); ++b) {
      const double start = bursts[b][0], end = bursts[b][1];
      EXPECT_GT(on.events[2 * b].time, start - 0.06) << name;
      EXPECT_LT(on.events[2 * b].time, start + 0.01) << name;
      EXPECT_GT(on.events[2 * b + 1].time, end - 0.01) << name;
      EXPECT_LT(on.events[2 * b + 1].time, end + 0.06) << name;
    }
  }
}

TEST(AnalysisEmg, OnsetsNeedTheMinimumTimeAndABaseline) {
  // 1 kHz: a 20 ms spell above the threshold is not an activation, a 30 ms one is.
  std::vector<double> env(2000, 1.0), t(2000);
  for (size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) / 1000, env[i] += (i % 2 ? 0.01 : -0.01);
  std::fill(env.begin() + 800, env.begin() + 820, 5.0);
  std::fill(env.begin() + 1200, env.begin() + 1230, 5.0);
  OnsetOptions o;
  o.from = 0;
  o.to = 0.5;
  const Onsets on = emg_onsets(env.data(), t.data(), nullptr, env.size(), "TA", o);
  ASSERT_EQ(on.events.size(), 2u);
  EXPECT_EQ(on.events[0].name, "TA onset");
  EXPECT_EQ(on.events[0].frame, 1201);
  EXPECT_EQ(on.events[1].frame, 1231);
  o.from = 5;
  o.to = 6;
  EXPECT_EQ(emg_onsets(env.data(), t.data(), nullptr, env.size(), "TA", o).error,
            "The baseline holds fewer than two samples of the envelope: give a window with samples at rest.");
}

TEST(AnalysisEmg, OnsetsAreOfTheSideTheChannelNameSays) {
  for (auto [name, side] : {std::pair{"EMG R VL", EventContext::kRight}, std::pair{"L_TA", EventContext::kLeft},
                            std::pair{"right gastroc", EventContext::kRight}, std::pair{"EMG-LEFT-BF", EventContext::kLeft},
                            std::pair{"Rectus", EventContext::kGeneral}, std::pair{"LAT", EventContext::kGeneral},
                            std::pair{"L/R sync", EventContext::kGeneral}, std::pair{"TA", EventContext::kGeneral}}) {
    EXPECT_EQ(channel_side(name), side) << name;
  }
  std::vector<double> env(2000, 1.0), t(2000);
  for (size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) / 1000, env[i] += (i % 2 ? 0.01 : -0.01);
  std::fill(env.begin() + 1200, env.begin() + 1230, 5.0);
  OnsetOptions o;
  o.from = 0;
  o.to = 0.5;
  const Onsets on = emg_onsets(env.data(), t.data(), nullptr, env.size(), "EMG R VL", o);
  ASSERT_EQ(on.events.size(), 2u);
  for (const GaitEvent& e : on.events) EXPECT_EQ(e.context, EventContext::kRight) << e.name;
}

TEST(AnalysisEmg, NormalisedToAPeakInPercent) {
  const Capture& c = recording();
  const Channel& ch = channel(c, "EMG R VL");
  const std::vector<double> env = golden()["channels"]["EMG R VL"]["envelope"];
  const double peak = *std::max_element(env.begin(), env.end());
  EmgOptions o;
  o.norm = EmgNorm::kPeak;
  EmgResult r = emg_process(ch.values.data(), c.time.data(), c.time.size(), 2000, o);
  ASSERT_TRUE(r) << r.error;
  EXPECT_NEAR(r.peak, peak, 1e-9 * peak);
  EXPECT_NEAR(*std::max_element(r.values.begin(), r.values.end()), 100, 1e-12);
  // A range's peak: the second burst's (1.6-2.1 s) is what 100 % means.
  o.norm_from = 1.6;
  o.norm_to = 2.1;
  r = emg_process(ch.values.data(), c.time.data(), c.time.size(), 2000, o);
  const double second = *std::max_element(env.begin() + 3200, env.begin() + 4201);
  EXPECT_NEAR(r.peak, second, 1e-9 * peak);
  // A peak given (another file's, an MVC trial): divided by it.
  o.norm = EmgNorm::kValue;
  o.peak = 2 * peak;
  r = emg_process(ch.values.data(), c.time.data(), c.time.size(), 2000, o);
  EXPECT_NEAR(*std::max_element(r.values.begin(), r.values.end()), 50, 1e-7);
  o.peak = 0;
  EXPECT_EQ(emg_process(ch.values.data(), c.time.data(), c.time.size(), 2000, o).error,
            "The peak to normalise to must be a number above 0, not 0.");
  o.norm = EmgNorm::kPeak;
  o.norm_from = 10;
  o.norm_to = 11;
  EXPECT_EQ(emg_process(ch.values.data(), c.time.data(), c.time.size(), 2000, o).error,
            "The range 10-11 s holds no positive value to normalise to.");
}

TEST(AnalysisEmg, WelchMatchesScipy) {
  const Capture& c = recording();
  const Channel& ch = channel(c, "EMG R VL");
  for (const char* key : {"welch", "welch_short"}) {
    const auto& g = golden()[key];
    const size_t b = g["range"][0], e = g["range"][1];
    const Spectrum s = welch(ch.values.data() + b, e - b, 2000);
    ASSERT_TRUE(s.error.empty()) << s.error;
    const std::vector<double> f = g["frequency"], p = g["power"];
    ASSERT_EQ(s.frequency.size(), f.size()) << key;
    const double top = *std::max_element(p.begin(), p.end());
    for (size_t k = 0; k < f.size(); ++k) {
      EXPECT_NEAR(s.frequency[k], f[k], 1e-9) << key << " " << k;
      EXPECT_NEAR(s.power[k], p[k], 1e-10 * top) << key << " " << k;  // FFT rounding
    }
    EXPECT_NEAR(s.mean_frequency, g["mean"].get<double>(), 1e-9) << key;
    EXPECT_EQ(s.median_frequency, g["median"].get<double>()) << key;
  }
  EXPECT_EQ(welch(ch.values.data(), 1, 2000).error, "A spectrum needs at least 2 samples; the range holds 1.");
  std::vector<double> gap(ch.values.begin(), ch.values.begin() + 600);
  gap[300] = std::nan("");
  EXPECT_EQ(welch(gap.data(), gap.size(), 2000).error,
            "The range holds a gap (a sample with no value): choose a range without one for the spectrum.");
}

TEST(AnalysisEmg, BadOptionsGetASentence) {
  const Capture& c = recording();
  const Channel& ch = channel(c, "EMG R VL");
  const auto run = [&](EmgOptions o) { return emg_process(ch.values.data(), c.time.data(), c.time.size(), 2000, o); };
  EmgOptions o;
  o.low = 500;
  o.high = 400;
  EXPECT_EQ(run(o).error, "The band-pass's low edge (500 Hz) must be above 0 and below its high edge (400 Hz).");
  o = EmgOptions();
  o.cutoff = 1500;
  EXPECT_EQ(run(o).error, "The envelope's low-pass cutoff 1500 Hz must be below half the sampling rate (1000 Hz).");
  o = EmgOptions();
  o.signal = EmgSignal::kRms;
  o.window = 0.0005;
  EXPECT_EQ(run(o).error, "The RMS window 0.0005 s holds fewer than 3 samples at 2000 Hz.");
  EXPECT_EQ(emg_process(ch.values.data(), c.time.data(), c.time.size(), std::nan(""), EmgOptions()).code, "NO_RATE");
}

// The SPEC: emg:CHANNEL[:signal][:KEY=VALUE...] gives emg_process's numbers, says what it is,
// and is written from its parts with the options by name.
TEST(AnalysisEmgSpec, DerivesTheChainByName) {
  const Capture& c = recording();
  const DeriveResult r = derive(c, "emg:EMG R VL");
  ASSERT_TRUE(r) << r.error;
  const Derived& d = r.derived;
  EXPECT_EQ(d.kind, "emg");
  ASSERT_EQ(d.items.size(), 1u);
  EXPECT_TRUE(d.items[0].channel);
  EXPECT_EQ(d.items[0].role, "channel");
  EXPECT_EQ(d.items[0].index, 0u);
  ASSERT_EQ(d.columns.size(), 1u);
  EXPECT_EQ(d.columns[0].component, "envelope");
  EXPECT_EQ(d.columns[0].part, "emg");
  EXPECT_EQ(d.label, "EMG R VL envelope, band-pass 20\u2013450 Hz, low-pass 6 Hz");
  expect_series(d.columns[0].values, golden()["channels"]["EMG R VL"]["envelope"], "SPEC envelope");

  const DeriveResult rms = derive(c, "emg:EMG R VL:rms:norm=peak");
  ASSERT_TRUE(rms) << rms.error;
  EXPECT_EQ(rms.derived.columns[0].unit, "%");
  EXPECT_EQ(rms.derived.label, "EMG R VL RMS, band-pass 20\u2013450 Hz, RMS 50 ms, % of its peak");
  EXPECT_NEAR(*std::max_element(rms.derived.columns[0].values.begin(), rms.derived.columns[0].values.end()), 100, 1e-12);
  const DeriveResult mvc = derive(c, "emg:EMG R BF:peak=0.5");
  ASSERT_TRUE(mvc) << mvc.error;
  EXPECT_EQ(mvc.derived.label, "EMG R BF envelope, band-pass 20\u2013450 Hz, low-pass 6 Hz, % of 0.5 (MVC)");
  EXPECT_EQ(mvc.derived.columns[0].unit, "% MVC");
  const std::vector<double> env = golden()["channels"]["EMG R BF"]["envelope"];
  EXPECT_NEAR(mvc.derived.columns[0].values[2400], env[2400] / 0.5 * 100, 1e-9);
  // The MVC trial's file named (mvc=), in the label only: the same numbers.
  const DeriveResult named = derive(c, "emg:EMG R BF:peak=0.5:mvc=mvc_01_a.tsv");
  ASSERT_TRUE(named) << named.error;
  EXPECT_EQ(named.derived.label, "EMG R BF envelope, band-pass 20\u2013450 Hz, low-pass 6 Hz, % MVC (peak 0.5 in mvc_01_a.tsv)");
  const auto& a = named.derived.columns[0].values;
  const auto& b = mvc.derived.columns[0].values;
  EXPECT_TRUE(a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin()));

  // The 500 Hz file: the default edge lowered, said in the label and a warning.
  const DeriveResult low = derive(recording("emg/emg_02_a.tsv"), "emg:EMG L TA:filtered");
  ASSERT_TRUE(low) << low.error;
  EXPECT_EQ(low.derived.heading, "EMG L TA band-passed, band-pass 20\u2013237.5 Hz");
  ASSERT_EQ(low.derived.warnings.size(), 1u);
  expect_series(low.derived.columns[0].values, golden()["low_rate"]["filtered"], "SPEC 500 Hz");

  std::string spec;
  ASSERT_FALSE(format_spec({"emg", {"EMG R VL"}, {{"signal", "rms"}, {"window", "0.1"}, {"band", "20-450"}, {"norm", "peak"}}}, &spec));
  EXPECT_EQ(spec, "emg:EMG R VL:rms:window=0.1:norm=peak");
  ASSERT_FALSE(format_spec({"emg", {"EMG R VL"}, {{"signal", "envelope"}, {"lowpass", "6"}, {"mean", "0-0.5"}}}, &spec));
  EXPECT_EQ(spec, "emg:EMG R VL:mean=0-0.5");
  EXPECT_EQ(format_spec({"emg", {"EMG R VL"}, {{"band", "450-20"}}}, &spec).code, "BAD_OPTION");
}

TEST(AnalysisEmgSpec, NamesWithColonsAndBadSpecsGetASentence) {
  Capture c = recording();
  c.channels[1].name = "EMG:R BF";
  EXPECT_TRUE(derive(c, "emg:EMG:R BF:rms"));
  const auto message = [&](const char* spec) {
    ParsedSpec p;
    const SpecError e = parse_spec(c, spec, &p, "emg_01_a.tsv");
    return e.code + " " + e.message;
  };
  EXPECT_EQ(message("emg:EMG R TA:rms"),
            "UNKNOWN_CHANNEL The SPEC 'emg:EMG R TA:rms' names the channel 'EMG R TA', which this file (emg_01_a.tsv) does not "
            "have; its channels are 'EMG R VL', 'EMG:R BF', 'Sync'.");
  EXPECT_EQ(message("emg:EMG R VL:band=20-1500"),
            "CUTOFF_TOO_HIGH The SPEC 'emg:EMG R VL:band=20-1500' asks for a band-pass up to 1500 Hz, but it must be below half the "
            "sampling rate (1000 Hz).");
  EXPECT_EQ(message("emg:EMG R VL:lowpass=fast"),
            "BAD_CUTOFF The SPEC 'emg:EMG R VL:lowpass=fast' gives 'lowpass=fast': the envelope's low-pass is a number of Hz (0 for none).");
  EXPECT_EQ(message("emg:EMG R VL:band=450-20"),
            "BAD_BAND The SPEC 'emg:EMG R VL:band=450-20' gives 'band=450-20': the band-pass is LO-HI in Hz (such as 20-450, LO above 0) or 'none'.");
  EXPECT_EQ(message("emg:EMG R VL:rms:envelope").substr(0, 9), "BAD_FORM ");
  EXPECT_EQ(message("emg:EMG R VL:norm=peak:peak=2"),
            "BAD_FORM The SPEC 'emg:EMG R VL:norm=peak:peak=2' normalises twice: give norm= or peak=, once.");
  EXPECT_EQ(message("emg:EMG R VL:speed=2").substr(0, 9), "BAD_FORM ");
  EXPECT_EQ(message("emg:EMG R VL:mvc=mvc_01_a.tsv"),
            "BAD_FORM The SPEC 'emg:EMG R VL:mvc=mvc_01_a.tsv' names an MVC trial (mvc=) but not its peak: give peak= with it.");
  Capture none = test::demo_capture();
  ParsedSpec p;
  EXPECT_EQ(parse_spec(none, "emg:EMG R VL", &p).message,
            "The SPEC 'emg:EMG R VL' names the channel 'EMG R VL', which this file does not have; it has no channels (EMG is in a "
            "measurement's analog file, *_a.tsv).");
}

}  // namespace
}  // namespace sixdof::analysis
