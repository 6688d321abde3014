// Rotations from Rot[]: projection onto the nearest rotation (against Eigen's SVD), degenerate
// matrices, quaternion hemispheres and rotation vectors (against Eigen's AngleAxis).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "sixdof/analysis.h"

namespace sixdof::analysis {
namespace {

std::array<double, 9> col_major(const Eigen::Matrix3d& m) {
  std::array<double, 9> a;
  Eigen::Map<Eigen::Matrix3d>(a.data()) = m;
  return a;
}

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

TEST(AnalysisRotation, ExactRotationIsKept) {
  std::mt19937 rng(1);
  for (int t = 0; t < 100; ++t) {
    const Eigen::Matrix3d r = random_rotation(rng);
    const auto m = col_major(r);
    const Projection p = project_rotation(m.data());
    ASSERT_TRUE(p.valid);
    EXPECT_LT(p.deviation, 1e-14);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(p.r[i], m[i], 1e-15);
  }
}

TEST(AnalysisRotation, PerturbedMatrixProjectsToEigenSvdPolarFactor) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  for (int t = 0; t < 200; ++t) {
    Eigen::Matrix3d m = random_rotation(rng);
    for (int i = 0; i < 9; ++i) m.data()[i] += noise(rng);
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d oracle = svd.matrixU() * svd.matrixV().transpose();
    ASSERT_GT(oracle.determinant(), 0);
    const auto a = col_major(m);
    const Projection p = project_rotation(a.data());
    ASSERT_TRUE(p.valid);
    const Eigen::Map<const Eigen::Matrix3d> r(p.r.data());
    EXPECT_LT((r - oracle).norm(), 1e-13);
    EXPECT_NEAR(p.deviation, (m - oracle).norm(), 1e-13);
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  }
}

TEST(AnalysisRotation, DegenerateMatricesAreFlaggedNotUsed) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::nan("");
  std::vector<std::array<double, 9>> bad = {
      {0, 0, 0, 0, 0, 0, 0, 0, 0},            // QTM's untracked pose
      {1, 0, 0, 0, 1, 0, 0, 0, -1},           // a reflection: det -1
      {2, 0, 0, 0, 2, 0, 0, 0, 2},            // det 8
      {0.5, 0, 0, 0, 0.5, 0, 0, 0, 0.5},      // det 1/8
      {1, 0, 0, 1, 0, 0, 0, 0, 1},            // rank 2
      {nan, 0, 0, 0, 1, 0, 0, 0, 1},
      {inf, 0, 0, 0, 1, 0, 0, 0, 1},
      {1e300, 0, 0, 0, 1e300, 0, 0, 0, 1e300},
      {1, 0.5, 0, -0.5, 1, 0, 0, 0, 1},       // 0.17 from the nearest rotation: beyond kMaxDeviation
  };
  for (const auto& m : bad) {
    const Projection p = project_rotation(m.data());
    EXPECT_FALSE(p.valid) << m[0] << " " << m[1] << " " << m[8];
    for (double v : p.r) EXPECT_TRUE(std::isnan(v));
  }
  // Series: the degenerate frames are counted and invalid; the good one is kept.
  std::vector<double> rot;
  for (const auto& m : bad) rot.insert(rot.end(), m.begin(), m.end());
  const double id[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  rot.insert(rot.end(), id, id + 9);
  const Rotations r = project_rotations(rot.data(), nullptr, bad.size() + 1);
  EXPECT_EQ(r.degenerate, bad.size());
  EXPECT_EQ(r.valid[bad.size()], 1);
  EXPECT_EQ(r.valid[0], 0);
  // An untracked frame is not counted as degenerate.
  std::vector<uint8_t> tracked(bad.size() + 1, 0);
  const Rotations u = project_rotations(rot.data(), tracked.data(), bad.size() + 1);
  EXPECT_EQ(u.degenerate, 0u);
  EXPECT_TRUE(std::isnan(u.deviation[bad.size()]));
}

TEST(AnalysisRotation, QuaternionsStayOnOneHemisphere) {
  // Two full turns about a tilted axis, 7 degrees a frame: q and -q alternate naively.
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
  const size_t n = 103;
  std::vector<double> rot(9 * n);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(7.0 * k * M_PI / 180, axis).toRotationMatrix();
    Eigen::Map<Eigen::Matrix3d>(rot.data() + 9 * k) = r;
  }
  const Rotations r = project_rotations(rot.data(), nullptr, n);
  const Array<double> q = quaternions(r);
  EXPECT_GE(q[0], 0);
  for (size_t k = 0; k < n; ++k) {
    const double h = 7.0 * k * M_PI / 360;
    const double sign = q[4 * k] * std::cos(h) + q[4 * k + 1] * std::sin(h) * axis.x() >= 0 ? 1 : -1;
    EXPECT_NEAR(q[4 * k], sign * std::cos(h), 1e-12);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(q[4 * k + 1 + i], sign * std::sin(h) * axis[i], 1e-12);
    if (k) {
      const double dot = q[4 * k] * q[4 * k - 4] + q[4 * k + 1] * q[4 * k - 3] + q[4 * k + 2] * q[4 * k - 2] +
                         q[4 * k + 3] * q[4 * k - 1];
      EXPECT_GT(dot, 0.99) << k;
    }
  }
}

