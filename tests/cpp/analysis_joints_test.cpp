// Segments from markers and joint angles (marker_segments.h, the `joint` SPEC) against a walker
// made from known joint angles (tests/data/joints/make_joints.py: the frames and the clinical
// angles, round-tripped through SciPy's Rotation there), read from its 3D export as QTM writes it
// (3 decimals); the definitions' text, their sentences for bad input, and what names say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sixdof/marker_segments.h"
#include "sixdof/spec.h"
#include "test_util.h"

namespace sixdof::analysis {
namespace {

nlohmann::json expected() { return nlohmann::json::parse(test::read_file(test::data_path("joints/expected.json"))); }

Capture walker() {
  ParseResult r = test::parse_file("joints/walker.tsv");
  EXPECT_FALSE(r.error) << r.error.message;
  return std::move(r.capture);
}

std::vector<SegmentDef> definitions(const nlohmann::json& want) {
  std::vector<SegmentDef> defs;
  for (const auto& text : want["segments"]) {
    SegmentDef d;
    EXPECT_EQ(parse_segment_def(text.get<std::string>(), &d), "") << text;
    EXPECT_EQ(format_segment_def(d), text.get<std::string>());
    defs.push_back(d);
  }
  return defs;
}

TEST(AnalysisJoints, SegmentsFromMarkersAreTheWalkersFrames) {
  const nlohmann::json want = expected();
  Capture c = walker();
  const size_t before = c.bodies.size();
  EXPECT_TRUE(append_marker_segments(&c, definitions(want)).empty());
  ASSERT_EQ(c.bodies.size(), before + want["segments"].size());
  double worst = 0;
  for (const Body& b : c.bodies) {
    const auto& rot = want["rotations"][b.name];
    ASSERT_EQ(rot.size(), b.tracked.size()) << b.name;
    for (size_t i = 0; i < b.tracked.size(); ++i) {
      ASSERT_TRUE(b.tracked[i]) << b.name << " frame " << i;
      for (int k = 0; k < 9; ++k) worst = std::max(worst, std::abs(b.rotation[9 * i + k] - rot[i][k].get<double>()));
    }
  }
  // Markers to 0.0005 mm, 76-420 mm apart: the axes within 1e-5 of the truth.
  EXPECT_LT(worst, 2e-5);
}

TEST(AnalysisJoints, JointAnglesAreTheGivenClinicalAnglesWithin1e2Degrees) {
  const nlohmann::json want = expected();
  Capture c = walker();
  append_marker_segments(&c, definitions(want));
  for (const auto& [spec, rows] : want["joints"].items()) {
    const DeriveResult r = derive(c, spec);
    ASSERT_TRUE(r) << spec << ": " << r.error;
    ASSERT_EQ(r.derived.columns.size(), 3u);
    EXPECT_EQ(r.derived.columns[0].component, "flexion");
    EXPECT_EQ(r.derived.columns[1].component, "adduction");
    EXPECT_EQ(r.derived.columns[2].component, "rotation");
    EXPECT_EQ(r.derived.sequence, "ZXY");
    double worst = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(r.derived.columns[k].values[i] - rows[i][k].get<double>()));
    }
    EXPECT_LT(worst, 0.01) << spec;
  }
  // The names a lab reads.
  EXPECT_EQ(derive(c, "joint:RThigh:RShank").derived.name, "Right knee");
  EXPECT_EQ(derive(c, "joint:Pelvis:LThigh").derived.name, "Left hip");
  EXPECT_EQ(derive(c, "joint:LShank:LFoot").derived.name, "Left ankle");
  // And the side, as data: the cycles a joint is normalised over.
  EXPECT_EQ(derive(c, "joint:RThigh:RShank").derived.context, "Right");
  EXPECT_EQ(derive(c, "joint:Pelvis:LThigh").derived.context, "Left");
  // Segments whose names say no joint: the ZXY angles as they come, named by their axes.
  const DeriveResult other = derive(c, "joint:RShank:Pelvis");
  ASSERT_TRUE(other) << other.error;
  EXPECT_EQ(other.derived.columns[0].component, "Z");
  EXPECT_EQ(other.derived.name, "Pelvis in RShank");
  EXPECT_EQ(other.derived.context, "");
  EXPECT_EQ(other.derived.heading, "Pelvis in RShank, ZXY (the ISB's order)");
  // Another sequence: relative's angles, as they come, no clinical signs.
  const DeriveResult xyz = derive(c, "joint:RThigh:RShank:XYZ");
  ASSERT_TRUE(xyz) << xyz.error;
  EXPECT_EQ(xyz.derived.columns[0].component, "X");
  const DeriveResult rel = derive(c, "relative:RThigh:RShank:XYZ");
  for (size_t i = 0; i < c.frame_count(); ++i) EXPECT_EQ(xyz.derived.columns[0].values[i], rel.derived.columns[3].values[i]);
}

