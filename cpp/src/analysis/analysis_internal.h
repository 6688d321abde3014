// Helpers shared by the analysis sources (not part of the public contract).
#pragma once

#include <cmath>
#include <limits>

namespace sixdof::analysis {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

// Overflow (huge coordinates, tiny steps) is undefined, not infinite.
inline double finite_or_nan(double v) { return std::isfinite(v) ? v : kNaN; }

// Unit quaternion (w, x, y, z) of a rotation (column-major).
void quaternion_of(const double* r9, double q[4]);
// Rotation vector (radians) of a unit quaternion; the shorter way round.
void rotation_vector_of(const double q[4], double v[3]);
// The unit quaternion of project_rotation(m9, max_deviation).r, false where that is not valid:
// the same polar factor, without the deviation and the matrix copies where M is within 1e-3 of
// orthogonal (then ||M - R||_F < ||M^T M - I||_F < 1e-3), project_rotation itself elsewhere.
bool projected_quaternion(const double* m9, double max_deviation, double q[4]);

}  // namespace sixdof::analysis
