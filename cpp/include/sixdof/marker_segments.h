// Segments from markers (issue 30): a frame per frame of the capture, built from an origin and two
// axes through the markers, as a body (position and rotation, like a 6D body), so every SPEC that
// takes a body takes it (angles, relative, angvel, velocity, joint); and the clinical joint angles
// of one segment in another (joint:PROXIMAL:DISTAL), as the ISB recommends (Grood & Suntay 1983;
// Wu et al. 2002): flexion about the proximal segment's medio-lateral axis, ab/adduction about
// the floating axis, rotation about the distal segment's long axis, i.e. the Cardan sequence ZXY
// of the distal frame in the proximal one for frames with X anterior, Y proximal, Z to the right.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/capture.h"

namespace sixdof::analysis {

// A point of a definition: the mean of one or more markers, by name ("RKNE", "RKNE+RKNM").
struct SegmentPoint {
  std::vector<std::string> markers;
};
// An axis of the segment (0 = x, 1 = y, 2 = z) pointing from one point towards another.
struct SegmentAxis {
  int axis = 1;
  SegmentPoint from, to;
};
// NAME=ORIGIN;A:FROM>TO;B:FROM>TO. The first axis is exact; the second is made perpendicular to
// it in the plane of the two (Gram-Schmidt); the third completes a right-handed frame. E.g. a
// right shank, ISB: "RShank=RANK+RMED;y:RANK+RMED>RKNE+RKNM;z:RMED>RANK" (origin between the
// malleoli, y up to the knee's centre, z to the right through the lateral malleolus).
//
// Or a cluster fitted by least squares (Söderkvist & Wedin 1993; the SVD of the markers'
// cross-covariance): NAME=fit:A,B,C[,D...][;ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO]. The cluster's
// reference shape is its markers' mean shape over the frames where all are present (or over a
// static trial's, marker_segment's `reference`); each frame's pose is that shape's best rigid fit
// to the markers present there, so three of them still give a pose. The frame is the origin and
// axes that follow, built as a segment's from the reference shape (the points' markers must be
// the cluster's), e.g. "RThigh=fit:RHJC,RKNE,RKNM,RTHI;RHJC;y:RKNE+RKNM>RHJC;z:RKNM>RKNE"; or,
// with none, the lab's axes at the shape's centroid in the reference (the first frame, of the
// file or the static trial, with all markers), so the pose reads relative to that one.
//
// Or a point fixed in a segment built before it: NAME=SEGMENT@X,Y,Z (mm in the segment's frame),
// a virtual marker the definitions after it may name: a hip joint centre in the pelvis's frame,
// "RHJC=Pelvis@-30.6,-86.8,90.2" (lower_body_template writes Harrington's).
struct SegmentDef {
  std::string name;
  SegmentPoint origin;
  SegmentAxis primary, secondary;
  std::string segment;                  // a point's segment; "" for a segment
  std::array<double, 3> local{{0, 0, 0}};  // a point's place in that segment's frame, mm
  std::vector<std::string> cluster;        // a cluster's markers; empty for the others
  bool is_point() const { return !segment.empty(); }
  bool is_cluster() const { return !cluster.empty(); }
  bool has_axes() const { return !origin.markers.empty(); }  // false for a cluster in the lab's axes
};

// "" and *out filled, or a sentence saying what in `text` does not read.
std::string parse_segment_def(std::string_view text, SegmentDef* out);
// The text parse_segment_def reads, for `def`.
std::string format_segment_def(const SegmentDef& def);

struct MarkerSegment {
  Body body;               // name, x y z (the origin, mm), rotation (columns: the axes), tracked;
                           // residual: a cluster's RMS fit error (mm), else empty
  std::string error;       // a marker not in the file, the two axes along one line
  size_t undefined = 0;    // frames where a defining marker is untracked (a cluster: under three)
  size_t collinear = 0;    // frames, all markers there, where the two axes are within 1 degree of one line
                           // (a cluster: where the markers present lie along one line)
  size_t partial = 0;      // a cluster's frames fitted with one or more of its markers missing
  // The bone a viewer draws: the first axis' FROM and TO points in the segment's frame (mm; their
  // mean over the tracked frames, a cluster's from its reference shape); NaN with no axes.
  std::array<double, 3> bone_from{}, bone_to{};
};
// The segment over every frame of `capture` (its markers), or error (and no body) where a marker
// is not in the file or the axes are one axis twice. Frames where a marker is untracked, or the
// axes are (nearly) parallel, are untracked; the body's angles are NaN (no convention of its own).
// A cluster's reference shape comes from `reference` (a static trial holding its markers) where
// given, else from `capture`.
MarkerSegment marker_segment(const Capture& capture, const SegmentDef& def, const Capture* reference = nullptr);

// A point definition's virtual marker over every frame (untracked where its segment has no pose),
// or *error where the segment is not a body of `capture`.
Marker segment_point(const Capture& capture, const SegmentDef& def, std::string* error);

// The warning for a segment built with collinear frames (m.collinear), else "".
std::string collinear_sentence(const SegmentDef& def, const MarkerSegment& m);

// Each definition in order: a segment appended to `capture`'s bodies, a point to its markers
// (so later definitions can name it); a sentence per definition that gave none (and none appended
// for it), and one per segment with collinear frames. `reference`: marker_segment's.
std::vector<std::string> append_marker_segments(Capture* capture, const std::vector<SegmentDef>& defs, const Capture* reference = nullptr);

// ---- A template: the lower body from the usual marker names ------------------------------------

// The definitions of the pelvis, thighs, shanks and feet (ISB axes: X anterior, Y proximal, Z
// right, on both sides) from the markers a lab's set has, matched by the usual spellings (LASI,
// L_ASIS, L_asis, LeftASIS; LKNE, L_knee, L_kneejoint_LA, L_FLE; LANK, L_ankle_LA, L_LM; LHEE,
// L_heel_B; LTOE, L_toe; medial knee and ankle markers where there are): the pelvis from both
// ASIS and both PSIS (or the sacrum), the hip joint centres by a regression (`hip`: Harrington et
// al. 2007 from the pelvis's width and depth, or Bell et al. 1990 from its width alone; their
// means over the tracked frames) unless the file has its own, the thigh from the hip joint
// centre to the knee's centre (the epicondyles' midpoint, or the lateral marker alone), the
// shank from the knee's centre to the ankle's, the foot from the heel to the toe. `missing`
// lists, per segment left out, the markers looked for.
enum class HipCentre : unsigned char { kHarrington2007, kBell1990 };
struct LowerBody {
  std::vector<std::string> definitions;  // parse_segment_def's text, in the order to build
  std::vector<std::string> missing;      // "RShank: no lateral ankle marker (RANK, R_ankle, ...)"
  double pelvis_width = 0, pelvis_depth = 0;  // mm: inter-ASIS, mid-ASIS to mid-PSIS
  // Where the hip joint centres come from: "Harrington et al. 2007", "Bell et al. 1990", "the
  // file's own" (its HJC markers), or "" with no pelvis.
  std::string hip_method;
};
LowerBody lower_body_template(const Capture& capture, HipCentre hip = HipCentre::kHarrington2007);
// Harrington's or Bell's hip joint centre, mm in the pelvis's frame (origin between the ASIS; X
// anterior, Y superior, Z right) for the right side (the left's z negated), from the pelvis's
// width (inter-ASIS) and depth (mid-ASIS to mid-PSIS, or the sacrum; Bell does not use it).
std::array<double, 3> hip_joint_centre(HipCentre hip, double pelvis_width, double pelvis_depth);
// "Harrington et al. 2007", "Bell et al. 1990".
const char* hip_centre_name(HipCentre hip);
// The markers whose arrays lower_body_template reads (the pelvis's, for its width and depth); of
// the others it reads only the names.
std::vector<std::string> lower_body_reads(const Capture& capture);

// ---- Joint angles -----------------------------------------------------------------------------

enum class JointType : unsigned char { kOther, kHip, kKnee, kAnkle };
enum class JointSide : unsigned char { kNone, kLeft, kRight };
struct JointMeaning {
  JointType type = JointType::kOther;
  JointSide side = JointSide::kNone;
};
// What the distal segment's name says: thigh, femur, upper leg -> hip; shank, tibia, leg, shin
// -> knee; foot -> ankle; its side from a Left/Right (or L/R before a capital or a separator)
// prefix, else the proximal's.
JointMeaning joint_meaning(std::string_view proximal, std::string_view distal);
// "Right knee", "Left hip", "RShank in RThigh" (other).
std::string joint_name(const JointMeaning& m, std::string_view proximal, std::string_view distal);

// The signs that turn the Cardan angles (ZXY) of the distal frame in the proximal one into the
// clinical ones: flexion positive (the knee's is -Z), adduction and internal rotation positive,
// the left side's X and Y negated so left and right read alike.
std::array<double, 3> joint_signs(const JointMeaning& m);

}  // namespace sixdof::analysis