TEST(AnalysisJoints, DefinitionsSayWhatDoesNotRead) {
  SegmentDef d;
  EXPECT_NE(parse_segment_def("RShank", &d).find("must read NAME=ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO"), std::string::npos);
  EXPECT_NE(parse_segment_def("RShank=A;y:A>B", &d).find("an origin and two axes"), std::string::npos);
  EXPECT_NE(parse_segment_def("RShank=A;w:A>B;z:C>D", &d).find("the axis x, y or z"), std::string::npos);
  EXPECT_NE(parse_segment_def("RShank=A;y:A;z:C>D", &d).find("FROM>TO"), std::string::npos);
  EXPECT_NE(parse_segment_def("RShank=A;y:A>B;y:C>D", &d).find("names the axis y twice"), std::string::npos);
  EXPECT_NE(parse_segment_def("RShank=A+;y:A>B;z:C>D", &d).find("its origin must be a marker"), std::string::npos);
  ASSERT_EQ(parse_segment_def(" RShank = RANK + RMED ; y : RANK>RKNE ; z:RMED>RANK", &d), "");
  EXPECT_EQ(format_segment_def(d), "RShank=RANK+RMED;y:RANK>RKNE;z:RMED>RANK");  // spaces around names go

  const Capture c = walker();
  ASSERT_EQ(parse_segment_def("RShank=RANK;y:RANK>RKNEE;z:RMED>RANK", &d), "");
  const MarkerSegment missing = marker_segment(c, d);
  EXPECT_EQ(missing.error, "The segment 'RShank' needs the marker 'RKNEE', which the file does not have.");
  // Both axes along the shank: no pose on any frame, said once.
  ASSERT_EQ(parse_segment_def("RShank=RANK;y:RANK>RKNE;z:RANK+RMED>RKNE+RMED", &d), "");
  Capture copy = walker();
  const std::vector<std::string> said = append_marker_segments(&copy, {d});
  ASSERT_EQ(said.size(), 1u);
  EXPECT_NE(said[0].find("on 200 frames its two axes lie along one line"), std::string::npos) << said[0];
}

TEST(AnalysisJoints, NamesSayTheJointAndTheSide) {
  EXPECT_EQ(joint_name(joint_meaning("RThigh", "RShank"), "RThigh", "RShank"), "Right knee");
  EXPECT_EQ(joint_name(joint_meaning("Pelvis", "L_Femur"), "Pelvis", "L_Femur"), "Left hip");
  EXPECT_EQ(joint_name(joint_meaning("LeftLeg", "LeftFoot"), "LeftLeg", "LeftFoot"), "Left ankle");
  EXPECT_EQ(joint_name(joint_meaning("RightUpLeg", "RightLeg"), "RightUpLeg", "RightLeg"), "Right knee");
  EXPECT_EQ(joint_name(joint_meaning("aircraft", "gimbal"), "aircraft", "gimbal"), "gimbal in aircraft");
  // "Rotor" is not a side: R before a lower-case letter.
  EXPECT_EQ(joint_meaning("Rotor", "Rotor blade").side, JointSide::kNone);
  const std::array<double, 3> knee = joint_signs(joint_meaning("LThigh", "LShank"));
  EXPECT_EQ(knee, (std::array<double, 3>{-1, -1, -1}));
  const std::array<double, 3> hip = joint_signs(joint_meaning("Pelvis", "RThigh"));
  EXPECT_EQ(hip, (std::array<double, 3>{1, 1, 1}));
}

}  // namespace
}  // namespace sixdof::analysis

