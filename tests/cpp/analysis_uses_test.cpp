// spec_uses(): what a SPEC reads, from names alone; derive() on a capture holding only those
// arrays (as the wasm build gives it) equals derive() on the whole capture.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sixdof/analysis.h"
#include "sixdof/spec.h"
#include "test_util.h"

namespace sixdof::analysis {
namespace {

Capture demo() { return test::demo_capture(); }

// The capture's names and metadata, and only the arrays `u` names.
Capture only(const Capture& c, const SpecUses& u) {
  Capture out;
  out.metadata = c.metadata;
  for (const Body& b : c.bodies) {
    Body e;
    e.name = b.name;
    e.angle_names = b.angle_names;
    out.bodies.push_back(std::move(e));
  }
  for (const Marker& m : c.markers) {
    Marker e;
    e.name = m.name;
    out.markers.push_back(std::move(e));
  }
  for (const ItemUse& i : u.bodies) {
    const Body& b = c.bodies[i.index];
    Body& e = out.bodies[i.index];
    if (i.what & kUseX) e.x = b.x;
    if (i.what & kUseY) e.y = b.y;
    if (i.what & kUseZ) e.z = b.z;
    if (i.what & kUseRotation) e.rotation = b.rotation;
    if (i.what & kUseTracked) e.tracked = b.tracked;
    if (i.what & kUseAngles) e.angles = b.angles;
  }
  if (u.time) out.time = c.time;
  return out;
}

bool same_bits(const Array<double>& a, const Array<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(AnalysisUses, EachKindNamesWhatItReads) {
  const Capture c = demo();  // bodies gimbal (0), aircraft (1)
  struct Want {
    const char* spec;
    std::vector<ItemUse> bodies;
    bool time;
  };
  const uint8_t point = kUseX | kUseY | kUseZ | kUseTracked, pose = point | kUseRotation;
  for (const Want& w : {Want{"angles:aircraft", {{1, kUseRotation | kUseTracked | kUseAngles}}, false},
                        Want{"angles:aircraft:ZXZ", {{1, kUseRotation | kUseTracked}}, false},
                        Want{"relative:gimbal:aircraft", {{0, pose}, {1, pose}}, false},
                        Want{"velocity:aircraft:6", {{1, point}}, true}, Want{"speed:gimbal", {{0, point}}, true},
                        Want{"acceleration:aircraft", {{1, point}}, true},
                        Want{"angvel:gimbal:local", {{0, kUseRotation | kUseTracked}}, true},
                        Want{"distance:gimbal:aircraft", {{0, point}, {1, point}}, false},
                        Want{"angle3:aircraft:gimbal:aircraft", {{1, point}, {0, point}}, false},
                        Want{"filled:aircraft:cubic:0.4", {{1, pose | kUseAngles}}, true}}) {
    SpecUses u;
    ASSERT_EQ(spec_uses(c, w.spec, &u), "") << w.spec;
    ASSERT_EQ(u.bodies.size(), w.bodies.size()) << w.spec;
    for (size_t i = 0; i < u.bodies.size(); ++i) {
      EXPECT_EQ(u.bodies[i].index, w.bodies[i].index) << w.spec;
      EXPECT_EQ(u.bodies[i].what, w.bodies[i].what) << w.spec;
    }
    EXPECT_TRUE(u.markers.empty());
    EXPECT_EQ(u.time, w.time) << w.spec;

    // The same columns, bit for bit, from just those arrays.
    const DeriveResult whole = derive(c, w.spec);
    const DeriveResult part = derive(only(c, u), w.spec, c.frame_count());
    ASSERT_TRUE(part) << w.spec << ": " << part.error;
    EXPECT_EQ(part.derived.label, whole.derived.label);
    EXPECT_EQ(part.derived.warnings, whole.derived.warnings);
    ASSERT_EQ(part.derived.columns.size(), whole.derived.columns.size());
    for (size_t i = 0; i < part.derived.columns.size(); ++i) {
      EXPECT_TRUE(same_bits(part.derived.columns[i].values, whole.derived.columns[i].values)) << w.spec << " " << i;
    }
  }
}

TEST(AnalysisUses, NameErrorsAreDerivesSentences) {
  const Capture c = demo();
  for (const char* spec : {"angles:nobody", "angles:aircraft:ABC", "jerk:aircraft", "angvel:aircraft:sideways",
                           "velocity:aircraft:fast", "velocity:aircraft:200", "distance:gimbal",
                           "filled:aircraft:slerp", "filled:aircraft:cubic:soon", "filled:wing"}) {
    SpecUses u;
    const std::string e = spec_uses(c, spec, &u);
    EXPECT_FALSE(e.empty()) << spec;
    EXPECT_EQ(e, derive(c, spec).error) << spec;
  }
}

TEST(AnalysisUses, AMissingArrayIsASentenceNotACrash) {
  const Capture c = demo();
  SpecUses u;
  ASSERT_EQ(spec_uses(c, "velocity:aircraft", &u), "");
  Capture part = only(c, u);
  part.bodies[1].y = Array<double>();
  EXPECT_EQ(derive(part, "velocity:aircraft", c.frame_count()).error, "The capture's body 'aircraft' does not hold one pose per frame.");
  part = only(c, u);
  part.time = Array<double>();
  EXPECT_EQ(derive(part, "velocity:aircraft", c.frame_count()).error, "The capture's time base does not have one time per frame.");
}

}  // namespace
}  // namespace sixdof::analysis
