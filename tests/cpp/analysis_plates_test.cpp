// Force-plate analysis (plates.h) against numpy (scripts/make-plates-golden.py): baselines,
// contacts and their figures, free moment and resultant on the real running trial's two plates
// (lab coordinates, z up) and on a synthetic plate in local coordinates (z down) whose load, COP
// path and free moment on the foot are known; the sentences for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sixdof/events.h"
#include "sixdof/plates.h"
#include "sixdof/spec.h"
#include "test_util.h"

namespace sixdof::analysis {
namespace {

const nlohmann::json& golden() {
  static const nlohmann::json g = nlohmann::json::parse(test::read_file(test::data_path("golden/analysis/plates.json")));
  return g;
}

Capture open(const std::string& rel) {
  ParseResult r = test::parse_file(rel);
  EXPECT_FALSE(r.error) << r.error.message;
  return std::move(r.capture);
}

// |a - b| within 1e-9 of the larger, or both undefined (null in the golden data).
void near(double got, const nlohmann::json& want, const std::string& what) {
  if (want.is_null()) {
    EXPECT_TRUE(std::isnan(got)) << what << ": " << got;
    return;
  }
  const double w = want.get<double>();
  EXPECT_NEAR(got, w, 1e-9 * std::max(1.0, std::fabs(w))) << what;
}

struct Case {
  std::vector<Capture> captures;
  std::vector<PlateColumns> plates;
  std::vector<PlateAnalysis> analyses;
  PlateOptions options;
};

Case analysed(const nlohmann::json& g, const std::string& dir) {
  Case c;
  for (const auto& f : g["files"]) c.captures.push_back(open(dir + f.get<std::string>()));
  for (const Capture& cap : c.captures) c.plates.push_back(plate_columns(cap));
  if (g["weight"].is_number()) c.options.weight = g["weight"].get<double>();
  for (const PlateColumns& p : c.plates) c.analyses.push_back(analyse_plate(p, c.options));
  return c;
}

void expect_golden(const Case& c, const nlohmann::json& g) {
  for (size_t i = 0; i < c.plates.size(); ++i) {
    const nlohmann::json& want = g["plates"][i];
    const PlateAnalysis& a = c.analyses[i];
    const std::string plate = a.name;
    EXPECT_EQ(a.name, want["name"].get<std::string>());
    EXPECT_EQ(a.baseline.first, want["baseline"]["first"].get<size_t>()) << plate;
    EXPECT_EQ(a.baseline.last, want["baseline"]["last"].get<size_t>()) << plate;
    EXPECT_TRUE(a.baseline.found);
    for (int k = 0; k < 3; ++k) {
      near(a.baseline.force[k], want["baseline"]["force"][k], plate + " baseline force");
      near(a.baseline.moment[k], want["baseline"]["moment"][k], plate + " baseline moment");
    }
    EXPECT_EQ(a.sign, want["sign"].get<int>()) << plate;
    near(a.highest, want["highest"], plate + " highest");
    ASSERT_EQ(a.contacts.size(), want["contacts"].size()) << plate;
    for (size_t j = 0; j < a.contacts.size(); ++j) {
      const ContactFigures& f = a.contacts[j];
      const nlohmann::json& w = want["contacts"][j];
      const std::string what = plate + " contact " + std::to_string(j) + " ";
      EXPECT_EQ(f.on, w["on"].get<size_t>()) << what;
      EXPECT_EQ(f.off, w["off"].get<size_t>()) << what;
      for (const auto& [name, got] : std::vector<std::pair<const char*, double>>{
               {"start", f.start}, {"end", f.end}, {"duration", f.duration}, {"peak", f.peak},
               {"time_to_peak", f.time_to_peak}, {"impulse", f.impulse}, {"first_peak", f.first_peak},
               {"first_peak_time", f.first_peak_time}, {"loading_rate", f.loading_rate},
               {"loading_rate_max", f.loading_rate_max}, {"peak_bw", f.peak_bw}, {"loading_rate_bw", f.loading_rate_bw},
               {"loading_rate_max_bw", f.loading_rate_max_bw}}) {
        near(got, w[name], what + name);
      }
    }
    const FreeMoment fm = free_moment(c.plates[i], a, c.options);
    ASSERT_TRUE(fm.error.empty()) << fm.error;
    const nlohmann::json& wf = want["free_moment"];
    const size_t every = golden()["every"].get<size_t>();
    ASSERT_EQ(wf["tz"].size(), (fm.tz.size() + every - 1) / every);
    for (size_t k = 0; k < fm.tz.size(); k += every) {
      if (wf["tz"][k / every].is_null()) {
        EXPECT_TRUE(std::isnan(fm.tz[k])) << plate << " Tz " << k;
      } else {
        // The origin is a least-squares fit (numpy's lstsq, ours the normal equations): 1e-6 N·m.
        EXPECT_NEAR(fm.tz[k], wf["tz"][k / every].get<double>(), 1e-6) << plate << " Tz " << k;
      }
    }
    if (!a.contacts.empty()) {
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(fm.origin[k], wf["origin"][k].get<double>(), 1e-6) << plate;
      EXPECT_LT(fm.residual, 1e-3) << plate;
      EXPECT_TRUE(fm.warnings.empty());
    }
  }
  const Resultant r = resultant(c.plates, c.analyses, c.options);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const size_t every = golden()["every"].get<size_t>();
  for (int j = 0; j < 3; ++j) {
    for (size_t k = 0; k < r.force[j].size(); k += every) near(r.force[j][k], g["resultant"]["force"][j][k / every], "resultant force");
  }
  for (int j = 0; j < 2; ++j) {
    for (size_t k = 0; k < r.cop[j].size(); k += every) {
      const nlohmann::json& w = g["resultant"]["cop"][j][k / every];
      if (w.is_null()) EXPECT_TRUE(std::isnan(r.cop[j][k])) << k;
      else EXPECT_NEAR(r.cop[j][k], w.get<double>(), 1e-9 * std::fabs(w.get<double>())) << "resultant COP " << k;
    }
  }
}

// The running trial (2400 Hz, lab coordinates): the Left plate only hums (no contact), the Right
// one carries every step; figures in body weights of 70 kg.
TEST(AnalysisPlates, RunningTrialIsNumpys) {
  const nlohmann::json& g = golden()["running"];
  const Case c = analysed(g, "samples/");
  ASSERT_EQ(c.analyses.size(), 2u);
  EXPECT_TRUE(c.analyses[0].contacts.empty());
  EXPECT_NE(c.analyses[0].error.find("no load exceeds the threshold of 20 N"), std::string::npos) << c.analyses[0].error;
  EXPECT_EQ(c.analyses[1].contacts.size(), 29u);
  EXPECT_TRUE(c.analyses[1].error.empty()) << c.analyses[1].error;
  expect_golden(c, g);
}

// Events and Info say one unloaded level: the contacts the events come from count from the
// plate analysis's baseline (the same numpy 5.37 and 15.51 N of the running trial's plates).
TEST(AnalysisPlates, EventContactsCountFromTheBaseline) {
  const nlohmann::json& g = golden()["running"];
  const Case c = analysed(g, "samples/");
  for (size_t i = 0; i < c.plates.size(); ++i) {
    const PlateColumns& p = c.plates[i];
    const Contacts contacts = detect_contacts(p.force[2], p.time, p.samples);
    EXPECT_DOUBLE_EQ(contacts.unloaded, c.analyses[i].baseline.force[2]) << p.name;
  }
}

// A plate in its own axes (z down, y along the lab's -y): the load reads positive, and the free
// moment, the resultant's force and COP come back as the foot's, in the lab, with their signs.
TEST(AnalysisPlates, LocalPlateZDownGivesTheFootsLoadAndFreeMomentBack) {
  const nlohmann::json& g = golden()["synthetic"];
  Case c = analysed(g, "plates/");
  ASSERT_EQ(c.plates.size(), 1u);
  EXPECT_TRUE(c.plates[0].local);
  EXPECT_EQ(c.analyses[0].sign, 1);
  std::vector<PlateAnalysis> first = c.analyses;
  std::string error;
  c.options.weight = standing_weight(c.plates, first, 0.1, 0.5, &error);
  EXPECT_TRUE(error.empty()) << error;
  near(c.options.weight, g["weight"], "standing weight");
  EXPECT_NEAR(c.options.weight, 700, 1e-6);
  c.analyses = {analyse_plate(c.plates[0], c.options)};
  expect_golden(c, g);
  const nlohmann::json& truth = g["truth"];
  const size_t every = golden()["every"].get<size_t>();
  const FreeMoment fm = free_moment(c.plates[0], c.analyses[0], c.options);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(fm.origin[k], truth["origin"][k].get<double>(), 1e-6);
  const Resultant r = resultant(c.plates, c.analyses, c.options);
  size_t loaded = 0;
  for (size_t k = 0; k < fm.tz.size(); k += every) {
    if (std::isnan(fm.tz[k])) continue;
    ++loaded;
    EXPECT_NEAR(fm.tz[k], truth["tz"][k / every].get<double>(), 1e-6) << k;
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(r.force[j][k], truth["grf"][j][k / every].get<double>(), 1e-6) << k;
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(r.cop[j][k], truth["cop"][j][k / every].get<double>(), 1e-6) << k;
  }
  EXPECT_GT(loaded, 100u);
  // The standing second is a contact too; the contacts with an impact peak and without.
  ASSERT_EQ(c.analyses[0].contacts.size(), 3u);
  const ContactFigures& run = c.analyses[0].contacts[1];
  EXPECT_NEAR(run.peak_bw, 1800.0 / 700, 1e-3);
  EXPECT_LT(run.first_peak, run.peak);  // the impact bump
  EXPECT_NEAR(c.analyses[0].contacts[2].first_peak, c.analyses[0].contacts[2].peak, 1e-9);  // none
}

TEST(AnalysisPlates, BadInputGetsASentence) {
  const Capture right = open("samples/qtm-running-JDX_S999_run_0021_f_2.tsv");
  PlateColumns p = plate_columns(right);
  PlateOptions high;
  high.threshold = 5000;
  PlateAnalysis a = analyse_plate(p, high);
  EXPECT_TRUE(a.contacts.empty());
  EXPECT_NE(a.error.find("no sample rises more than the threshold of 5000 N above its baseline"), std::string::npos) << a.error;
  EXPECT_NE(a.error.find("the highest load is 20"), std::string::npos) << a.error;  // 2,020 N

  p.moment = {nullptr, nullptr, nullptr};
  a = analyse_plate(p);
  EXPECT_EQ(a.contacts.size(), 29u);  // contacts need only Force_Z
  const FreeMoment fm = free_moment(p, a);
  EXPECT_TRUE(fm.tz.empty());
  EXPECT_EQ(fm.error,
            "The plate 'Right' has no Moment_X, Moment_Y, Moment_Z column: the free moment needs the force, moment and COP "
            "columns (contacts, peaks, impulses and loading rates need only Force_Z).");

  p.force[2] = nullptr;
  EXPECT_NE(analyse_plate(p).error.find("has no vertical force (Force_Z) column"), std::string::npos);

  PlateOptions window;
  window.baseline_from = 100;
  window.baseline_to = 101;
  EXPECT_EQ(analyse_plate(plate_columns(right), window).error, "The plate 'Right' has no sample in the baseline window 100 to 101 s.");
  std::string error;
  EXPECT_TRUE(std::isnan(standing_weight({plate_columns(right)}, {analyse_plate(plate_columns(right))}, 50, 60, &error)));
  EXPECT_EQ(error, "The plate 'Right' has no sample in the standing range 50 to 60 s.");
}

// A baseline window given: each channel's mean there, not found.
TEST(AnalysisPlates, AGivenBaselineWindowIsTheChannelsMeanThere) {
  const Capture right = open("samples/qtm-running-JDX_S999_run_0021_f_2.tsv");
  const PlateColumns p = plate_columns(right);
  PlateOptions o;
  o.baseline_from = 0.3;
  o.baseline_to = 0.35;
  const PlateAnalysis a = analyse_plate(p, o);
  EXPECT_FALSE(a.baseline.found);
  double sum = 0;
  size_t count = 0;
  for (size_t k = 0; k < p.samples; ++k) {
    if (p.time[k] >= 0.3 && p.time[k] < 0.35) sum += p.force[2][k], ++count;
  }
  EXPECT_EQ(a.baseline.last - a.baseline.first, count);
  EXPECT_NEAR(a.baseline.force[2], sum / count, 1e-9);
}

// The SPECs grf:PLATE[:KG] and freemoment:PLATE (what `sixdof derive` and the viewer plot) are
// the figures above: the resultant of the one plate, the free moment.
TEST(AnalysisPlates, SpecsAreTheZeroedForceAndTheFreeMoment) {
  const Capture right = open("samples/qtm-running-JDX_S999_run_0021_f_2.tsv");
  const PlateColumns p = plate_columns(right);
  const PlateAnalysis a = analyse_plate(p);
  const FreeMoment fm = free_moment(p, a);
  const Resultant r = resultant({p}, {a});
  const DeriveResult tz = derive(right, "freemoment:Right");
  ASSERT_TRUE(tz) << tz.error;
  ASSERT_EQ(tz.derived.columns.size(), 1u);
  EXPECT_EQ(tz.derived.columns[0].unit, "N\u00b7m");
  EXPECT_EQ(tz.derived.items[0].plate, true);
  EXPECT_EQ(tz.derived.label.rfind("Right free moment (Tz at the COP), zeroed over ", 0), 0u) << tz.derived.label;
  size_t defined = 0;
  for (size_t k = 0; k < fm.tz.size(); ++k) {
    if (std::isnan(fm.tz[k])) {
      EXPECT_TRUE(std::isnan(tz.derived.columns[0].values[k]));
      continue;
    }
    ++defined;
    EXPECT_EQ(tz.derived.columns[0].values[k], fm.tz[k]);
  }
  EXPECT_GT(defined, 10000u);
  const DeriveResult f = derive(right, "grf:Right:70");
  ASSERT_TRUE(f) << f.error;
  ASSERT_EQ(f.derived.columns.size(), 3u);
  EXPECT_EQ(f.derived.columns[2].name, "grf:Right:70 Fz");
  EXPECT_EQ(f.derived.columns[2].unit, "BW");
  for (size_t k = 0; k < r.force[2].size(); k += 97) EXPECT_DOUBLE_EQ(f.derived.columns[2].values[k], r.force[2][k] / (70 * kGravity));
  const DeriveResult n = derive(right, "grf:Right");
  ASSERT_TRUE(n);
  EXPECT_EQ(n.derived.columns[2].unit, "N");
  EXPECT_GT(*std::max_element(n.derived.columns[2].values.begin(), n.derived.columns[2].values.end()), 1900);  // up under a foot

  const DeriveResult none = derive(right, "freemoment:Left");
  EXPECT_EQ(none.code, "UNKNOWN_PLATE");
  EXPECT_EQ(none.error, "The SPEC 'freemoment:Left' names the force plate 'Left', which this file does not have; its force plates are 'Right' (a force export has one).");
  EXPECT_EQ(derive(right, "grf:Right:heavy").code, "BAD_MASS");
  Capture no_moments = open("samples/qtm-running-JDX_S999_run_0021_f_2.tsv");
  no_moments.force_plates[0].moment = {-1, -1, -1};
  const DeriveResult missing = derive(no_moments, "freemoment:Right");
  EXPECT_EQ(missing.code, "NO_COLUMNS");
  EXPECT_NE(missing.error.find("has no Moment_X, Moment_Y, Moment_Z column"), std::string::npos) << missing.error;
  ParsedSpec parsed;
  ASSERT_FALSE(parse_spec(right, "grf:Right", &parsed));
  EXPECT_EQ(parsed.uses.plates, std::vector<size_t>{0});
  EXPECT_TRUE(parsed.uses.time);
}

}  // namespace
}  // namespace sixdof::analysis