namespace sixdof::analysis {
namespace {

std::vector<SegmentDef> parsed(const std::vector<std::string>& texts) {
  std::vector<SegmentDef> defs(texts.size());
  for (size_t i = 0; i < texts.size(); ++i) EXPECT_EQ(parse_segment_def(texts[i], &defs[i]), "") << texts[i];
  return defs;
}

// The walker's joint angles through the template's definitions, within 0.01 degrees.
void expect_walker_angles(Capture c, const std::vector<std::string>& definitions) {
  const nlohmann::json want = expected();
  EXPECT_TRUE(append_marker_segments(&c, parsed(definitions)).empty());
  for (const auto& [spec, rows] : want["joints"].items()) {
    const DeriveResult r = derive(c, spec);
    ASSERT_TRUE(r) << spec << ": " << r.error;
    double worst = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(r.derived.columns[k].values[i] - rows[i][k].get<double>()));
    }
    EXPECT_LT(worst, 0.01) << spec;
  }
}

TEST(AnalysisJoints, TheLowerBodyTemplateFindsTheWalkersMarkersAndItsAngles) {
  const LowerBody t = lower_body_template(walker());
  EXPECT_TRUE(t.missing.empty());
  // The file's own hip joint centres are used.
  EXPECT_EQ(t.definitions, (std::vector<std::string>{
                               "Pelvis=LASI+RASI;z:LASI>RASI;x:LPSI+RPSI>LASI+RASI",
                               "RThigh=RHJC;y:RKNE+RKNM>RHJC;z:RKNM>RKNE",
                               "RShank=RANK+RMED;y:RANK+RMED>RKNE+RKNM;z:RMED>RANK",
                               "RFoot=RANK+RMED;x:RHEE>RTOE;z:RMT1>RMT5",
                               "LThigh=LHJC;y:LKNE+LKNM>LHJC;z:LKNE>LKNM",
                               "LShank=LANK+LMED;y:LANK+LMED>LKNE+LKNM;z:LANK>LMED",
                               "LFoot=LANK+LMED;x:LHEE>LTOE;z:LMT5>LMT1",
                           }));
  expect_walker_angles(walker(), t.definitions);
}

TEST(AnalysisJoints, WithoutHipJointCentresTheTemplatePutsThemWhereHarringtonDoes) {
  Capture c = walker();
  c.markers.erase(std::remove_if(c.markers.begin(), c.markers.end(), [](const Marker& m) { return m.name.find("HJC") != std::string::npos; }),
                  c.markers.end());
  const LowerBody t = lower_body_template(c);
  EXPECT_TRUE(t.missing.empty());
  EXPECT_NEAR(t.pelvis_width, 240, 1e-3);
  EXPECT_NEAR(t.pelvis_depth, 170, 1e-3);
  // x = -0.24 * 170 - 9.9, y = -0.30 * 240 - 10.9, z = 0.33 * 240 + 7.3 (mm from the ASIS' midpoint).
  ASSERT_GE(t.definitions.size(), 3u);
  EXPECT_EQ(t.definitions[1], "RHJC=Pelvis@-50.7,-82.9,86.5");
  EXPECT_EQ(t.definitions[1 + 4], "LHJC=Pelvis@-50.7,-82.9,-86.5");  // after the right thigh, shank and foot
  // The generator put its centres there too: the same angles, as rounded to 0.1 mm.
  expect_walker_angles(c, t.definitions);
  EXPECT_EQ(t.hip_method, "Harrington et al. 2007");
  EXPECT_EQ(lower_body_template(walker()).hip_method, "the file's own");
}

