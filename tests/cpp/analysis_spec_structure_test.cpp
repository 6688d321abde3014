// The SPEC layer as data: the table of kinds, a SPEC made from its parts, a result that says its
// kind, items, parts, units and sequence, and failures with a code and fields.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sixdof/analysis.h"
#include "sixdof/spec.h"
#include "test_util.h"

namespace sixdof::analysis {
namespace {

Capture demo() { return test::demo_capture(); }

std::string field(const std::vector<std::pair<std::string, std::string>>& fields, const std::string& name) {
  for (const auto& [k, v] : fields) {
    if (k == name) return v;
  }
  return "(none)";
}

TEST(SpecStructure, TheTableNamesEveryKindOnce) {
  std::vector<std::string> names;
  for (const SpecKind& k : spec_kinds()) names.push_back(k.name);
  EXPECT_EQ(names, (std::vector<std::string>{"angles", "relative", "joint", "velocity", "speed", "acceleration", "angvel", "distance",
                                             "angle3", "filled", "grf", "freemoment", "emg"}));
  EXPECT_EQ(find_kind("freemoment")->roles[0].accepts, Accepts::kPlate);
  EXPECT_EQ(find_kind("emg")->roles[0].accepts, Accepts::kChannel);
  const SpecKind* rel = find_kind("relative");
  ASSERT_NE(rel, nullptr);
  ASSERT_EQ(rel->roles.size(), 2u);
  EXPECT_EQ(rel->roles[0].accepts, Accepts::kBody);
  EXPECT_EQ(rel->subject, 1);
  ASSERT_EQ(rel->parts.size(), 2u);
  EXPECT_STREQ(rel->parts[0].unit, "mm");
  EXPECT_STREQ(rel->parts[1].unit, "deg");
  EXPECT_EQ(find_kind("distance")->subject, -1);
  EXPECT_EQ(find_kind("jerk"), nullptr);
}

TEST(SpecStructure, ASpecFromItsParts) {
  auto make = [](SpecRequest r) {
    std::string s;
    const SpecError e = format_spec(r, &s);
    return e ? "error " + e.code : s;
  };
  EXPECT_EQ(make({"velocity", {"aircraft"}, {{"cutoff", "6"}}}), "velocity:aircraft:6");
  EXPECT_EQ(make({"velocity", {"aircraft"}, {{"cutoff", "0"}}}), "velocity:aircraft");  // 0: unfiltered, written as nothing
  EXPECT_EQ(make({"speed", {"aircraft"}, {{"cutoff", " 2.5 "}}}), "speed:aircraft:2.5");
  EXPECT_EQ(make({"angles", {"gimbal"}, {{"sequence", ""}}}), "angles:gimbal");
  EXPECT_EQ(make({"angles", {"gimbal"}, {{"sequence", "zyx"}}}), "angles:gimbal:zyx");
  EXPECT_EQ(make({"angvel", {"gimbal"}, {{"frame", "global"}}}), "angvel:gimbal");
  EXPECT_EQ(make({"angvel", {"gimbal"}, {{"frame", "local"}}}), "angvel:gimbal:local");
  EXPECT_EQ(make({"filled", {"a:b"}, {{"method", "cubic"}, {"max_gap", "0.2"}}}), "filled:a:b:cubic:0.2");
  EXPECT_EQ(make({"filled", {"m"}, {{"max_gap", "0.2"}, {"method", "linear"}}}), "filled:m:linear:0.2");  // the table's order
  EXPECT_EQ(make({"distance", {"P", "Q"}, {}}), "distance:P:Q");
  EXPECT_EQ(make({"distance", {"P"}, {}}), "error BAD_REQUEST");
  EXPECT_EQ(make({"jerk", {"P"}, {}}), "error BAD_REQUEST");
  EXPECT_EQ(make({"velocity", {"P"}, {{"sequence", "XYZ"}}}), "error BAD_REQUEST");
  EXPECT_EQ(make({"velocity", {"P"}, {{"cutoff", "fast"}}}), "error BAD_CUTOFF");
  EXPECT_EQ(make({"angles", {"P"}, {{"sequence", "XYY"}}}), "error BAD_SEQUENCE");
  EXPECT_EQ(make({"angvel", {"P"}, {{"frame", "sideways"}}}), "error BAD_FRAME");
  EXPECT_EQ(make({"filled", {"P"}, {{"method", "slerp"}}}), "error BAD_METHOD");
  EXPECT_EQ(make({"filled", {"P"}, {{"max_gap", "-1"}}}), "error BAD_MAX_GAP");
  EXPECT_EQ(make({"grf", {"Right"}, {{"mass", "70"}}}), "grf:Right:70");
  EXPECT_EQ(make({"grf", {"Right"}, {{"mass", "0"}}}), "grf:Right");  // 0: in N, written as nothing
  EXPECT_EQ(make({"grf", {"Right"}, {{"mass", "heavy"}}}), "error BAD_MASS");
}

TEST(SpecStructure, AParsedSpecSaysWhatItNames) {
  const Capture c = demo();
  ParsedSpec p;
  ASSERT_FALSE(parse_spec(c, "relative:gimbal:aircraft:zyx", &p));
  EXPECT_STREQ(p.kind->name, "relative");
  ASSERT_EQ(p.items.size(), 2u);
  EXPECT_EQ(p.items[0].role, "a");
  EXPECT_EQ(p.items[0].name, "gimbal");
  EXPECT_EQ(p.items[1].name, "aircraft");
  EXPECT_TRUE(p.items[1].body);
  EXPECT_EQ(p.sequence, "zyx");
  ASSERT_FALSE(parse_spec(c, "speed:aircraft:8", &p));
  EXPECT_EQ(p.cutoff, 8);
  EXPECT_EQ(p.point_key, "aircraft:8");
  EXPECT_TRUE(p.uses.time);
  // A parsed SPEC derives as the string does, to the bit.
  const DeriveResult a = derive(c, p, c.frame_count()), b = derive(c, "speed:aircraft:8");
  ASSERT_TRUE(a);
  ASSERT_EQ(a.derived.columns.size(), 1u);
  EXPECT_EQ(std::memcmp(a.derived.columns[0].values.data(), b.derived.columns[0].values.data(), c.frame_count() * sizeof(double)), 0);
}

TEST(SpecStructure, ResultsSayTheirPartsUnitsAndSequence) {
  const Capture c = demo();
  const DeriveResult rel = derive(c, "relative:gimbal:aircraft");
  ASSERT_TRUE(rel) << rel.error;
  const Derived& d = rel.derived;
  EXPECT_EQ(d.kind, "relative");
  EXPECT_EQ(d.subject, 1);
  EXPECT_EQ(d.name, "aircraft in gimbal");
  EXPECT_EQ(d.heading, "aircraft in gimbal, XYZ");
  EXPECT_EQ(d.label, "aircraft in gimbal, XYZ: position mm, angles deg");
  EXPECT_EQ(d.sequence, "XYZ");
  EXPECT_EQ(d.sequence_source, "default");
  ASSERT_EQ(d.parts.size(), 2u);
  EXPECT_EQ(d.parts[0].name, "position");
  EXPECT_EQ(d.parts[0].title, "Position");
  EXPECT_EQ(d.parts[0].unit, "mm");
  EXPECT_EQ(d.parts[1].first, 3u);
  EXPECT_EQ(d.parts[1].count, 3u);
  EXPECT_EQ(d.parts[1].title, "Angles");
  std::vector<std::string> comps, units;
  for (const Column& col : d.columns) comps.push_back(col.component), units.push_back(col.unit);
  EXPECT_EQ(comps, (std::vector<std::string>{"x", "y", "z", "X", "Y", "Z"}));
  EXPECT_EQ(units, (std::vector<std::string>{"mm", "mm", "mm", "deg", "deg", "deg"}));

  const Derived own = derive(c, "angles:aircraft").derived;
  EXPECT_EQ(own.sequence_source, "file");
  EXPECT_EQ(own.label, own.heading + ", deg");
  const Derived given = derive(c, "angles:aircraft:ZXZ").derived;
  EXPECT_EQ(given.sequence, "ZXZ");
  EXPECT_EQ(given.sequence_source, "given");
  EXPECT_EQ(given.columns[2].component, "Z2");

  const Derived speed = derive(c, "speed:aircraft").derived;
  EXPECT_EQ(speed.of, "aircraft");  // its one column says "speed"
  EXPECT_EQ(speed.name, "aircraft speed");
  EXPECT_EQ(speed.columns[0].component, "speed");
  EXPECT_EQ(speed.columns[0].unit, "mm/s");
  EXPECT_EQ(derive(c, "velocity:aircraft").derived.of, "aircraft velocity");
  const Derived dist = derive(c, "distance:gimbal:aircraft").derived;
  EXPECT_EQ(dist.subject, -1);
  EXPECT_EQ(dist.columns[0].component, "distance");

  const Derived filled = derive(c, "filled:aircraft").derived;
  ASSERT_EQ(filled.parts.size(), 3u);
  EXPECT_EQ(filled.parts[1].title, "Angles " + filled.sequence + " (the file's own)");
  EXPECT_EQ(filled.parts[2].name, "filled");
  EXPECT_EQ(filled.columns.back().name, "filled:aircraft filled");
  EXPECT_EQ(filled.heading, "aircraft gap-filled (linear, rotation by SLERP, gaps up to 0.5 s)");
  EXPECT_EQ(filled.name, "aircraft gap-filled");
}

TEST(SpecStructure, FailuresCarryACodeAndFields) {
  const Capture c = demo();
  struct Case {
    const char* spec;
    const char* code;
    const char* field;
    const char* value;
  };
  for (const Case& k : std::vector<Case>{
           {"jerk:aircraft", "UNKNOWN_KIND", "kind", "jerk"},
           {"angles:", "NO_ITEM", "kind", "angles"},
           {"angles:plane", "UNKNOWN_BODY", "name", "plane"},
           {"speed:nose", "UNKNOWN_ITEM", "name", "nose"},
           {"angles:gimbal:XYY", "BAD_SEQUENCE", "value", "XYY"},
           {"velocity:aircraft:fast", "BAD_CUTOFF", "value", "fast"},
           {"velocity:aircraft:200", "CUTOFF_TOO_HIGH", "nyquist", "150"},
           {"angvel:aircraft:sideways", "BAD_FRAME", "value", "sideways"},
           {"distance:gimbal", "BAD_FORM", "form", "distance:P:Q"},
           {"filled:aircraft:slerp", "BAD_METHOD", "value", "slerp"},
           {"filled:aircraft:cubic:x", "BAD_MAX_GAP", "value", "x"},
       }) {
    const DeriveResult r = derive(c, k.spec);
    ASSERT_FALSE(r) << k.spec;
    EXPECT_EQ(r.code, k.code) << k.spec;
    EXPECT_EQ(field(r.fields, k.field), k.value) << k.spec;
  }
  // The file named in the sentence, where the caller gives its name.
  ParsedSpec p;
  const SpecError e = parse_spec(c, "speed:nose", &p, "walk.tsv");
  EXPECT_NE(e.message.find("of this file (walk.tsv);"), std::string::npos) << e.message;
}

}  // namespace
}  // namespace sixdof::analysis

