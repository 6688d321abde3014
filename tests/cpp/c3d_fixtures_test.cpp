// The C3D fixtures written by tests/data/c3d/make_c3d.py, an independent writer: every processor
// type and storage holds the same trial with known values (markers with gaps, analog with OFFSET,
// SCALE and GEN_SCALE, plates of types 1, 2 and 3, events with contexts, ROTATION segments), and
// the shapes past the 16-bit limits (LABELS2, more than 65,535 frames).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sixdof/c3d.h"
#include "test_util.h"

namespace sixdof::test {
namespace {

using nlohmann::json;

C3d read_generated(const std::string& name) {
  const std::string bytes = read_file(data_path("c3d/generated/" + name));
  C3dResult r = parse_c3d(bytes.data(), bytes.size());
  EXPECT_FALSE(r.error) << name << ": " << r.error.message;
  return std::move(r.c3d);
}

std::string key(const Capture& c, const char* k) {
  const KeyValue* kv = c.metadata.find(k);
  return kv && !kv->values.empty() ? kv->values[0] : std::string("(none)");
}

class Generated : public ::testing::TestWithParam<const char*> {};

TEST_P(Generated, ReadsTheTrialItWasWrittenWith) {
  const std::string name = GetParam();
  const bool integer = name.find("-int.c3d") != std::string::npos;
  const double tol = integer ? 0 : 1e-5;  // float files hold metres: 24 bits of them
  const C3d c = read_generated(name);
  const Capture& p = c.points;
  ASSERT_EQ(p.kind, Kind::k3D);
  ASSERT_EQ(p.frame_count(), 20u);
  EXPECT_EQ(p.metadata.frequency, 100);
  EXPECT_EQ(p.time[19], 0.19);
  ASSERT_EQ(p.markers.size(), 3u);
  EXPECT_EQ(p.markers[2].name, "SACR");
  EXPECT_EQ(key(p, "C3D_POINT_UNITS"), integer ? "cm, converted to mm" : "m, converted to mm");
  EXPECT_EQ(key(p, "SUBJECTS:NAMES"), "Test Subject");
  for (size_t m = 0; m < 3; ++m) {
    for (size_t f = 0; f < 20; ++f) {
      const Marker& mk = p.markers[m];
      if (m == 1 && f % 10 == 3) {
        EXPECT_EQ(mk.tracked[f], 0);
        EXPECT_TRUE(std::isnan(mk.x[f]) && std::isnan(mk.y[f]) && std::isnan(mk.z[f]));
        continue;
      }
      ASSERT_EQ(mk.tracked[f], 1);
      EXPECT_NEAR(mk.x[f], 2.5 * (40.0 + f + 100 * m), tol * 1000) << name << " " << m << " " << f;
      EXPECT_NEAR(mk.y[f], 2.5 * (-8.0 * f + 30 * m), tol * 1000);
      EXPECT_NEAR(mk.z[f], 2.5 * (200.0 + 3 * m - f), tol * 1000);
    }
  }

  ASSERT_EQ(p.events.size(), 3u);
  EXPECT_EQ(p.events[0].name, "Left Foot Strike");
  EXPECT_EQ(p.events[0].frame, 6);
  EXPECT_EQ(p.events[1].name, "Right Foot Off");
  EXPECT_EQ(p.events[1].time, 0.12);
  EXPECT_EQ(p.events[2].name, "Start");

  const Capture& a = c.analog;
  ASSERT_EQ(a.kind, Kind::kAnalog);
  ASSERT_EQ(a.channels.size(), 21u);
  ASSERT_EQ(a.frame_count(), 80u);
  EXPECT_EQ(a.metadata.frequency, 400);
  EXPECT_EQ(a.time[4], 0.01);  // the first sample of the second frame, at that frame's time
  const Channel& emg = a.channels[20];
  EXPECT_EQ(emg.name, "EMG");
  for (size_t s = 0; s < 80; ++s) EXPECT_EQ(emg.values[s], ((s % 50) - 25.0) * 0.5) << s;

  const json want = json::parse(read_file(data_path("c3d/generated/expected.json")));
  ASSERT_EQ(c.plates.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const Capture& f = c.plates[i];
    const json& w = want["plates"][i];
    ASSERT_EQ(f.kind, Kind::kForce);
    ASSERT_EQ(f.force_plates.size(), 1u);
    const ForcePlate& plate = f.force_plates[0];
    EXPECT_EQ(plate.coordinates, PlateCoordinates::kLab);
    for (size_t k = 0; k < 4; ++k) {
      for (size_t d = 0; d < 3; ++d) EXPECT_NEAR(plate.corners[k][d], w["corners"][k][d].get<double>(), 1e-3);
    }
    for (size_t j = 0; j < f.frame_count(); j += 13) {
      for (size_t d = 0; d < 3; ++d) {
        EXPECT_NEAR(f.channels[plate.force[d]].values[j], w["force"][d].get<double>(), 1e-4) << name << " plate " << i;
        EXPECT_NEAR(f.channels[plate.cop[d]].values[j], w["cop"][d].get<double>(), 1e-3) << name << " plate " << i;
      }
      EXPECT_EQ(f.channels[9].name, "Free_Moment");
      EXPECT_NEAR(f.channels[9].values[j], w["free_moment"].get<double>(), 1e-5) << name << " plate " << i;
    }
  }

  const Capture& b = c.bodies;
  ASSERT_EQ(b.kind, Kind::k6D);
  ASSERT_EQ(b.bodies.size(), 2u);
  ASSERT_EQ(b.frame_count(), 20u);
  EXPECT_EQ(b.bodies[1].name, "thigh");
  for (size_t f = 0; f < 20; ++f) {
    EXPECT_NEAR(b.bodies[0].angles[2][f], static_cast<double>(f), 1e-4);  // yaw
    EXPECT_NEAR(b.bodies[0].angles[0][f], 0, 1e-4);
    EXPECT_NEAR(b.bodies[0].x[f], static_cast<double>(f), 1e-4);
    EXPECT_NEAR(b.bodies[0].z[f], 50, 1e-4);
    // Column-major: r1 is R[1][0] = sin(yaw).
    EXPECT_NEAR(b.bodies[0].rotation[f * 9 + 1], std::sin(f * M_PI / 180), 1e-6);
    if (f == 5) {
      EXPECT_EQ(b.bodies[1].tracked[f], 0);
      EXPECT_TRUE(std::isnan(b.bodies[1].x[f]));
    } else {
      EXPECT_EQ(b.bodies[1].tracked[f], 1);
      EXPECT_NEAR(b.bodies[1].angles[0][f], 2.0 * f, 1e-4);  // roll
      EXPECT_NEAR(b.bodies[1].x[f], 100.0 + f, 1e-4);
    }
  }
  EXPECT_TRUE(p.warnings.empty()) << p.warnings.front().message;
}

INSTANTIATE_TEST_SUITE_P(EveryProcessor, Generated,
                         ::testing::Values("gen-intel-int.c3d", "gen-intel-float.c3d", "gen-dec-int.c3d",
                                           "gen-dec-float.c3d", "gen-mips-int.c3d", "gen-mips-float.c3d"));

TEST(C3dFixtures, LabelsPast255ComeFromLabels2) {
  const C3d c = read_generated("gen-labels2.c3d");
  ASSERT_EQ(c.points.markers.size(), 300u);
  EXPECT_EQ(c.points.markers[254].name, "M255");
  EXPECT_EQ(c.points.markers[255].name, "M256");
  EXPECT_EQ(c.points.markers[299].name, "M300");
  EXPECT_EQ(c.points.markers[299].x[1], 299);
  EXPECT_EQ(c.points.markers[299].y[1], 1);
}

TEST(C3dFixtures, MoreThan65535FramesFromTheTrialFields) {
  const C3d c = read_generated("gen-long.c3d");
  EXPECT_EQ(c.points.frame_count(), 70000u);
  EXPECT_EQ(c.points.frame.back(), 70000);
  ASSERT_EQ(c.analog.channels.size(), 1u);
  ASSERT_EQ(c.analog.frame_count(), 70000u);
  EXPECT_EQ(c.analog.channels[0].values[69999], 69999 % 1000);
  EXPECT_EQ(c.analog.channels[0].values[65536], 65536 % 1000);
  EXPECT_EQ(c.analog.time[69999], 69.999);
}

}  // namespace
}  // namespace sixdof::test