TEST(AnalysisJoints, BellPutsTheHipJointCentreByThePelvissWidthAlone) {
  Capture c = walker();
  c.markers.erase(std::remove_if(c.markers.begin(), c.markers.end(), [](const Marker& m) { return m.name.find("HJC") != std::string::npos; }),
                  c.markers.end());
  const LowerBody t = lower_body_template(c, HipCentre::kBell1990);
  EXPECT_EQ(t.hip_method, "Bell et al. 1990");
  // Bell, Pedersen & Brand (1990), PW = 240 mm: x = -0.19 PW, y = -0.30 PW, z = 0.36 PW.
  ASSERT_GE(t.definitions.size(), 6u);
  EXPECT_EQ(t.definitions[1], "RHJC=Pelvis@-45.6,-72.0,86.4");
  EXPECT_EQ(t.definitions[5], "LHJC=Pelvis@-45.6,-72.0,-86.4");
  // The pelvis's depth does not move it.
  const std::array<double, 3> a = hip_joint_centre(HipCentre::kBell1990, 240, 100), b = hip_joint_centre(HipCentre::kBell1990, 240, 200);
  EXPECT_EQ(a, b);
  EXPECT_NE(hip_joint_centre(HipCentre::kHarrington2007, 240, 100), hip_joint_centre(HipCentre::kHarrington2007, 240, 200));
  Capture built = c;
  EXPECT_TRUE(append_marker_segments(&built, parsed(t.definitions)).empty());
}

TEST(AnalysisJoints, TheTemplateSaysWhichLandmarksAMarkerSetLacks) {
  // The real running trial: ASIS and PSIS (R_asis, L_psis, ...) but only lateral knee and ankle
  // markers (R_kneejoint_LA, R_ankle_LA): the pelvis only, and why not the rest.
  ParseResult r = test::parse_file("samples/qtm-running-JDX_S999_run_0021.tsv");
  ASSERT_FALSE(r.error) << r.error.message;
  const LowerBody t = lower_body_template(r.capture);
  ASSERT_EQ(t.definitions.size(), 3u);
  EXPECT_EQ(t.definitions[0], "Pelvis=L_asis+R_asis;z:L_asis>R_asis;x:L_psis+R_psis>L_asis+R_asis");
  ASSERT_EQ(t.missing.size(), 2u);
  EXPECT_NE(t.missing[0].find("RThigh, RShank: medial knee marker (RKNM, ...)"), std::string::npos) << t.missing[0];
  EXPECT_GT(t.pelvis_width, 150);  // an adult's ASIS are 200-280 mm apart
  EXPECT_LT(t.pelvis_width, 320);
  // No pelvis: nothing, said.
  const LowerBody none = lower_body_template(test::parse_file("fixtures/3d-cr-only.tsv").capture);
  EXPECT_TRUE(none.definitions.empty());
  ASSERT_EQ(none.missing.size(), 2u);
  EXPECT_NE(none.missing[0].find("Pelvis: ASIS marker (LASI, ...)"), std::string::npos) << none.missing[0];
}

TEST(AnalysisJoints, APointIsFixedInASegmentBuiltBeforeIt) {
  SegmentDef d;
  ASSERT_EQ(parse_segment_def("RHJC = Pelvis @ -50.7, -82.9, 86.5", &d), "");
  EXPECT_TRUE(d.is_point());
  EXPECT_EQ(format_segment_def(d), "RHJC=Pelvis@-50.7,-82.9,86.5");
  EXPECT_NE(parse_segment_def("RHJC=Pelvis@1,2", &d).find("three numbers"), std::string::npos);
  EXPECT_NE(parse_segment_def("RHJC=Pelvis@1,2,x", &d).find("'x' is not a number of mm"), std::string::npos);
  EXPECT_NE(parse_segment_def("RHJC=@1,2,3", &d).find("must name the segment"), std::string::npos);
  Capture c = walker();
  const std::vector<std::string> said = append_marker_segments(&c, parsed({"RHJC2=Pelvis@0,0,0"}));
  ASSERT_EQ(said.size(), 1u);
  EXPECT_EQ(said[0], "The point 'RHJC2' is fixed in the segment 'Pelvis', which is not defined before it.");
}

}  // namespace
}  // namespace sixdof::analysis

