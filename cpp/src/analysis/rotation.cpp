// Rotations from Rot[]: the nearest rotation of each matrix (polar factor), quaternions on one
// hemisphere, rotation vectors.
#include <Eigen/Dense>
#include <cmath>

#include "analysis_internal.h"
#include "sixdof/analysis.h"

namespace sixdof::analysis {

namespace {

// The orthogonal polar factor of M (det > 0) by Newton's iteration X <- (X + X^-T) / 2, which
// converges quadratically for the near-orthogonal matrices a capture holds; Eigen's SVD where it
// does not settle in a few steps.
bool polar_factor(const Eigen::Matrix3d& m, Eigen::Matrix3d* r) {
  Eigen::Matrix3d x = m;
  // Newton's error goes as e -> e^2 / 8 from e = ||M^T M - I||: for e < 1e-3 (a rounded file's
  // matrices are near 1e-5) two steps reach rounding, without a third step to see it settle.
  const double e = (m.transpose() * m - Eigen::Matrix3d::Identity()).norm();
  const int fixed = e < 1e-7 ? 1 : e < 1e-3 ? 2 : 0;
  for (int it = 0; it < 12; ++it) {
    const double det = x.determinant();
    if (!(det > 0) || !std::isfinite(det)) return false;
    Eigen::Matrix3d cof;  // cofactor matrix = det * X^-T
    cof.col(0) = x.col(1).cross(x.col(2));
    cof.col(1) = x.col(2).cross(x.col(0));
    cof.col(2) = x.col(0).cross(x.col(1));
    const Eigen::Matrix3d next = 0.5 * (x + cof / det);
    if (fixed && it + 1 == fixed) {
      *r = next;
      return true;
    }
    const double step = (next - x).squaredNorm();
    x = next;
    if (step < 1e-30) {
      *r = x;
      return true;
    }
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d v = svd.matrixV();
  if ((u * v.transpose()).determinant() < 0) u.col(2) = -u.col(2);
  *r = u * v.transpose();
  return r->allFinite();
}

}  // namespace

Projection project_rotation(const double* m9, double max_deviation) {
  Projection p;
  p.r.fill(kNaN);
  p.deviation = kNaN;
  p.valid = false;
  for (int i = 0; i < 9; ++i) {
    if (!std::isfinite(m9[i])) return p;
  }
  const Eigen::Map<const Eigen::Matrix3d> m(m9);
  // Huge or tiny entries are scaled first so that the determinant cannot overflow (such a
  // matrix is far from a rotation anyway, but its deviation is still reported).
  const double max = m.cwiseAbs().maxCoeff();
  if (!(max > 0)) return p;
  const double scale = max > 1e50 || max < 1e-50 ? max : 1.0;
  Eigen::Matrix3d r;
  if (!polar_factor(m / scale, &r)) return p;  // false where det(M) <= 0
  p.deviation = (m - r).norm();
  if (!std::isfinite(p.deviation)) p.deviation = kNaN;
  if (!(p.deviation <= max_deviation)) return p;
  Eigen::Map<Eigen::Matrix3d>(p.r.data()) = r;
  p.valid = true;
  return p;
}

Rotations project_rotations(const double* rot, const uint8_t* tracked, size_t frames, double max_deviation) {
  Rotations out;
  out.matrix.resize(frames * 9);
  out.deviation.resize(frames);
  out.valid.resize(frames);
  for (size_t k = 0; k < frames; ++k) {
    double* dst = out.matrix.data() + 9 * k;
    if (tracked && !tracked[k]) {
      for (int i = 0; i < 9; ++i) dst[i] = kNaN;
      out.deviation[k] = kNaN;
      out.valid[k] = 0;
      continue;
    }
    const Projection p = project_rotation(rot + 9 * k, max_deviation);
    for (int i = 0; i < 9; ++i) dst[i] = p.r[i];
    out.deviation[k] = p.deviation;
    out.valid[k] = p.valid;
    out.degenerate += !p.valid;
  }
  return out;
}

namespace {

// The quaternion (w, x, y, z) of a column-major rotation by Shepperd's method (as Eigen's), not
// normalised: of a matrix orthonormal to rounding its norm is 1 to rounding already.
void shepperd_quaternion(const double* m, double q[4]) {
  const double m00 = m[0], m10 = m[1], m20 = m[2], m01 = m[3], m11 = m[4], m21 = m[5], m02 = m[6], m12 = m[7],
               m22 = m[8];
  const double trace = m00 + m11 + m22;
  if (trace > 0) {
    const double t = std::sqrt(trace + 1);
    const double s = 0.5 / t;
    q[0] = 0.5 * t;
    q[1] = (m21 - m12) * s;
    q[2] = (m02 - m20) * s;
    q[3] = (m10 - m01) * s;
  } else if (m00 >= m11 && m00 >= m22) {
    const double t = std::sqrt(m00 - m11 - m22 + 1);
    const double s = 0.5 / t;
    q[1] = 0.5 * t;
    q[0] = (m21 - m12) * s;
    q[2] = (m10 + m01) * s;
    q[3] = (m20 + m02) * s;
  } else if (m11 >= m22) {
    const double t = std::sqrt(m11 - m22 - m00 + 1);
    const double s = 0.5 / t;
    q[2] = 0.5 * t;
    q[0] = (m02 - m20) * s;
    q[3] = (m21 + m12) * s;
    q[1] = (m01 + m10) * s;
  } else {
    const double t = std::sqrt(m22 - m00 - m11 + 1);
    const double s = 0.5 / t;
    q[3] = 0.5 * t;
    q[0] = (m10 - m01) * s;
    q[1] = (m02 + m20) * s;
    q[2] = (m12 + m21) * s;
  }
}

}  // namespace

void quaternion_of(const double* r9, double q[4]) {
  shepperd_quaternion(r9, q);
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) q[i] /= n;
}

void rotation_vector_of(const double q_in[4], double v[3]) {
  double q[4] = {q_in[0], q_in[1], q_in[2], q_in[3]};
  if (q[0] < 0) {
    for (double& c : q) c = -c;
  }
  const double n2 = q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  double f;
  if (n2 < 1e-4 * q[0] * q[0]) {
    // 2 atan(x) / n with x = n / w < 0.01, by its series: the next term, x^10 / 11, is below
    // 1e-21 of the sum. The common case between neighbouring frames: no square root, no atan2.
    const double r = 1 / q[0];
    const double x2 = n2 * r * r;
    f = 2 * r * (1 + x2 * (-1.0 / 3 + x2 * (1.0 / 5 + x2 * (-1.0 / 7 + x2 * (1.0 / 9)))));
  } else {
    const double n = std::sqrt(n2);
    f = n > 0 ? 2 * std::atan2(n, q[0]) / n : 2 / q[0];
  }
  for (int i = 0; i < 3; ++i) v[i] = f * q[i + 1];
}

bool projected_quaternion(const double* m, double max_deviation, double q[4]) {
  const double* c0 = m;
  const double* c1 = m + 3;
  const double* c2 = m + 6;
  auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const double g00 = dot(c0, c0) - 1, g11 = dot(c1, c1) - 1, g22 = dot(c2, c2) - 1;
  const double g01 = dot(c0, c1), g02 = dot(c0, c2), g12 = dot(c1, c2);
  const double e2 = g00 * g00 + g11 * g11 + g22 * g22 + 2 * (g01 * g01 + g02 * g02 + g12 * g12);
  // NaN or inf entries give a NaN or inf e2, and the general path.
  if (!(e2 < 1e-6) || !(max_deviation >= 1e-3)) {
    const Projection p = project_rotation(m, max_deviation);
    if (p.valid) quaternion_of(p.r.data(), q);
    return p.valid;
  }
  // polar_factor's Newton steps X <- (X + cof(X) / det X) / 2: one for e < 1e-7, else two.
  double x[9], cof[9];
  for (int i = 0; i < 9; ++i) x[i] = m[i];
  const int steps = e2 < 1e-14 ? 1 : 2;
  for (int it = 0; it < steps; ++it) {
    auto cross = [](const double* a, const double* b, double* out) {
      out[0] = a[1] * b[2] - a[2] * b[1];
      out[1] = a[2] * b[0] - a[0] * b[2];
      out[2] = a[0] * b[1] - a[1] * b[0];
    };
    cross(x + 3, x + 6, cof);
    cross(x + 6, x, cof + 3);
    cross(x, x + 3, cof + 6);
    const double det = dot(x, cof);
    if (!(det > 0)) return false;
    const double r = 1 / det;
    for (int i = 0; i < 9; ++i) x[i] = 0.5 * (x[i] + cof[i] * r);
  }
  // The steps leave X orthonormal to rounding (e -> e^2 / 8 from e < 1e-3).
  shepperd_quaternion(x, q);
  return true;
}

Array<double> quaternions(const Rotations& r) {
  const size_t frames = r.valid.size();
  Array<double> out(frames * 4);
  double prev[4] = {1, 0, 0, 0};
  for (size_t k = 0; k < frames; ++k) {
    double* q = out.data() + 4 * k;
    if (!r.valid[k]) {
      for (int i = 0; i < 4; ++i) q[i] = kNaN;
      continue;
    }
    quaternion_of(r.matrix.data() + 9 * k, q);
    const double dot = q[0] * prev[0] + q[1] * prev[1] + q[2] * prev[2] + q[3] * prev[3];
    if (dot < 0) {
      for (int i = 0; i < 4; ++i) q[i] = -q[i];
    }
    for (int i = 0; i < 4; ++i) prev[i] = q[i];
  }
  return out;
}

Array<double> rotation_vectors(const Rotations& r) {
  const size_t frames = r.valid.size();
  Array<double> out(frames * 3);
  for (size_t k = 0; k < frames; ++k) {
    double* v = out.data() + 3 * k;
    if (!r.valid[k]) {
      v[0] = v[1] = v[2] = kNaN;
      continue;
    }
    double q[4];
    quaternion_of(r.matrix.data() + 9 * k, q);
    rotation_vector_of(q, v);
  }
  return out;
}

}  // namespace sixdof::analysis
