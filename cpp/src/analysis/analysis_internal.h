// Helpers shared by the analysis sources (not part of the public contract).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "sixdof/analysis.h"

namespace sixdof::analysis {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

// Overflow (huge coordinates, tiny steps) is undefined, not infinite.
inline double finite_or_nan(double v) { return std::isfinite(v) ? v : kNaN; }

// A biquad (transposed direct form II, as scipy.signal.sosfilt) over x[0..n) in place, forward
// or backward, carrying the state z0, z1: the low-pass of kinematics.cpp and the EMG's sections.
inline void biquad_pass(const Biquad& f, double* x, size_t n, bool backward, double& z0, double& z1) {
  for (size_t j = 0; j < n; ++j) {
    double& v = x[backward ? n - 1 - j : j];
    const double in = v;
    const double y = f.b0 * in + z0;
    z0 = f.b1 * in - f.a1 * y + z1;
    z1 = f.b2 * in - f.a2 * y;
    v = y;
  }
}

// Unit quaternion (w, x, y, z) of a rotation (column-major).
void quaternion_of(const double* r9, double q[4]);
// Rotation vector (radians) of a unit quaternion; the shorter way round.
void rotation_vector_of(const double q[4], double v[3]);
// The Hamilton product l * r of quaternions (w, x, y, z), into d: doubles, or two frames at once
// (pairs.h F2), with the same operations in the same order either way.
template <class T>
inline void quaternion_product(const T* l, const T* r, T* d) {
  d[0] = l[0] * r[0] - l[1] * r[1] - l[2] * r[2] - l[3] * r[3];
  d[1] = l[0] * r[1] + l[1] * r[0] + l[2] * r[3] - l[3] * r[2];
  d[2] = l[0] * r[2] - l[1] * r[3] + l[2] * r[0] + l[3] * r[1];
  d[3] = l[0] * r[3] + l[1] * r[2] - l[2] * r[1] + l[3] * r[0];
}
// The unit quaternion of project_rotation(m9, max_deviation).r, false where that is not valid:
// the same polar factor, without the deviation and the matrix copies where M is within 1e-3 of
// orthogonal (then ||M - R||_F < ||M^T M - I||_F < 1e-3), project_rotation itself elsewhere.
bool projected_quaternion(const double* m9, double max_deviation, double q[4]);

}  // namespace sixdof::analysis