// Segments from clusters (NAME=fit:A,B,C...) against NumPy and SciPy's align_vectors
// (scripts/make-cluster-golden.py: the walker's right thigh markers with 0.5 mm of noise, one
// marker missing on 40 frames and two on 3, and a static trial).
namespace sixdof::analysis {
namespace {

nlohmann::json cluster_golden() { return nlohmann::json::parse(test::read_file(test::data_path("joints/cluster.json"))); }

Capture parsed_file(const char* name) {
  ParseResult r = test::parse_file(name);
  EXPECT_FALSE(r.error) << r.error.message;
  return std::move(r.capture);
}

TEST(AnalysisJoints, AClusterFitIsTheNumpyFitWithOneMarkerMissing) {
  const nlohmann::json want = cluster_golden();
  const Capture c = parsed_file("joints/cluster.tsv");
  const Capture still = parsed_file("joints/static.tsv");
  for (const auto& [name, fit] : want["fits"].items()) {
    SegmentDef d;
    ASSERT_EQ(parse_segment_def(fit["definition"].get<std::string>(), &d), "") << name;
    EXPECT_EQ(format_segment_def(d), fit["definition"].get<std::string>());
    const bool from_static = name.find("Static") != std::string::npos;
    const MarkerSegment m = marker_segment(c, d, from_static ? &still : nullptr);
    ASSERT_EQ(m.error, "") << name;
    EXPECT_EQ(m.undefined, 3u) << name;  // frames 150-152: two markers left
    EXPECT_EQ(m.partial, 40u) << name;   // RKNM 60-89, RTHI 120-129
    EXPECT_EQ(m.collinear, 0u) << name;
    const Body& b = m.body;
    ASSERT_EQ(b.residual.size(), c.frame_count());
    double rot = 0, pos = 0, res = 0;
    for (size_t i = 0; i < c.frame_count(); ++i) {
      if (fit["rotation"][i].is_null()) {
        EXPECT_FALSE(b.tracked[i]) << name << " frame " << i;
        EXPECT_TRUE(std::isnan(b.residual[i]));
        continue;
      }
      ASSERT_TRUE(b.tracked[i]) << name << " frame " << i;
      for (int k = 0; k < 9; ++k) rot = std::max(rot, std::abs(b.rotation[9 * i + k] - fit["rotation"][i][k].get<double>()));
      const double o[3] = {b.x[i], b.y[i], b.z[i]};
      for (int k = 0; k < 3; ++k) pos = std::max(pos, std::abs(o[k] - fit["origin"][i][k].get<double>()));
      res = std::max(res, std::abs(b.residual[i] - fit["residual"][i].get<double>()));
    }
    EXPECT_LT(rot, 1e-9) << name;
    EXPECT_LT(pos, 1e-7) << name;
    EXPECT_LT(res, 1e-7) << name;
  }
}

TEST(AnalysisJoints, AClusterCarriesTheThighsFrameThroughItsGaps) {
  // The truth: the walker's thigh frame (make_joints.py). 0.5 mm of noise on markers 50-75 mm off
  // the thigh's long axis turns it about that axis by 0.5 mm / 50 mm ~ 0.6 degrees (one sigma,
  // more with three markers left): under a degree on average, and no frame lost to a gap.
  const nlohmann::json truth = expected();
  const Capture c = parsed_file("joints/cluster.tsv");
  SegmentDef d;
  ASSERT_EQ(parse_segment_def("RThigh=fit:RHJC,RKNE,RKNM,RTHI;RHJC;y:RKNE+RKNM>RHJC;z:RKNM>RKNE", &d), "");
  const MarkerSegment m = marker_segment(c, d);
  ASSERT_EQ(m.error, "");
  double worst = 0, sum = 0;
  size_t count = 0;
  for (size_t i = 0; i < c.frame_count(); ++i) {
    if (!m.body.tracked[i]) continue;
    // The angle of R_true^T R: acos((trace - 1) / 2).
    double trace = 0;
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row < 3; ++row) trace += truth["rotations"]["RThigh"][i][3 * col + row].get<double>() * m.body.rotation[9 * i + 3 * col + row];
    }
    const double angle = std::acos(std::min(1.0, (trace - 1) / 2)) * 180 / 3.14159265358979323846;
    worst = std::max(worst, angle);
    sum += angle;
    ++count;
  }
  // Measured: a mean of 0.32 and a worst of 1.8 degrees over the 197 frames with a pose.
  EXPECT_LT(sum / count, 0.8);
  EXPECT_LT(worst, 2.5);
  EXPECT_GT(worst, 0.01);  // the noise is there: not the noise-free frame by accident
  // Its bone: the knee's centre 420 mm below the hip joint centre, along y.
  EXPECT_NEAR(m.bone_from[1], -420, 1.5);
  EXPECT_NEAR(m.bone_to[1], 0, 1e-9);
  // Through the SPECs as any body: the right knee from the fitted thigh.
  Capture walk = parsed_file("joints/cluster.tsv");
  const std::vector<std::string> said = append_marker_segments(&walk, parsed({"RThighFit=fit:RHJC,RKNE,RKNM,RTHI;RHJC;y:RKNE+RKNM>RHJC;z:RKNM>RKNE",
                                                                               "RShank=RANK+RMED;y:RANK+RMED>RKNE+RKNM;z:RMED>RANK"}));
  EXPECT_TRUE(said.empty());
  const DeriveResult knee = derive(walk, "joint:RThighFit:RShank");
  ASSERT_TRUE(knee) << knee.error;
  const auto& rows = truth["joints"]["joint:RThigh:RShank"];
  double far = 0;
  for (size_t i = 0; i < 60; ++i) far = std::max(far, std::abs(knee.derived.columns[0].values[i] - rows[i][0].get<double>()));
  EXPECT_LT(far, 1.0);  // the shank's own markers are noisy too (RKNE, RKNM)
}

