// The SPEC layer: every kind on real files, column names, the file's own angles reproduced by
// angles:BODY, and a full sentence for each kind of bad SPEC.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <iostream>

#include "sixdof/analysis.h"
#include "sixdof/spec.h"
#include "test_util.h"

namespace sixdof::analysis {
namespace {

Capture load(const std::string& rel) {
  ParseResult r = test::parse_file(rel);
  EXPECT_FALSE(r.error) << r.error.message;
  return std::move(r.capture);
}

Capture demo() { return test::demo_capture(); }

std::vector<std::string> names(const Derived& d) {
  std::vector<std::string> n;
  for (const Column& c : d.columns) n.push_back(c.name);
  return n;
}

TEST(AnalysisSpec, AnglesOfEachBodyReproduceTheFileColumns) {
  for (const char* file : {"fixtures/6d-2010-leading-space.tsv", "fixtures/6d-2022-origins.tsv", "fixtures/6d-custom-angles.tsv",
                           "fixtures/6d-file-version-2.tsv", "fixtures/6d-no-header.tsv", "fixtures/6d-null-strings.tsv",
                           "fixtures/6d-seed-11-line.tsv", "fixtures/6d-smpte.tsv", "fixtures/6d-trimmed-events.tsv",
                           "samples/synthetic-6d-two-bodies.tsv", "demo"}) {
    const Capture c = std::string(file) == "demo" ? demo() : load(file);
    for (const Body& b : c.bodies) {
      const DeriveResult r = derive(c, "angles:" + b.name);
      ASSERT_TRUE(r) << r.error;
      ASSERT_EQ(r.derived.columns.size(), 3u);
      size_t checked = 0;
      for (size_t k = 0; k < c.frame_count(); ++k) {
        for (int i = 0; i < 3; ++i) {
          const double got = r.derived.columns[i].values[k], want = b.angles[i][k];
          if (!b.tracked[k]) {
            EXPECT_TRUE(std::isnan(got)) << file << " " << b.name << " " << k;
            continue;
          }
          double d = std::fmod(got - want, 360.0);
          d = d > 180 ? d - 360 : d < -180 ? d + 360 : d;
          // Rot[] printed to 5 decimals bounds the agreement (see analysis_convention_test).
          EXPECT_LE(std::abs(d), 0.002) << file << " " << b.name << " frame " << k;
          ++checked;
        }
      }
      if (b.name != "Body C") EXPECT_GT(checked, 0u) << file << " " << b.name;  // Body C is never tracked
    }
  }
}

TEST(AnalysisSpec, LabelsSayWhichConvention) {
  const Capture c = load("fixtures/6d-2010-leading-space.tsv");
  const DeriveResult r = derive(c, "angles:RB1");
  ASSERT_TRUE(r);
  EXPECT_EQ(r.derived.label, "RB1 angles, ZYX (the file's own), deg");
  EXPECT_EQ(names(r.derived), (std::vector<std::string>{"angles:RB1 Z", "angles:RB1 Y", "angles:RB1 X"}));
  const DeriveResult z = derive(c, "angles:RB1:ZXZ");
  ASSERT_TRUE(z);
  EXPECT_EQ(names(z.derived), (std::vector<std::string>{"angles:RB1:ZXZ Z", "angles:RB1:ZXZ X", "angles:RB1:ZXZ Z2"}));
  const Capture none = load("fixtures/6d-null-strings.tsv");
  const DeriveResult n = derive(none, "angles:Body C");
  ASSERT_TRUE(n);
  EXPECT_EQ(n.derived.label, "Body C angles, XYZ (no convention found in the file), deg");
}

TEST(AnalysisSpec, EveryKindOnTheDemo) {
  const Capture c = demo();
  const size_t frames = c.frame_count();
  struct Want {
    const char* spec;
    size_t columns;
  };
  for (const Want& w : {Want{"angles:gimbal", 3}, Want{"angles:aircraft:zyx", 3}, Want{"relative:gimbal:aircraft", 6},
                        Want{"relative:gimbal:aircraft:ZYX", 6}, Want{"velocity:aircraft", 3}, Want{"velocity:aircraft:10", 3},
                        Want{"speed:gimbal:0", 1}, Want{"acceleration:aircraft:6.5", 3}, Want{"angvel:aircraft", 3},
                        Want{"angvel:aircraft:local", 3}, Want{"distance:gimbal:aircraft", 1},
                        Want{"angle3:gimbal:aircraft:gimbal", 1}}) {
    const DeriveResult r = derive(c, w.spec);
    ASSERT_TRUE(r) << w.spec << ": " << r.error;
    EXPECT_EQ(r.derived.spec, w.spec);
    ASSERT_EQ(r.derived.columns.size(), w.columns) << w.spec;
    size_t defined = 0;
    for (const Column& col : r.derived.columns) {
      EXPECT_EQ(col.name.rfind(std::string(w.spec) + (w.columns > 1 ? " " : ""), 0), 0u) << col.name;
      ASSERT_EQ(col.values.size(), frames);
      for (double v : col.values) defined += std::isfinite(v);
    }
    if (std::string(w.spec).rfind("angle3", 0) != 0) EXPECT_GT(defined, frames * w.columns * 9 / 10) << w.spec;
  }
  EXPECT_EQ(names(derive(c, "relative:gimbal:aircraft").derived),
            (std::vector<std::string>{"relative:gimbal:aircraft x", "relative:gimbal:aircraft y", "relative:gimbal:aircraft z",
                                      "relative:gimbal:aircraft X", "relative:gimbal:aircraft Y", "relative:gimbal:aircraft Z"}));
  EXPECT_EQ(derive(c, "velocity:aircraft:10").derived.label, "aircraft velocity, low-pass 10 Hz, mm/s");
  // The gimbal relative to itself: zero position and angles wherever it is tracked.
  const DeriveResult self = derive(c, "relative:gimbal:gimbal");
  ASSERT_TRUE(self);
  for (size_t k = 0; k < frames; ++k) {
    if (!c.bodies[0].tracked[k]) continue;
    for (const Column& col : self.derived.columns) EXPECT_NEAR(col.values[k], 0, 1e-9);
  }
  // Speed is the norm of the velocity, frame by frame.
  const DeriveResult v = derive(c, "velocity:aircraft"), s = derive(c, "speed:aircraft");
  for (size_t k = 0; k < frames; ++k) {
    const double vx = v.derived.columns[0].values[k], vy = v.derived.columns[1].values[k], vz = v.derived.columns[2].values[k];
    if (std::isnan(vx)) EXPECT_TRUE(std::isnan(s.derived.columns[0].values[k]));
    else EXPECT_NEAR(s.derived.columns[0].values[k], std::sqrt(vx * vx + vy * vy + vz * vz), 1e-9);
  }
}

// Several SPECs through one DeriveContext (the CLI's and deriveSeries's lists): each result is
// derive()'s alone, to the bit, whatever the order, with repeats, filters and other kinds between;
// and the context computes a point's differences once for its SPECs of one ITEM[:HZ].
TEST(AnalysisSpec, AContextGivesEachSpecsOwnResult) {
  const Capture c = demo();
  const size_t frames = c.frame_count();
  const std::vector<std::string> specs = {
      "acceleration:aircraft", "angvel:aircraft", "velocity:aircraft",  "speed:aircraft:8",
      "velocity:aircraft:8",   "velocity:aircraft", "acceleration:aircraft:8", "distance:gimbal:aircraft",
      "speed:aircraft:8",      "velocity:gimbal:0", "acceleration:gimbal:0", "velocity:nobody"};
  DeriveContext context;
  for (const std::string& s : specs) context.expect(s);
  for (const std::string& s : specs) {
    const DeriveResult alone = derive(c, s), shared = derive(c, s, frames, &context);
    ASSERT_EQ(bool(alone), bool(shared)) << s;
    EXPECT_EQ(alone.error, shared.error) << s;
    EXPECT_EQ(alone.derived.label, shared.derived.label) << s;
    EXPECT_EQ(alone.derived.warnings, shared.derived.warnings) << s;
    ASSERT_EQ(alone.derived.columns.size(), shared.derived.columns.size()) << s;
    for (size_t i = 0; i < alone.derived.columns.size(); ++i) {
      const Array<double>& a = alone.derived.columns[i].values;
      const Array<double>& b = shared.derived.columns[i].values;
      ASSERT_EQ(a.size(), frames) << s;
      ASSERT_EQ(b.size(), frames) << s;
      EXPECT_EQ(std::memcmp(a.data(), b.data(), frames * sizeof(double)), 0) << s << " column " << i;
    }
  }
  // Every output asked for was handed out: nothing is left held.
  EXPECT_TRUE(context.kept.empty());
  // Velocity then acceleration of one point: the second comes from the first's computation.
  DeriveContext two;
  two.expect("velocity:aircraft");
  two.expect("acceleration:aircraft");
  ASSERT_TRUE(derive(c, "velocity:aircraft", frames, &two));
  ASSERT_EQ(two.kept.size(), 1u);
  EXPECT_EQ(two.kept[0].first, "aircraft");
  EXPECT_EQ(two.kept[0].second.acceleration.v[0].size(), frames);
  EXPECT_TRUE(two.kept[0].second.velocity.v[0].empty());
  ASSERT_TRUE(derive(c, "acceleration:aircraft", frames, &two));
  EXPECT_TRUE(two.kept.empty());
}

// Settings that leave the data as it was, or nearly nothing of it, say so: a gap limit shorter
// than every gap, a cutoff under one cycle of the longest stretch. Sensible ones say nothing.
TEST(AnalysisSpec, SettingsThatDoLittleSaySo) {
  const Capture c = demo();
  const DeriveResult unfilled = derive(c, "filled:aircraft:linear:0.1");
  ASSERT_TRUE(unfilled);
  EXPECT_EQ(unfilled.derived.warnings,
            std::vector<std::string>{"aircraft: 1 gap longer than 0.1 s is left unfilled (the longest 90 frames, 0.3 s)."});
  const DeriveResult filled = derive(c, "filled:aircraft");
  ASSERT_TRUE(filled);
  EXPECT_TRUE(filled.derived.warnings.empty());
  const DeriveResult low = derive(c, "speed:aircraft:1e-9");
  ASSERT_TRUE(low);
  ASSERT_EQ(low.derived.warnings.size(), 1u);
  EXPECT_EQ(low.derived.warnings[0],
            "aircraft: The cutoff 1e-09 Hz is below one cycle over the longest tracked stretch (11.3 s): the filter "
            "leaves little but each stretch's trend.");
  for (const char* ok : {"speed:aircraft:0.1", "velocity:aircraft:8", "acceleration:gimbal:2"}) {
    const DeriveResult r = derive(c, ok);
    ASSERT_TRUE(r) << ok;
    EXPECT_TRUE(r.derived.warnings.empty()) << ok << ": " << (r.derived.warnings.empty() ? "" : r.derived.warnings[0]);
  }
}

// scripts/make-demo.mjs: the aircraft's attitude in the gimbal's frame (XYZ, degrees) and its
// origin there (pivot + R * cg), as the generator defines them before its noise and rounding.
double bump(double t, double t0, double t1) {
  return t <= t0 || t >= t1 ? 0 : 0.5 - 0.5 * std::cos(2 * M_PI * (t - t0) / (t1 - t0));
}
double doublet(double t, double t0, double t1) {
  return t <= t0 || t >= t1 ? 0 : std::sin(2 * M_PI * (t - t0) / (t1 - t0)) * bump(t, t0 - 0.2, t1 + 0.2);
}
std::array<double, 3> demo_relative_angles(double t) {
  const double roll = 38 * doublet(t, 1.0, 3.0) + 32 * bump(t, 8.0, 12.0) +
                      6 * std::sin(2 * M_PI * 1.3 * t) * bump(t, 12.5, 16.5) + 1.2 * std::sin(2 * M_PI * 2.1 * t);
  const double pitch = 22 * doublet(t, 4.0, 6.5) + 8 * bump(t, 8.0, 12.0) +
                       4 * std::sin(2 * M_PI * 0.9 * t + 0.5) * bump(t, 12.5, 16.5) + 0.8 * std::sin(2 * M_PI * 1.7 * t);
  const double yaw = 15 * doublet(t, 6.8, 8.0) + 20 * bump(t, 8.0, 12.0) + 0.5 * std::sin(2 * M_PI * 1.1 * t);
  return {roll, pitch, yaw};
}

TEST(AnalysisSpec, DemoAircraftInGimbalIsTheGeneratorsRelativeMotion) {
  const Capture c = demo();
  const DeriveResult r = derive(c, "relative:gimbal:aircraft");
  ASSERT_TRUE(r) << r.error;
  const Eigen::Vector3d pivot(0, 0, 420), cg(-60, 0, 15);
  double worst_angle = 0, worst_mm = 0;
  size_t checked = 0;
  for (size_t k = 0; k < c.frame_count(); ++k) {
    const double t = static_cast<double>(k) / 300.0;  // the generator's time (Time is printed to 5 decimals)
    if (!c.bodies[1].tracked[k]) {
      for (const Column& col : r.derived.columns) EXPECT_TRUE(std::isnan(col.values[k])) << k;
      continue;
    }
    const std::array<double, 3> a = demo_relative_angles(t);
    const Eigen::Matrix3d rel = (Eigen::AngleAxisd(a[0] * M_PI / 180, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(a[1] * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(a[2] * M_PI / 180, Eigen::Vector3d::UnitZ())).toRotationMatrix();
    const Eigen::Vector3d p = pivot + rel * cg;
    for (int i = 0; i < 3; ++i) {
      worst_mm = std::max(worst_mm, std::abs(r.derived.columns[i].values[k] - p[i]));
      worst_angle = std::max(worst_angle, std::abs(r.derived.columns[3 + i].values[k] - a[i]));
    }
    ++checked;
  }
  EXPECT_EQ(checked, c.frame_count() - 90);  // frames 3391..3480 are the generator's gap
  // The generator adds ~0.001 deg of attitude noise and 0.04 / 0.07 mm of position noise per body.
  EXPECT_LT(worst_angle, 0.01);
  EXPECT_LT(worst_mm, 0.6);
  std::cout << "[ demo ] aircraft in gimbal vs generator: max " << worst_angle << " deg, " << worst_mm << " mm\n";
}

// A marker accelerating at 1000 mm/s^2 exactly, 300 Hz, Time printed to 5 decimals as QTM prints
// it: acceleration:M is 1000 at every interior frame, velocity 1000 t. Differences on the printed
// times put a pattern of up to 900 mm/s^2 (at 1000 mm/s) into it; derive() takes them on the
// grid the column rounds (grid_time). Frames 100 and 101 are dropped (the frame numbers skip).
TEST(AnalysisSpec, DifferencesOnAPrintedTimeBaseAreTakenOnItsGrid) {
  Capture c;
  c.metadata.frequency = 300;
  const size_t n = 600;
  Marker m;
  m.name = "M";
  m.x = Array<double>(n);
  m.y = Array<double>(n);
  m.z = Array<double>(n);
  m.tracked = Array<uint8_t>(n);
  c.time = Array<double>(n);
  c.frame = Array<int32_t>(n);
  std::vector<double> exact(n);
  for (size_t k = 0; k < n; ++k) {
    const size_t j = k < 100 ? k : k + 2;
    exact[k] = static_cast<double>(j) / 300;
    char printed[32];
    std::snprintf(printed, sizeof printed, "%.5f", exact[k]);
    c.time[k] = std::strtod(printed, nullptr);
    c.frame[k] = static_cast<int32_t>(j + 1);
    m.x[k] = 500 * exact[k] * exact[k];
    m.y[k] = -20 * exact[k];
    m.z[k] = 3;
    m.tracked[k] = 1;
  }
  c.markers.push_back(std::move(m));
  const DeriveResult a = derive(c, "acceleration:M");
  const DeriveResult v = derive(c, "velocity:M");
  ASSERT_TRUE(a) << a.error;
  ASSERT_TRUE(v) << v.error;
  size_t checked = 0;
  for (size_t k = 1; k + 1 < n; ++k) {
    EXPECT_NEAR(a.derived.columns[0].values[k], 1000, 1e-4) << k;
    EXPECT_NEAR(a.derived.columns[1].values[k], 0, 1e-4) << k;
    EXPECT_NEAR(v.derived.columns[0].values[k], 1000 * exact[k], 1e-6) << k;
    EXPECT_NEAR(v.derived.columns[1].values[k], -20, 1e-6) << k;
    ++checked;
  }
  EXPECT_EQ(checked, n - 2);
}

TEST(AnalysisSpec, GridTimeUnroundsOnlyARoundedGrid) {
  std::vector<double> printed = {0.00833, 0.01667, 0.025, 0.03333, std::nan(""), 0.05, 0.05833};  // 120 Hz, 5 decimals
  std::vector<double> out;
  ASSERT_TRUE(grid_time(printed.data(), printed.size(), 120, &out));
  for (size_t k = 0; k < printed.size(); ++k) {
    if (k == 4) {
      EXPECT_TRUE(std::isnan(out[k]));
      continue;
    }
    EXPECT_DOUBLE_EQ(out[k] - out[0], static_cast<double>(k) / 120) << k;
  }
  // Already the grid (to 1e-9 of a period), not this rate, another clock's jitter, no rate: left alone.
  const std::vector<double> grid = {0, 0.01, 0.02, 0.03};
  out.assign(1, -1);
  EXPECT_FALSE(grid_time(grid.data(), grid.size(), 100, &out));
  EXPECT_FALSE(grid_time(printed.data(), printed.size(), 100, &out));
  const std::vector<double> jitter = {0, 0.0101, 0.0199, 0.0302};
  EXPECT_FALSE(grid_time(jitter.data(), jitter.size(), 100, &out));
  EXPECT_FALSE(grid_time(printed.data(), printed.size(), 0, &out));
  EXPECT_FALSE(grid_time(printed.data(), printed.size(), std::nan(""), &out));
  EXPECT_EQ(out, std::vector<double>{-1});
}

TEST(AnalysisSpec, MarkersAndNamesWithColons) {
  Capture c = load("samples/qtm-3d-2014-two-markers.tsv");
  ASSERT_EQ(c.markers.size(), 2u);
  const std::string a = c.markers[0].name, b = c.markers[1].name;
  const DeriveResult d = derive(c, "distance:" + a + ":" + b);
  ASSERT_TRUE(d) << d.error;
  const DeriveResult v = derive(c, "speed:" + a + ":12");
  ASSERT_TRUE(v) << v.error;
  EXPECT_FALSE(v.derived.columns[0].values.empty());
  c.markers[0].name = "left:knee";
  const DeriveResult colon = derive(c, "distance:left:knee:" + b);
  ASSERT_TRUE(colon) << colon.error;
  EXPECT_EQ(colon.derived.label, "distance left:knee to " + b + ", mm");
}

TEST(AnalysisSpec, BadSpecsGetASentence) {
  const Capture c = demo();
  struct Bad {
    const char* spec;
    std::vector<const char*> says;
  };
  for (const Bad& b : std::vector<Bad>{
           {"angles:plane", {"'plane'", "'gimbal', 'aircraft'"}},
           {"angles:gimbal:XYY", {"'XYY'", "XYZ", "zyz", "intrinsic"}},
           {"angles:gimbal:xYz", {"'xYz'"}},
           {"speed:nose", {"'nose'", "neither a body nor a marker", "'gimbal', 'aircraft'"}},
           {"velocity:aircraft:fast", {"'fast'", "Hz"}},
           {"velocity:aircraft:200", {"half the sampling rate"}},
           {"angvel:aircraft:sideways", {"'sideways'", "'global' or 'local'"}},
           {"relative:gimbal:plane", {"'plane'", "'gimbal', 'aircraft'"}},
           {"relative:gimbal:aircraft:QQQ", {"'QQQ'"}},
           {"distance:gimbal", {"distance:P:Q"}},
           {"angle3:gimbal:aircraft:tail", {"'tail'"}},
           {"jerk:aircraft", {"'jerk'", "angles, relative, velocity"}},
           {"angles:", {"nothing"}},
           {"", {"not one of"}},
       }) {
    const DeriveResult r = derive(c, b.spec);
    ASSERT_FALSE(r) << b.spec;
    EXPECT_EQ(r.error.back(), '.') << r.error;
    EXPECT_NE(r.error.find(std::string("'") + b.spec + "'"), std::string::npos) << r.error;
    for (const char* s : b.says) EXPECT_NE(r.error.find(s), std::string::npos) << b.spec << ": " << r.error;
  }
}

}  // namespace
}  // namespace sixdof::analysis
