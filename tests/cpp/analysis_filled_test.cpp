// The filled:ITEM SPEC: cubic and linear positions and SLERP rotations against SciPy
// (CubicSpline, np.interp, Slerp; golden data from scripts/make-analysis-golden.py), the longest
// gap in seconds on the demo, the 0/1 filled column, measured frames untouched, bad SPECs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "sixdof/analysis.h"
#include "sixdof/spec.h"
#include "test_util.h"

namespace sixdof::analysis {
namespace {

const double kNaN = std::nan("");

Capture demo() { return test::demo_capture(); }

double num(const nlohmann::json& v) { return v.is_null() ? kNaN : v.get<double>(); }

// fill.json as a capture: body "rig" (position and rotation, no angle columns) and marker "tip"
// (the same positions), at the golden's FREQUENCY.
Capture golden_capture(const nlohmann::json& g) {
  Capture c;
  c.kind = Kind::k6D;
  c.metadata.frequency = g["frequency"].get<double>();
  const size_t n = g["time"].size();
  c.frame.resize(n);
  c.time.resize(n);
  Body b;
  b.name = "rig";
  Marker m;
  m.name = "tip";
  for (Array<double>* a :
       {&b.x, &b.y, &b.z, &m.x, &m.y, &m.z, &b.angles[0], &b.angles[1], &b.angles[2]})
    a->resize(n);
  b.rotation.resize(9 * n);
  b.tracked.resize(n);
  m.tracked.resize(n);
  for (size_t k = 0; k < n; ++k) {
    c.frame[k] = static_cast<int32_t>(k + 1);
    c.time[k] = g["time"][k].get<double>();
    const bool tracked = !g["p"][0][k].is_null();
    b.tracked[k] = m.tracked[k] = tracked;
    b.x[k] = m.x[k] = num(g["p"][0][k]);
    b.y[k] = m.y[k] = num(g["p"][1][k]);
    b.z[k] = m.z[k] = num(g["p"][2][k]);
    for (int i = 0; i < 3; ++i) b.angles[i][k] = kNaN;
    for (int i = 0; i < 9; ++i)
      b.rotation[9 * k + i] = tracked ? g["rotation"][k][i].get<double>() : kNaN;
  }
  c.bodies.push_back(std::move(b));
  c.markers.push_back(std::move(m));
  return c;
}

const nlohmann::json& golden() {
  static const nlohmann::json g =
      nlohmann::json::parse(test::read_file(test::data_path("golden/analysis/fill.json")));
  return g;
}

std::vector<uint8_t> golden_flags(const nlohmann::json& g) {
  std::vector<uint8_t> f(g["time"].size(), 0);
  for (const auto& gap : g["filled_gaps"]) {
    for (size_t k = gap[0].get<size_t>(); k < gap[1].get<size_t>(); ++k) f[k] = 1;
  }
  return f;
}

// x, y, z of a filled SPEC against a golden method ("cubic" or "linear"), and its filled column.
void expect_positions(const DeriveResult& r, const nlohmann::json& g, const char* method) {
  ASSERT_TRUE(r) << r.error;
  const std::vector<uint8_t> flags = golden_flags(g);
  const Column& filled = r.derived.columns.back();
  EXPECT_EQ(filled.name, r.derived.spec + " filled");
  size_t compared = 0;
  for (size_t k = 0; k < flags.size(); ++k) {
    EXPECT_EQ(filled.values[k], flags[k] ? 1.0 : 0.0) << k;
    for (int c = 0; c < 3; ++c) {
      const double want = num(g[method][c][k]), got = r.derived.columns[c].values[k];
      if (std::isnan(want)) {
        EXPECT_TRUE(std::isnan(got)) << method << " frame " << k;
      } else if (!flags[k]) {
        EXPECT_EQ(got, want) << "a measured sample is kept as it is, frame " << k;
      } else {
        EXPECT_NEAR(got, want, 1e-9 * std::max(1.0, std::abs(want)))
            << method << " frame " << k << " axis " << c;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 3u * (2 + 5 + 9 + 3 + 3));
}

TEST(AnalysisFilledSpec, CubicAndLinearPositionsAreScipys) {
  const nlohmann::json& g = golden();
  const Capture c = golden_capture(g);
  // 0.1 s at 100 Hz: gaps of up to 10 frames; the 15-frame gap and the ends stay gaps.
  expect_positions(derive(c, "filled:tip:cubic:0.1"), g, "cubic");
  expect_positions(derive(c, "filled:tip:linear:0.1"), g, "linear");
  expect_positions(derive(c, "filled:tip:0.1"), g, "linear");
  // The method changes the filled values: the test can tell cubic from linear.
  const DeriveResult cu = derive(c, "filled:tip:cubic:0.1"), li = derive(c, "filled:tip:0.1");
  EXPECT_GT(std::abs(cu.derived.columns[0].values[74] - li.derived.columns[0].values[74]), 0.5);
}

TEST(AnalysisFilledSpec, BodyRotationIsScipysSlerp) {
  const nlohmann::json& g = golden();
  const Capture c = golden_capture(g);
  const DeriveResult r = derive(c, "filled:rig:cubic:0.1");
  expect_positions(r, g, "cubic");
  ASSERT_EQ(r.derived.columns.size(), 7u);                         // x y z, three angles, filled
  EXPECT_EQ(r.derived.columns[3].name, "filled:rig:cubic:0.1 X");  // no convention in the file: XYZ
  EXPECT_EQ(
      r.derived.label,
      "rig gap-filled (cubic, rotation by SLERP, gaps up to 0.1 s): position mm, angles XYZ deg");
  Sequence xyz;
  ASSERT_TRUE(parse_sequence("XYZ", &xyz));
  size_t filled = 0;
  for (size_t k = 0; k < g["time"].size(); ++k) {
    const nlohmann::json& m = g["slerp"][k];
    if (m.is_null()) {
      EXPECT_TRUE(std::isnan(r.derived.columns[3].values[k])) << k;
      continue;
    }
    double r9[9];
    for (int i = 0; i < 9; ++i) r9[i] = m[i].get<double>();
    const std::array<double, 3> want = euler_angles(r9, xyz);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(r.derived.columns[3 + i].values[k], want[i], 1e-8) << "frame " << k;
    filled += r.derived.columns.back().values[k] == 1.0;
  }
  EXPECT_EQ(filled, 22u);
}

TEST(AnalysisFilledSpec, TheLongestGapIsInSecondsOnTheDemo) {
  const Capture c = demo();  // the aircraft's gap: frames 3391..3480, 90 frames at 300 Hz = 0.3 s
  auto filled_frames = [&](const char* spec) {
    const DeriveResult r = derive(c, spec);
    EXPECT_TRUE(r) << r.error;
    std::vector<int32_t> out;
    for (size_t k = 0; k < c.frame_count(); ++k) {
      if (r.derived.columns.back().values[k] == 1.0) out.push_back(c.frame[k]);
    }
    return out;
  };
  EXPECT_TRUE(filled_frames("filled:aircraft:linear:0.299").empty());
  const std::vector<int32_t> f = filled_frames("filled:aircraft:linear:0.3");
  ASSERT_EQ(f.size(), 90u);
  EXPECT_EQ(f.front(), 3391);
  EXPECT_EQ(f.back(), 3480);
  EXPECT_EQ(filled_frames("filled:aircraft"), f);       // 0.5 s when absent
  EXPECT_TRUE(filled_frames("filled:gimbal").empty());  // never lost

  // Measured frames: the file's positions and the angles of angles:aircraft, bit for bit.
  const DeriveResult r = derive(c, "filled:aircraft:cubic");
  const DeriveResult a = derive(c, "angles:aircraft");
  ASSERT_TRUE(r && a);
  EXPECT_EQ(r.derived.label,
            "aircraft gap-filled (cubic, rotation by SLERP, gaps up to 0.5 s): position mm, angles "
            "XYZ (the file's own) deg");
  const Body& b = c.bodies[1];
  for (size_t k = 0; k < c.frame_count(); ++k) {
    if (!b.tracked[k]) {
      EXPECT_TRUE(std::isfinite(r.derived.columns[0].values[k]) &&
                  std::isfinite(r.derived.columns[5].values[k]))
          << k;
      continue;
    }
    EXPECT_EQ(r.derived.columns[0].values[k], b.x[k]);
    EXPECT_EQ(r.derived.columns[2].values[k], b.z[k]);
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(r.derived.columns[3 + i].values[k], a.derived.columns[i].values[k]) << k;
  }
}

TEST(AnalysisFilledSpec, BadSpecsGetASentence) {
  const Capture c = demo();
  struct Bad {
    const char* spec;
    std::vector<const char*> says;
  };
  for (const Bad& b : std::vector<Bad>{
           {"filled:wing", {"'wing'", "neither a body nor a marker", "'gimbal', 'aircraft'"}},
           {"filled:aircraft:slerp", {"'slerp'", "'linear' or 'cubic'", "always filled by SLERP"}},
           {"filled:aircraft:quadratic", {"'quadratic'", "'linear' or 'cubic'"}},
           {"filled:aircraft:cubic:soon", {"'soon'", "seconds"}},
           {"filled:aircraft:cubic:-1", {"'-1'", "seconds"}},
           {"filled:aircraft:-1", {"'-1'", "'linear' or 'cubic'"}},
           {"filled:", {"nothing"}},
       }) {
    const DeriveResult r = derive(c, b.spec);
    ASSERT_FALSE(r) << b.spec;
    EXPECT_EQ(r.error.back(), '.') << r.error;
    EXPECT_NE(r.error.find(std::string("'") + b.spec + "'"), std::string::npos) << r.error;
    for (const char* s : b.says)
      EXPECT_NE(r.error.find(s), std::string::npos) << b.spec << ": " << r.error;
  }
  // A huge maximum gap is every gap, not an overflow.
  const DeriveResult huge = derive(c, "filled:aircraft:linear:1e300");
  ASSERT_TRUE(huge) << huge.error;
}

}  // namespace
}  // namespace sixdof::analysis