TEST(AnalysisJoints, AJointsLowPassIsSciPysButterworthFiltfilt) {
  const nlohmann::json want = cluster_golden()["lowpass"];
  Capture c = walker();
  append_marker_segments(&c, definitions(expected()));
  for (const auto& [spec, rows] : want.items()) {
    const DeriveResult r = derive(c, spec);
    ASSERT_TRUE(r) << spec << ": " << r.error;
    EXPECT_EQ(r.derived.columns[0].component, "flexion");
    EXPECT_NE(r.derived.heading.find("low-pass 2 Hz"), std::string::npos) << r.derived.heading;
    double worst = 0, moved = 0;
    const DeriveResult raw = derive(c, spec.substr(0, spec.size() - 2));
    for (size_t i = 0; i < rows.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, std::abs(r.derived.columns[k].values[i] - rows[i][k].get<double>()));
        moved = std::max(moved, std::abs(r.derived.columns[k].values[i] - raw.derived.columns[k].values[i]));
      }
    }
    EXPECT_LT(worst, 0.01) << spec;
    EXPECT_GT(moved, 1.0) << spec;  // the filter did something: a 2 Hz low-pass takes 2-3 degrees off the peaks
  }
  // The SPEC the form writes, and what does not read.
  std::string text;
  ASSERT_FALSE(format_spec({"joint", {"RThigh", "RShank"}, {{"cutoff", "6"}}}, &text));
  EXPECT_EQ(text, "joint:RThigh:RShank:6");
  ASSERT_FALSE(format_spec({"joint", {"RThigh", "RShank"}, {{"sequence", "XYZ"}, {"wrap", "unwrap"}, {"cutoff", "6"}}}, &text));
  EXPECT_EQ(text, "joint:RThigh:RShank:XYZ:unwrap:6");
  EXPECT_TRUE(derive(c, "joint:RThigh:RShank:XYZ:unwrap:6"));
  EXPECT_EQ(derive(c, "joint:RThigh:RShank:60").code, "CUTOFF_TOO_HIGH");
  // A 0 Hz cutoff is none: the angles as they come.
  const DeriveResult none = derive(c, "joint:RThigh:RShank:0");
  ASSERT_TRUE(none) << none.error;
  EXPECT_EQ(none.derived.columns[0].values[10], derive(c, "joint:RThigh:RShank").derived.columns[0].values[10]);
}