namespace sixdof::analysis {
namespace {

// A body turning about z by 1 degree a frame for 400 frames: its yaw passes 180 twice.
Capture spinning() {
  Capture c;
  const size_t n = 400;
  c.frame.resize(n);
  c.time.resize(n);
  Body b;
  b.name = "top";
  for (Array<double>* a : {&b.x, &b.y, &b.z, &b.angles[0], &b.angles[1], &b.angles[2]}) a->resize(n);
  b.rotation.resize(9 * n);
  b.tracked.resize(n);
  for (size_t k = 0; k < n; ++k) {
    c.frame[k] = static_cast<int32_t>(k + 1);
    c.time[k] = static_cast<double>(k) / 100;
    const double a = static_cast<double>(k) * M_PI / 180, ca = std::cos(a), sa = std::sin(a);
    const double r[9] = {ca, sa, 0, -sa, ca, 0, 0, 0, 1};  // Rz, column-major
    for (int i = 0; i < 9; ++i) b.rotation[9 * k + i] = r[i];
    b.x[k] = b.y[k] = b.z[k] = 0;
    b.angles[0][k] = b.angles[1][k] = b.angles[2][k] = std::nan("");
    b.tracked[k] = 1;
  }
  c.bodies.push_back(std::move(b));
  return c;
}

TEST(SpecStructure, AnglesUnwrappedHaveNoJumpsOf360) {
  const Capture c = spinning();
  const DeriveResult wrapped = derive(c, "angles:top:XYZ"), unwrapped = derive(c, "angles:top:XYZ:unwrap");
  ASSERT_TRUE(wrapped) << wrapped.error;
  ASSERT_TRUE(unwrapped) << unwrapped.error;
  EXPECT_EQ(unwrapped.derived.label, "top angles, XYZ, unwrapped, deg");
  const Array<double>& z = wrapped.derived.columns[2].values;
  const Array<double>& u = unwrapped.derived.columns[2].values;
  double jump = 0, ujump = 0;
  for (size_t k = 1; k < c.frame_count(); ++k) {
    jump = std::max(jump, std::abs(z[k] - z[k - 1]));
    ujump = std::max(ujump, std::abs(u[k] - u[k - 1]));
    EXPECT_NEAR(std::remainder(u[k] - z[k], 360.0), 0, 1e-9) << k;  // the same angle
  }
  EXPECT_GT(jump, 300);          // ±180 wraps: 179 -> -180
  EXPECT_NEAR(ujump, 1, 1e-6);   // a degree a frame throughout
  EXPECT_NEAR(u[399], 399, 1e-6);
  // relative too, and the option through format_spec (the wrapped default written as nothing).
  const DeriveResult rel = derive(c, "relative:top:top:unwrap");
  ASSERT_TRUE(rel) << rel.error;
  EXPECT_EQ(rel.derived.parts[1].title, "Angles, unwrapped");
  std::string s;
  ASSERT_FALSE(format_spec({"angles", {"top"}, {{"sequence", "ZYX"}, {"wrap", "unwrap"}}}, &s));
  EXPECT_EQ(s, "angles:top:ZYX:unwrap");
  ASSERT_FALSE(format_spec({"angles", {"top"}, {{"wrap", "wrapped"}}}, &s));
  EXPECT_EQ(s, "angles:top");
  std::string t;
  EXPECT_EQ(format_spec({"angles", {"top"}, {{"wrap", "rolled"}}}, &t).code, "BAD_WRAP");
}

}  // namespace
}  // namespace sixdof::analysis

