// Skeleton segments as 6D bodies, so that every SPEC that takes a body takes a segment: the
// quaternion (QX QY QZ QW, scalar last, as QTM writes it) as a column-major rotation matrix.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sixdof/analysis.h"

namespace sixdof::analysis {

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
    const double* q = s.quaternion.data() + 4 * i;
    Eigen::Map<Eigen::Matrix3d> r(b.rotation.data() + 9 * i);  // column-major, as Rot[]
    const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);    // Eigen: w first
    const double norm = quat.norm();
    if (s.tracked[i] && norm > 0 && std::isfinite(norm)) {
      r = quat.normalized().toRotationMatrix();
    } else {
      r.setConstant(std::nan(""));
      b.tracked[i] = 0;
    }
  }
  return b;
}

void append_segment_bodies(Capture* c) {
  for (const Segment& s : c->segments) c->bodies.push_back(segment_as_body(s));
}

}  // namespace sixdof::analysis