TEST(AnalysisRotation, RotationVectorsMatchAngleAxis) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(0.0, M_PI - 1e-6);
  const size_t n = 50;
  std::vector<double> rot(9 * n);
  std::vector<Eigen::Vector3d> expected(n);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d axis = random_rotation(rng).col(0);
    const double a = k == 0 ? 0.0 : k == 1 ? 1e-9 : angle(rng);
    expected[k] = a * axis;
    Eigen::Map<Eigen::Matrix3d>(rot.data() + 9 * k) = Eigen::AngleAxisd(a, axis).toRotationMatrix();
  }
  const Array<double> v = rotation_vectors(project_rotations(rot.data(), nullptr, n));
  for (size_t k = 0; k < n; ++k) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(v[3 * k + i], expected[k][i], 1e-12) << k;
  }
}


// A segment's quaternion (QX QY QZ QW, scalar last) as the column-major matrix: 90 degrees about
// each axis by hand (the first column is where the segment's x axis points in the lab).
TEST(AnalysisSegments, QuaternionAsColumnMajorRotation) {
  const double h = std::sqrt(0.5);
  Segment s;
  s.name = "LeftFoot";
  const double q[4][4] = {{0, 0, h, h}, {h, 0, 0, h}, {0, h, 0, h}, {0, 0, 0, 0}};
  s.quaternion.resize(16);
  for (int i = 0; i < 16; ++i) s.quaternion[i] = q[i / 4][i % 4];
  for (Array<double>* a : {&s.x, &s.y, &s.z}) {
    a->resize(4);
    for (int i = 0; i < 4; ++i) (*a)[i] = 10.0 * i;
  }
  s.tracked.resize(4);
  for (int i = 0; i < 4; ++i) s.tracked[i] = 1;
  const Body b = segment_as_body(s);
  EXPECT_EQ(b.name, "LeftFoot");
  const double want[3][9] = {
      {0, 1, 0, -1, 0, 0, 0, 0, 1},  // about z: x -> y, y -> -x
      {1, 0, 0, 0, 0, 1, 0, -1, 0},  // about x: y -> z, z -> -y
      {0, 0, -1, 0, 1, 0, 1, 0, 0},  // about y: z -> x, x -> -z
  };
  for (int f = 0; f < 3; ++f) {
    EXPECT_EQ(b.tracked[f], 1);
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(b.rotation[9 * f + k], want[f][k], 1e-15) << "frame " << f << " entry " << k;
    EXPECT_EQ(b.x[f], 10.0 * f);
  }
  // A zero quaternion is no rotation: untracked, NaN.
  EXPECT_EQ(b.tracked[3], 0);
  EXPECT_TRUE(std::isnan(b.rotation[27]));
}

// A segment's angles (the viewer's plots): quarter turns about z, x and y are (0, 0, 90), (90, 0,
// 0) and (0, 90, 0) in XYZ (the last at gimbal lock, where the third angle is 0 as SciPy sets it);
// a zero quaternion is NaN; random quaternions give what angles:SEGMENT:XYZ's path gives (the SVD
// projection, then euler_series) to 1e-9 deg.
TEST(SegmentAngles, QuarterTurnsAndTheSpecPath) {
  const double h = std::sqrt(0.5);
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  const size_t n = 404;
  Segment s;
  s.name = "Hips";
  s.quaternion.resize(4 * n);
  const double q[4][4] = {{0, 0, h, h}, {h, 0, 0, h}, {0, h, 0, h}, {0, 0, 0, 0}};
  for (size_t i = 0; i < 4 * n; ++i) s.quaternion[i] = i < 16 ? q[i / 4][i % 4] : g(rng);
  for (Array<double>* a : {&s.x, &s.y, &s.z}) a->resize(n);
  s.tracked.resize(n);
  for (size_t i = 0; i < n; ++i) s.tracked[i] = 1;
  Sequence xyz;
  ASSERT_TRUE(parse_sequence("XYZ", &xyz));
  const std::array<Array<double>, 3> e = segment_angles(s, xyz);
  const double want[3][3] = {{0, 0, 90}, {90, 0, 0}, {0, 90, 0}};
  for (int f = 0; f < 3; ++f) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k][f], want[f][k], 1e-12) << "frame " << f << " angle " << k;
  }
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isnan(e[k][3]));
  const Body b = segment_as_body(s);
  const EulerAngles spec = euler_series(project_rotations(b.rotation.data(), b.tracked.data(), n), xyz);
  for (size_t f = 4; f < n; ++f) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k][f], spec.angles[k][f], 1e-9) << "frame " << f << " angle " << k;
  }
}
}  // namespace
}  // namespace sixdof::analysis
