// The whole-measurement fixtures (tests/data/measurement, make_measurement.py): every file as the
// generator's expected.json says, skeleton segments against the generator's own bone offsets
// (Eigen rotates them), force plates against the keys and the plate's statics, the analog rate.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "report.h"
#include "test_util.h"

namespace sixdof::test {
namespace {

const nlohmann::json& expected() {
  static const nlohmann::json j = expectations("measurement");
  return j;
}

// The names of what a file holds, as expected.json lists them ("items").
std::vector<std::string> item_names(const Capture& c) {
  std::vector<std::string> out;
  if (!c.bodies.empty()) {
    for (const Body& b : c.bodies) out.push_back(b.name);
  } else if (!c.markers.empty()) {
    for (const Marker& m : c.markers) out.push_back(m.name);
  } else if (!c.segments.empty()) {
    for (const Segment& s : c.segments) out.push_back(s.name);
  } else {
    for (const Channel& ch : c.channels) out.push_back(ch.name);
  }
  return out;
}

TEST(Measurement, EveryFileAsTheGeneratorWroteIt) {
  for (const auto& [file, want] : expected()["files"].items()) {
    SCOPED_TRACE(file);
    const ParseResult r = parse_file("measurement/" + file);
    ASSERT_FALSE(r.error) << r.error.message;
    const Capture& c = r.capture;
    EXPECT_EQ(to_string(c.kind), want["kind"].get<std::string>());
    EXPECT_EQ(c.frame_count(), want["frames"].get<size_t>());
    EXPECT_EQ(c.metadata.frequency, want["frequency"].get<double>());
    EXPECT_NEAR(c.time.front(), want["first_time"].get<double>(), 1e-9);
    EXPECT_NEAR(c.time.back(), want["last_time"].get<double>(), 1e-9);
    EXPECT_EQ(item_names(c), want["items"].get<std::vector<std::string>>());
    for (const Warning& w : c.warnings) ADD_FAILURE() << "warning: " << w.message;
  }
}

// The mistyped number in the first data row is an error like the same mistake further down: it
// is not taken for a text column.
TEST(Measurement, AMistypedNumberIsAnErrorInAnyRow) {
  for (const char* key : {"broken", "broken_first_row"}) {
    SCOPED_TRACE(key);
    const nlohmann::json& want = expected()[key];
    const ParseResult r = parse_file("measurement/" + want["file"].get<std::string>());
    EXPECT_EQ(to_string(r.error.code), want["code"].get<std::string>());
    EXPECT_EQ(r.error.line, want["line"].get<uint64_t>());
    EXPECT_EQ(r.error.column, want["column"].get<uint32_t>());
    EXPECT_NE(r.error.message.find("'" + want["column_name"].get<std::string>() + "'"), std::string::npos);
    EXPECT_NE(r.error.message.find(want["found"].get<std::string>()), std::string::npos) << r.error.message;
  }
}

// gait.py SKELETON: (segment, parent, the child's origin in the parent's frame, mm).
struct Bone {
  const char* name;
  const char* parent;
  double x, y, z;
};
const Bone kBones[] = {
    {"Spine", "Hips", 0, 0, 110},           {"Spine1", "Spine", 0, 0, 140},
    {"Neck", "Spine1", 0, 0, 220},          {"Head", "Neck", 0, 0, 100},
    {"LeftShoulder", "Spine1", 0, 40, 180}, {"LeftArm", "LeftShoulder", 0, 150, 0},
    {"LeftForeArm", "LeftArm", 0, 0, -290}, {"LeftHand", "LeftForeArm", 0, 0, -260},
    {"RightShoulder", "Spine1", 0, -40, 180}, {"RightArm", "RightShoulder", 0, -150, 0},
    {"RightForeArm", "RightArm", 0, 0, -290}, {"RightHand", "RightForeArm", 0, 0, -260},
    {"LeftUpLeg", "Hips", 0, 90, -60},      {"LeftLeg", "LeftUpLeg", 0, 0, -460},
    {"LeftFoot", "LeftLeg", 0, 0, -450},    {"LeftToeBase", "LeftFoot", 140, 0, -75},
    {"RightUpLeg", "Hips", 0, -90, -60},    {"RightLeg", "RightUpLeg", 0, 0, -460},
    {"RightFoot", "RightLeg", 0, 0, -450},  {"RightToeBase", "RightFoot", 140, 0, -75},
};

const Segment* find_segment(const Capture& c, const std::string& name) {
  for (const Segment& s : c.segments) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

// Each child's origin is its parent's origin plus the parent's rotation (the quaternion, scalar
// last) applied to the bone's offset: the segments' positions and quaternions agree with the
// generator's model to the file's precision (3 decimals in mm, 6 in the quaternion).
TEST(Measurement, SkeletonSegmentsFollowTheGeneratorsBones) {
  const ParseResult r = parse_file("measurement/walk_01_s_Walker.tsv");
  ASSERT_FALSE(r.error) << r.error.message;
  const Capture& c = r.capture;
  ASSERT_EQ(c.segments.size(), 21u);
  EXPECT_EQ(c.skeleton_name, "");  // the file gives it only in its name (_s_Walker)
  const size_t n = c.frame_count();
  for (const Bone& bone : kBones) {
    SCOPED_TRACE(bone.name);
    const Segment* child = find_segment(c, bone.name);
    const Segment* parent = find_segment(c, bone.parent);
    ASSERT_TRUE(child && parent);
    ASSERT_EQ(child->quaternion.size(), 4 * n);
    for (size_t i = 0; i < n; ++i) {
      ASSERT_TRUE(child->tracked[i] && parent->tracked[i]);
      const double* q = &parent->quaternion[4 * i];
      const Eigen::Quaterniond rot(q[3], q[0], q[1], q[2]);  // Eigen takes w first
      EXPECT_NEAR(rot.norm(), 1.0, 2e-6);
      const Eigen::Vector3d want =
          Eigen::Vector3d(parent->x[i], parent->y[i], parent->z[i]) + rot.normalized() * Eigen::Vector3d(bone.x, bone.y, bone.z);
      EXPECT_NEAR(child->x[i], want.x(), 0.01) << "frame " << i + 1;
      EXPECT_NEAR(child->y[i], want.y(), 0.01) << "frame " << i + 1;
      EXPECT_NEAR(child->z[i], want.z(), 0.01) << "frame " << i + 1;
    }
  }
}

// The segments hold the same numbers as the channels, which stay as they were.
TEST(Measurement, SegmentsAndTheirChannelsAgree) {
  const ParseResult r = parse_file("measurement/walk_01_s_Walker.tsv");
  ASSERT_FALSE(r.error);
  const Capture& c = r.capture;
  ASSERT_EQ(c.channels.size(), 21u * 7);
  for (size_t s = 0; s < c.segments.size(); ++s) {
    const Segment& seg = c.segments[s];
    EXPECT_EQ(c.channels[7 * s].name, seg.name + " X");
    EXPECT_EQ(c.channels[7 * s + 6].name, seg.name + " QW");
    EXPECT_TRUE(same_values(seg.x, c.channels[7 * s].values));
    EXPECT_TRUE(same_values(seg.z, c.channels[7 * s + 2].values));
    for (size_t i = 0; i < c.frame_count(); ++i) {
      for (size_t k = 0; k < 4; ++k) ASSERT_EQ(seg.quaternion[4 * i + k], c.channels[7 * s + 3 + k].values[i]);
    }
  }
  // The first row as the file writes it: Hips -250.000 0.000 1029.865 -0.024886 -0.000703 0.028228 0.999291.
  const Segment& hips = c.segments[0];
  EXPECT_EQ(hips.x[0], -250.0);
  EXPECT_EQ(hips.z[0], 1029.865);
  EXPECT_EQ(hips.quaternion[0], -0.024886);
  EXPECT_EQ(hips.quaternion[3], 0.999291);
}

// tests/data/fixtures/skeleton.tsv: segments prefixed with the skeleton's name, Q_Head unsolved at
// frame 6 (all seven values empty).
TEST(Measurement, AnUnsolvedSegmentIsUntrackedAndTheSkeletonNamedByItsPrefix) {
  const ParseResult r = parse_file("fixtures/skeleton.tsv");
  ASSERT_FALSE(r.error);
  const Capture& c = r.capture;
  EXPECT_EQ(c.skeleton_name, "Q");
  ASSERT_EQ(c.segments.size(), 3u);
  EXPECT_EQ(c.segments[2].name, "Q_Head");
  EXPECT_EQ(count_tracked(c.segments[0].tracked), 10u);
  EXPECT_EQ(count_tracked(c.segments[2].tracked), 9u);
  EXPECT_EQ(c.segments[2].tracked[5], 0);
  EXPECT_TRUE(std::isnan(c.segments[2].x[5]));
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isnan(c.segments[2].quaternion[5 * 4 + k]));
  EXPECT_EQ(c.segments[2].x[6], 340.4);
}

// One value of a segment missing: the whole segment is untracked in that frame (its channels keep
// the values there are); SKELETON_NAME names the skeleton.
TEST(Measurement, APartlyMissingSegmentIsUntrackedWhole) {
  const ParseResult r = parse_string(
      "NO_OF_FRAMES\t2\nFREQUENCY\t100\nSKELETON_NAME\tActor 1\nREFERENCE\tGLOBAL\n"
      "Frame\tTime\tA_Hips\tX\tY\tZ\tQX\tQY\tQZ\tQW\tA_Spine\tX\tY\tZ\n"
      "1\t0.0\t\t1\t2\t3\t0\t0\t0\t1\t\t4\t5\t6\n"
      "2\t0.01\t\t1\t2\t3\t0\t\t0\t1\t\t4\t5\t6\n");
  ASSERT_FALSE(r.error) << r.error.message;
  const Capture& c = r.capture;
  EXPECT_EQ(c.skeleton_name, "Actor 1");
  ASSERT_EQ(c.segments.size(), 1u);  // A_Spine has no quaternion: channels only
  EXPECT_EQ(c.channels.size(), 10u);
  EXPECT_EQ(c.segments[0].tracked[0], 1);
  EXPECT_EQ(c.segments[0].tracked[1], 0);
  EXPECT_TRUE(std::isnan(c.segments[0].x[1]));
  EXPECT_EQ(c.channels[0].values[1], 1.0);
}

TEST(Measurement, ForcePlateFromItsKeys) {
  for (int plate = 1; plate <= 2; ++plate) {
    SCOPED_TRACE(plate);
    const ParseResult r = parse_file("measurement/walk_01_f_" + std::to_string(plate) + ".tsv");
    ASSERT_FALSE(r.error) << r.error.message;
    const Capture& c = r.capture;
    ASSERT_EQ(c.force_plates.size(), 1u);
    const ForcePlate& p = c.force_plates[0];
    EXPECT_EQ(p.name, "Force-plate " + std::to_string(plate));
    EXPECT_EQ(p.type, "Kistler");
    EXPECT_EQ(p.model, "9281E");
    EXPECT_EQ(p.length, 600.0);
    EXPECT_EQ(p.width, 400.0);
    EXPECT_EQ(p.coordinates, PlateCoordinates::kLocal);
    EXPECT_EQ(c.metadata.samples, 500);
    // The README: 600 x 400 mm, top at Z = 0, centred at (300, 0, 0) and (900, 0, 0); corners
    // +x+y, -x+y, -x-y, +x-y in plate axes, plate x = lab +X and y = lab -Y.
    const double cx = plate == 1 ? 300 : 900;
    const double want[4][3] = {{cx + 300, -200, 0}, {cx - 300, -200, 0}, {cx - 300, 200, 0}, {cx + 300, 200, 0}};
    for (int k = 0; k < 4; ++k) {
      for (int a = 0; a < 3; ++a) EXPECT_EQ(p.corners[k][a], want[k][a]) << "corner " << k << " axis " << a;
    }
    for (int a = 0; a < 3; ++a) EXPECT_EQ(p.offset[a], 0.0);
    const char* names[3][3] = {{"Force_X", "Force_Y", "Force_Z"}, {"Moment_X", "Moment_Y", "Moment_Z"},
                               {"COP_X", "COP_Y", "COP_Z"}};
    const std::array<int32_t, 3>* groups[3] = {&p.force, &p.moment, &p.cop};
    for (int g = 0; g < 3; ++g) {
      for (int a = 0; a < 3; ++a) {
        ASSERT_GE((*groups[g])[a], 0);
        EXPECT_EQ(c.channels[(*groups[g])[a]].name, names[g][a]);
      }
    }
    // Statics of the plate (the README): Moment = COP x Force about the plate's centre, so where
    // the foot loads it COP_X = -Moment_Y / Force_Z and COP_Y = Moment_X / Force_Z (mm, Nm, N).
    const Array<double>& fz = c.channels[p.force[2]].values;
    const Array<double>& mx = c.channels[p.moment[0]].values;
    const Array<double>& my = c.channels[p.moment[1]].values;
    const Array<double>& copx = c.channels[p.cop[0]].values;
    const Array<double>& copy = c.channels[p.cop[1]].values;
    size_t loaded = 0;
    for (size_t i = 0; i < c.frame_count(); ++i) {
      if (fz[i] < 100) continue;
      ++loaded;
      EXPECT_NEAR(copx[i], -my[i] * 1000 / fz[i], 1e-3) << "sample " << i + 1;
      EXPECT_NEAR(copy[i], mx[i] * 1000 / fz[i], 1e-3) << "sample " << i + 1;
      EXPECT_LE(std::abs(copx[i]), p.length / 2);
      EXPECT_LE(std::abs(copy[i]), p.width / 2);
    }
    EXPECT_GT(loaded, 100u);
  }
}

TEST(Measurement, PlateCoordinatesAndMissingKeys) {
  const std::string rows = "SAMPLE\tTIME\tFx\tForce_Z\tcop_x\n1\t0.0\t1\t2\t3\n";
  const ParseResult lab = parse_string(
      "NO_OF_SAMPLES\t1\nFREQUENCY\t1000\nDESCRIPTION\tForce data in world (lab) coordinates\nDATA_INCLUDED\tForce\n"
      "FORCE_PLATE_CORNER_POSX_POSY_X\tabc\n" + rows);
  ASSERT_FALSE(lab.error) << lab.error.message;
  ASSERT_EQ(lab.capture.force_plates.size(), 1u);
  const ForcePlate& p = lab.capture.force_plates[0];
  EXPECT_EQ(p.coordinates, PlateCoordinates::kLab);
  EXPECT_TRUE(std::isnan(p.corners[0][0]));
  EXPECT_TRUE(std::isnan(p.length));
  EXPECT_EQ(p.force, (std::array<int32_t, 3>{-1, -1, 1}));  // Fx is not QTM's name
  EXPECT_EQ(p.cop[0], 2);                                    // case ignored
  ASSERT_EQ(lab.capture.warnings.size(), 1u);
  EXPECT_EQ(lab.capture.warnings[0].code, WarningCode::kBadKeyValue);
  EXPECT_EQ(lab.capture.warnings[0].line, 5u);

  const ParseResult system = parse_string(
      "NO_OF_SAMPLES\t1\nFREQUENCY\t1000\nDESCRIPTION\tForce data in world (lab) coordinates\nDATA_INCLUDED\tForce\n"
      "COORDINATE_SYSTEM\tLocal\n" + rows);
  EXPECT_EQ(system.capture.force_plates.at(0).coordinates, PlateCoordinates::kLocal);
  const ParseResult none = parse_string("NO_OF_SAMPLES\t1\nFREQUENCY\t1000\nDATA_INCLUDED\tForce\n" + rows);
  EXPECT_EQ(none.capture.force_plates.at(0).coordinates, PlateCoordinates::kUnknown);
  EXPECT_TRUE(parse_file("measurement/walk_01_a.tsv").capture.force_plates.empty());
}

TEST(Measurement, AnalogRateFromChannelFrequencies) {
  const ParseResult r = parse_file("fixtures/analog.tsv");
  EXPECT_EQ(r.capture.metadata.frequency, 1000.0);
  const std::string rows = "SAMPLE\tTIME\tA\tB\n1\t0.0\t1\t2\n2\t0.001\t1\t2\n";
  const auto rate = [&](const std::string& keys) {
    const ParseResult p = parse_string("DATA_INCLUDED\tANALOG\nCHANNEL_NAMES\tA\tB\n" + keys + rows);
    EXPECT_FALSE(p.error) << p.error.message;
    return p.capture.metadata.frequency;
  };
  EXPECT_TRUE(std::isnan(rate("CHANNEL_FREQUENCIES\t1000\t500\n")));  // no one rate for the rows
  EXPECT_EQ(rate("FREQUENCY\t2000\nCHANNEL_FREQUENCIES\t1000\t1000\n"), 2000.0);
  EXPECT_EQ(rate("CHANNEL_FREQUENCIES\t1000\t1000\nFREQUENCY\t2000\n"), 2000.0);
  // Without a TIME column the time is the sample number over that rate.
  const ParseResult untimed =
      parse_string("DATA_INCLUDED\tANALOG\nCHANNEL_FREQUENCIES\t500\t500\nFrame\tA\tB\n1\t1\t2\n2\t1\t2\n");
  ASSERT_FALSE(untimed.error) << untimed.error.message;
  EXPECT_EQ(untimed.capture.time[1], 1.0 / 500);
  EXPECT_TRUE(untimed.capture.warnings.empty());
}

TEST(Measurement, NoOfSamplesIsCheckedAgainstTheRows) {
  const ParseResult r =
      parse_string("NO_OF_SAMPLES\t3\nFREQUENCY\t100\nDATA_INCLUDED\tForce\nSAMPLE\tTIME\tForce_X\n1\t0\t1\n2\t0.01\t2\n");
  ASSERT_FALSE(r.error);
  EXPECT_EQ(r.capture.metadata.samples, 3);
  ASSERT_EQ(r.capture.warnings.size(), 1u);
  EXPECT_EQ(r.capture.warnings[0].code, WarningCode::kFrameCountMismatch);
  EXPECT_NE(r.capture.warnings[0].message.find("NO_OF_SAMPLES says 3"), std::string::npos);
}

// Words in the first row of a channel are errors in every kind that has channels; only a
// timecode column (SMPTE, IRIG) holds text.
TEST(Measurement, FirstRowWordsAreErrorsButTimecodesAreText) {
  const ParseResult eye = parse_string(
      "GAZE_VECTOR_NAME\tG\nFREQUENCY\t50\nSAMPLE\tTIME\tX Pos\tY Pos\n1\t0.0\tabc\t2\n2\t0.02\t1\t2\n");
  EXPECT_EQ(eye.error.code, ErrorCode::kBadNumber);
  EXPECT_EQ(eye.error.line, 4u);
  EXPECT_EQ(eye.error.column, 3u);
  const ParseResult analysis = parse_string(
      "NO_OF_DATA_TYPES\t1\nFREQUENCY\t100\nDATA_INCLUDED\tAngle\nDATA_TYPES\tKnee\nFrame\tTime\tKnee\n1\t0.0\t1,5\n");
  EXPECT_EQ(analysis.error.code, ErrorCode::kBadNumber);
  EXPECT_EQ(analysis.error.column, 3u);
  const ParseResult timecode = parse_string(
      "DATA_INCLUDED\tANALOG\nFREQUENCY\t100\nSAMPLE\tTIME\tSMPTE\tA\n1\t0.0\t01:36:04.14:01\t1.5\n2\t0.01\t01:36:04.14:02\t2\n");
  ASSERT_FALSE(timecode.error) << timecode.error.message;
  ASSERT_EQ(timecode.capture.channels.size(), 1u);
  EXPECT_EQ(timecode.capture.channels[0].name, "A");
  EXPECT_EQ(timecode.capture.channels[0].values[1], 2.0);
}

// sixdof inspect: the skeleton's segments and the force plate in the JSON and the text summary.
TEST(Measurement, InspectShowsSegmentsAndThePlate) {
  const ParseResult skeleton = parse_file("fixtures/skeleton.tsv");
  std::ostringstream json, text;
  cli::write_summary_json(skeleton.capture, json);
  cli::write_summary_text(skeleton.capture, text);
  const nlohmann::json j = nlohmann::json::parse(json.str());
  EXPECT_EQ(j["skeleton"]["name"], "Q");
  ASSERT_EQ(j["skeleton"]["segments"].size(), 3u);
  EXPECT_EQ(j["skeleton"]["segments"][2]["name"], "Q_Head");
  EXPECT_EQ(j["skeleton"]["segments"][2]["tracked"], 9);
  EXPECT_EQ(j["items"].size(), 21u);  // the channels stay items beside the segments
  EXPECT_NE(text.str().find("skeleton:    Q, 3 segments\n"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("  Q_Head  tracked 9 of 10\n"), std::string::npos);

  const ParseResult force = parse_file("measurement/walk_01_f_2.tsv");
  std::ostringstream fjson, ftext;
  cli::write_summary_json(force.capture, fjson);
  cli::write_summary_text(force.capture, ftext);
  const nlohmann::json p = nlohmann::json::parse(fjson.str())["force_plate"];
  EXPECT_EQ(p["name"], "Force-plate 2");
  EXPECT_EQ(p["coordinates"], "local");
  EXPECT_EQ(p["corners"][0], (nlohmann::json{1200, -200, 0}));
  EXPECT_EQ(p["corners"][2], (nlohmann::json{600, 200, 0}));
  EXPECT_EQ(p["length"], 600);
  EXPECT_EQ(p["force"], (nlohmann::json{0, 1, 2}));
  EXPECT_EQ(p["cop"], (nlohmann::json{6, 7, 8}));
  EXPECT_NE(ftext.str().find("force plate: Force-plate 2 (local coordinates), 600 x 400 mm"), std::string::npos)
      << ftext.str();
  EXPECT_FALSE(nlohmann::json::parse(fjson.str()).contains("skeleton"));
}

}  // namespace
}  // namespace sixdof::test