TEST(AnalysisJoints, ASegmentsBoneEndsAreData) {
  // The walker's thigh: FROM the knee's centre, 420 mm down its y axis, TO the hip joint centre,
  // its origin; its foot: the heel and the toe, 50 mm under the ankle.
  const Capture c = walker();
  SegmentDef d;
  ASSERT_EQ(parse_segment_def("RThigh=RHJC;y:RKNE+RKNM>RHJC;z:RKNM>RKNE", &d), "");
  const MarkerSegment thigh = marker_segment(c, d);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(thigh.bone_from[k], k == 1 ? -420 : 0, 1e-2) << k;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(thigh.bone_to[k], 0, 1e-2) << k;
  ASSERT_EQ(parse_segment_def("RFoot=RANK+RMED;x:RHEE>RTOE;z:RMT1>RMT5", &d), "");
  const MarkerSegment foot = marker_segment(c, d);
  EXPECT_NEAR(foot.bone_from[0], -60, 1e-2);
  EXPECT_NEAR(foot.bone_to[0], 140, 1e-2);
  EXPECT_NEAR(foot.bone_to[1], -50, 1e-2);
  // A cluster in the lab's axes has no bone.
  ASSERT_EQ(parse_segment_def("RThighLab=fit:RHJC,RKNE,RKNM,RTHI", &d), "");
  EXPECT_TRUE(std::isnan(marker_segment(c, d).bone_from[0]));
}

TEST(AnalysisJoints, AClusterSaysWhatDoesNotFit) {
  SegmentDef d;
  EXPECT_NE(parse_segment_def("C=fit:A,B", &d).find("three markers or more"), std::string::npos);
  EXPECT_NE(parse_segment_def("C=fit:A,B,A", &d).find("names the marker 'A' twice"), std::string::npos);
  EXPECT_NE(parse_segment_def("C=fit:A,,B", &d).find("must name its markers"), std::string::npos);
  EXPECT_NE(parse_segment_def("C=fit:A,B,C;A;y:A>B", &d).find("an origin and two axes or nothing"), std::string::npos);
  EXPECT_NE(parse_segment_def("C=fit:A,B,C;A;y:A>D;z:B>C", &d).find("its axes name 'D', which is not one of its markers"), std::string::npos);
  ASSERT_EQ(parse_segment_def(" C = fit: A , B ,C ", &d), "");
  EXPECT_EQ(format_segment_def(d), "C=fit:A,B,C");
  const Capture c = walker();
  ASSERT_EQ(parse_segment_def("C=fit:RKNE,RKNM,RKNX", &d), "");
  EXPECT_EQ(marker_segment(c, d).error, "The cluster 'C' needs the marker 'RKNX', which the file does not have.");
  const Capture still = parsed_file("joints/static.tsv");
  Capture less = walker();
  less.markers.push_back(less.markers[0]);
  less.markers.back().name = "EXTRA";
  ASSERT_EQ(parse_segment_def("C=fit:RKNE,RKNM,EXTRA", &d), "");
  EXPECT_EQ(marker_segment(less, d, &still).error, "The cluster 'C' needs the marker 'EXTRA', which the static trial does not have.");
  // The two epicondyles and their midpoint's marker lie on one line: no rotation about it.
  less.markers.back() = less.markers[5];  // RKNE
  for (size_t i = 0; i < less.frame_count(); ++i) {
    const Marker& a = less.markers[5];
    const Marker& b = less.markers[6];  // RKNM
    less.markers.back().x[i] = (a.x[i] + b.x[i]) / 2, less.markers.back().y[i] = (a.y[i] + b.y[i]) / 2, less.markers.back().z[i] = (a.z[i] + b.z[i]) / 2;
  }
  less.markers.back().name = "MID";
  ASSERT_EQ(parse_segment_def("C=fit:RKNE,RKNM,MID", &d), "");
  EXPECT_NE(marker_segment(less, d).error.find("lie along one line"), std::string::npos);
  // Never all there: no reference shape, said with the markers.
  less.markers.back() = less.markers[7];  // RTHI
  less.markers.back().name = "GONE";
  for (size_t i = 0; i < less.frame_count(); ++i) less.markers.back().tracked[i] = 0;
  ASSERT_EQ(parse_segment_def("C=fit:RKNE,RKNM,RTHI,GONE", &d), "");
  EXPECT_EQ(marker_segment(less, d).error,
            "The cluster 'C' has no frame where all its markers (RKNE, RKNM, RTHI, GONE) are present, so it has no reference shape.");
}

}  // namespace
}  // namespace sixdof::analysis