namespace sixdof::analysis {
namespace {

// The golden body of angvel.json (scripts/make-analysis-golden.py): a capture at 100 Hz.
Capture golden_turning(const nlohmann::json& g) {
  Capture c;
  const std::vector<double> t = g["time"];
  const std::vector<int> tracked = g["tracked"];
  const size_t n = t.size();
  c.metadata.frequency = g["fs"];
  c.frame.resize(n);
  c.time.resize(n);
  Body b;
  b.name = "wing";
  for (Array<double>* a : {&b.x, &b.y, &b.z, &b.angles[0], &b.angles[1], &b.angles[2]}) a->resize(n);
  b.rotation.resize(9 * n);
  b.tracked.resize(n);
  for (size_t k = 0; k < n; ++k) {
    c.frame[k] = static_cast<int32_t>(k + 1);
    c.time[k] = t[k];
    const std::vector<double> m = g["matrices"][k];
    for (int i = 0; i < 9; ++i) b.rotation[9 * k + i] = m[i];
    b.x[k] = b.y[k] = b.z[k] = 0;
    b.angles[0][k] = b.angles[1][k] = b.angles[2][k] = std::nan("");
    b.tracked[k] = static_cast<uint8_t>(tracked[k]);
  }
  c.bodies.push_back(std::move(b));
  return c;
}

// angvel:BODY:HZ against SciPy: the angular velocity of Rotation's as_rotvec between neighbours,
// then sosfiltfilt over each stretch of defined frames (two of 5 frames left as they are).
TEST(SpecStructure, AngularVelocityLowPassMatchesScipy) {
  const nlohmann::json g = nlohmann::json::parse(test::read_file(test::data_path("golden/analysis/angvel.json")));
  const Capture c = golden_turning(g);
  for (const char* frame : {"global", "local"}) {
    const std::string base = std::string("angvel:wing") + (std::string(frame) == "local" ? ":local" : "");
    const DeriveResult raw = derive(c, base), low = derive(c, base + ":6");
    ASSERT_TRUE(raw) << raw.error;
    ASSERT_TRUE(low) << low.error;
    EXPECT_EQ(low.derived.label, std::string("wing angular velocity, ") + (std::string(frame) == "local" ? "body" : "global") +
                                     " frame, low-pass 6 Hz, deg/s");
    ASSERT_EQ(low.derived.warnings.size(), 1u);
    EXPECT_EQ(low.derived.warnings[0], "wing: 2 tracked stretches are at most 9 frames long, too short for the filter: left unfiltered.");
    size_t checked = 0;
    double smoothed = 0;  // how far the filter moved the values: not nothing
    for (int i = 0; i < 3; ++i) {
      for (size_t k = 0; k < c.frame_count(); ++k) {
        const auto& want_raw = g[frame]["raw"][i][k];
        const auto& want = g[frame]["filtered"][i][k];
        const double r = raw.derived.columns[i].values[k], v = low.derived.columns[i].values[k];
        if (want.is_null()) {
          EXPECT_TRUE(std::isnan(v)) << frame << " " << i << " " << k;
          continue;
        }
        EXPECT_NEAR(r, want_raw.get<double>(), 1e-9 * (1 + std::abs(r))) << frame << " raw " << i << " " << k;
        EXPECT_NEAR(v, want.get<double>(), 1e-8 * (1 + std::abs(v))) << frame << " " << i << " " << k;
        smoothed = std::max(smoothed, std::abs(v - r));
        ++checked;
      }
    }
    EXPECT_EQ(checked, 3u * (118 + 152 + 5 + 5));
    EXPECT_GT(smoothed, 10);  // deg/s: the noise taken out
  }
}

TEST(SpecStructure, AngularVelocityLowPassInTheGrammar) {
  std::string s;
  ASSERT_FALSE(format_spec({"angvel", {"wing"}, {{"cutoff", "6"}}}, &s));
  EXPECT_EQ(s, "angvel:wing:6");
  ASSERT_FALSE(format_spec({"angvel", {"wing"}, {{"cutoff", "6"}, {"frame", "local"}}}, &s));
  EXPECT_EQ(s, "angvel:wing:local:6");  // the table's order: frame, then cutoff
  ASSERT_FALSE(format_spec({"angvel", {"wing"}, {{"cutoff", "0"}, {"frame", "global"}}}, &s));
  EXPECT_EQ(s, "angvel:wing");
  const nlohmann::json g = nlohmann::json::parse(test::read_file(test::data_path("golden/analysis/angvel.json")));
  const Capture c = golden_turning(g);
  struct Case {
    const char* spec;
    const char* code;
  };
  for (const Case& k : std::vector<Case>{{"angvel:wing:fast", "BAD_FRAME"},
                                         {"angvel:wing:-3", "BAD_CUTOFF"},
                                         {"angvel:wing:local:x6", "BAD_FRAME"},
                                         {"angvel:wing:local:1e", "BAD_CUTOFF"},
                                         {"angvel:wing:50", "CUTOFF_TOO_HIGH"},
                                         {"angvel:tail:6", "UNKNOWN_BODY"}}) {
    const DeriveResult r = derive(c, k.spec);
    ASSERT_FALSE(r) << k.spec;
    EXPECT_EQ(r.code, k.code) << k.spec << ": " << r.error;
  }
  for (const char* ok : {"angvel:wing:local:6", "angvel:wing:global:6", "angvel:wing:0", "angvel:wing:local"}) {
    const DeriveResult r = derive(c, ok);
    EXPECT_TRUE(r) << ok << ": " << r.error;
  }
}

}  // namespace
}  // namespace sixdof::analysis
