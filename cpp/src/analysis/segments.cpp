// Skeleton segments as 6D bodies, so that every SPEC that takes a body takes a segment: the
// quaternion (QX QY QZ QW, scalar last, as QTM writes it) as a column-major rotation matrix; and
// a segment's Euler angles through that body, as the SPEC `angles:SEGMENT:SEQ` computes them.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sixdof/analysis.h"

namespace sixdof::analysis {

namespace {

// The rotation (column-major, as Rot[]) of quaternion q (QX QY QZ QW) into r9; false (r9 NaN)
// where the frame is untracked or the quaternion is zero or not finite.
bool segment_rotation(const double* q, bool tracked, double* r9) {
  Eigen::Map<Eigen::Matrix3d> r(r9);
  const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);  // Eigen: w first
  const double norm = quat.norm();
  if (tracked && norm > 0 && std::isfinite(norm)) {
    r = quat.normalized().toRotationMatrix();
    return true;
  }
  r.setConstant(std::nan(""));
  return false;
}

}  // namespace

Body segment_as_body(const Segment& s) {
  const size_t n = s.tracked.size();
  Body b;
  b.name = s.name;
  b.x = s.x;
  b.y = s.y;
  b.z = s.z;
  b.tracked = s.tracked;
  b.rotation.resize(9 * n);
  for (Array<double>& a : b.angles) {  // no angles of its own: no convention
    a.resize(n);
    std::fill(a.data(), a.data() + n, std::nan(""));
  }
  for (size_t i = 0; i < n; ++i) {
    if (!segment_rotation(s.quaternion.data() + 4 * i, s.tracked[i], b.rotation.data() + 9 * i)) b.tracked[i] = 0;
  }
  return b;
}

// The rotation of a tracked frame is a rotation to rounding, which project_rotation would leave
// as it is (to 1e-15): its angles are taken as they are, without the SVD that `angles:SEGMENT`
// runs on it (the same numbers to rounding away from gimbal lock, and far faster on a skeleton).
std::array<Array<double>, 3> segment_angles(const Segment& s, const Sequence& seq) {
  const size_t n = s.tracked.size();
  std::array<Array<double>, 3> out;
  for (Array<double>& a : out) a.resize(n);
  double r9[9];
  for (size_t i = 0; i < n; ++i) {
    const bool ok = segment_rotation(s.quaternion.data() + 4 * i, s.tracked[i], r9);
    const std::array<double, 3> e = ok ? euler_angles(r9, seq) : std::array<double, 3>{std::nan(""), std::nan(""), std::nan("")};
    for (int k = 0; k < 3; ++k) out[k][i] = e[k];
  }
  return out;
}

void append_segment_bodies(Capture* c) {
  for (const Segment& s : c->segments) c->bodies.push_back(segment_as_body(s));
}

}  // namespace sixdof::analysis
