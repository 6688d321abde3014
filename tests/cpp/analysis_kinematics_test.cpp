// Kinematics against analytic motions (constant velocity, a parabola, constant angular
// velocity: exact to rounding without a filter), the Butterworth filter against SciPy's butter +
// sosfiltfilt (golden data), gaps, relative pose, distance, angle, statistics, gap filling.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include <random>

#include "analysis/analysis_internal.h"
#include "sixdof/analysis.h"
#include "test_util.h"

namespace sixdof::analysis {
namespace {

struct Track {
  std::vector<double> t, x, y, z;
  std::vector<uint8_t> tracked;
  PointRef ref() const { return {x.data(), y.data(), z.data(), tracked.data()}; }
};

// Irregular time: 100 Hz with frames 7, 8 and 30 dropped (the Time column says so).
std::vector<double> irregular_time(size_t n) {
  std::vector<double> t;
  for (size_t i = 0; t.size() < n; ++i) {
    if (i == 7 || i == 8 || i == 30) continue;
    t.push_back(0.01 * static_cast<double>(i) + 3.0);
  }
  return t;
}

Track motion(size_t n, double (*f)(double, int)) {
  Track m;
  m.t = irregular_time(n);
  for (double t : m.t) {
    m.x.push_back(f(t, 0));
    m.y.push_back(f(t, 1));
    m.z.push_back(f(t, 2));
  }
  m.tracked.assign(n, 1);
  return m;
}

TEST(AnalysisKinematics, ConstantVelocityIsExact) {
  const Track m = motion(50, [](double t, int c) { return 100.0 * c - 250.0 + (c + 1) * 123.25 * t; });
  const Kinematics k = kinematics(m.ref(), m.t.data(), 50);
  EXPECT_TRUE(std::isnan(k.velocity.v[0][0]));
  EXPECT_TRUE(std::isnan(k.velocity.v[0][49]));
  for (size_t i = 1; i < 49; ++i) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(k.velocity.v[c][i], (c + 1) * 123.25, 1e-9) << i;
      EXPECT_NEAR(k.acceleration.v[c][i], 0, 1e-6) << i;
    }
    EXPECT_NEAR(k.speed[i], 123.25 * std::sqrt(14.0), 1e-9);
  }
}

TEST(AnalysisKinematics, ParabolaIsExactOnIrregularSteps) {
  const Track m = motion(40, [](double t, int c) { return -4900.0 * (c + 1) * t * t + 300.0 * t + 10.0 * c; });
  const Kinematics k = kinematics(m.ref(), m.t.data(), 40);
  for (size_t i = 1; i < 39; ++i) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(k.velocity.v[c][i], -9800.0 * (c + 1) * m.t[i] + 300.0, 1e-7) << i;
      EXPECT_NEAR(k.acceleration.v[c][i], -9800.0 * (c + 1), 1e-4) << i;
    }
  }
}

TEST(AnalysisKinematics, AGapStaysAGap) {
  Track m = motion(30, [](double t, int c) { return 10.0 * t + c; });
  for (size_t i = 12; i < 15; ++i) m.tracked[i] = 0;
  m.x[20] = std::nan("");  // a missing value is a gap too
  const Kinematics k = kinematics(m.ref(), m.t.data(), 30);
  for (size_t i : {11, 12, 13, 14, 15, 19, 20, 21}) {
    EXPECT_TRUE(std::isnan(k.velocity.v[0][i])) << i;
    EXPECT_TRUE(std::isnan(k.speed[i])) << i;
  }
  for (size_t i : {10, 16, 18, 22}) EXPECT_NEAR(k.velocity.v[0][i], 10.0, 1e-9) << i;
}

// Each output asked alone is the same bits as with all three, and the others stay empty.
TEST(AnalysisKinematics, OutputsAskedAloneAreTheSame) {
  Track m = motion(40, [](double t, int c) { return -4900.0 * (c + 1) * t * t + 300.0 * t + 10.0 * c; });
  m.tracked[17] = 0;
  m.y[25] = std::nan("");
  for (double cutoff : {0.0, 12.0}) {
    KinematicsOptions o;
    o.cutoff = cutoff;
    const Kinematics all = kinematics(m.ref(), m.t.data(), 40, o);
    for (unsigned outputs : {unsigned(kVelocity), unsigned(kSpeed), unsigned(kAcceleration)}) {
      o.outputs = outputs;
      const Kinematics k = kinematics(m.ref(), m.t.data(), 40, o);
      const bool v = outputs == kVelocity, s = outputs == kSpeed, a = outputs == kAcceleration;
      EXPECT_EQ(k.speed.size(), s ? 40u : 0u);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(k.velocity.v[c].size(), v ? 40u : 0u);
        EXPECT_EQ(k.acceleration.v[c].size(), a ? 40u : 0u);
        for (size_t i = 0; i < 40; ++i) {
          if (v) EXPECT_EQ(std::memcmp(&k.velocity.v[c][i], &all.velocity.v[c][i], 8), 0) << c << " " << i;
          if (a) EXPECT_EQ(std::memcmp(&k.acceleration.v[c][i], &all.acceleration.v[c][i], 8), 0) << c << " " << i;
        }
      }
      for (size_t i = 0; s && i < 40; ++i) EXPECT_EQ(std::memcmp(&k.speed[i], &all.speed[i], 8), 0) << i;
      EXPECT_TRUE(!v || std::isnan(k.velocity.v[0][17]));
      EXPECT_TRUE(!v || std::isfinite(k.velocity.v[0][20]));
    }
  }
}

// angular_velocity's two-frame path against the one-frame formula written out here, bit for bit,
// on rotations that take each way out of it: untracked frames, matrices far from orthogonal,
// one and two Newton steps side by side, each of Shepperd's four cases (trace > 0, then the largest
// diagonal entry: axes near x, y and z turned past 120 degrees), large turns between neighbours,
// time that stalls or is missing.
TEST(AnalysisKinematics, AngularVelocityTwoFramePathHasTheSameBits) {
  const size_t n = 4000;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> rot(9 * n), t(n);
  std::vector<uint8_t> tracked(n, 1);
  const double noise[] = {0, 1e-12, 1e-9, 1e-6, 1e-5, 3e-4, 1e-2};
  for (size_t k = 0; k < n; ++k) {
    t[k] = static_cast<double>(k) / 300 + (k % 97 == 0 && k ? -1.0 / 300 : 0);  // a stall every 97
    const double angle = 0.02 * static_cast<double>(k) + (k % 53 == 0 ? 1.0 : 0);
    const Eigen::Vector3d axis(std::sin(1e-3 * k), std::cos(2e-3 * k), (k / 500) % 2 ? 2.0 : 0.5);
    Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    const double eps = noise[(k / 7) % 7];
    for (int i = 0; i < 9; ++i) r.data()[i] += eps * u(rng);
    if (k % 211 == 0) r *= 0.5;  // far from orthogonal
    std::copy(r.data(), r.data() + 9, rot.data() + 9 * k);
    if (k % 131 == 0) tracked[k] = 0;
  }
  t[1500] = std::nan("");
  for (bool local : {false, true}) {
    const Vector3Series w = angular_velocity(rot.data(), tracked.data(), t.data(), n, local);
    size_t defined = 0;
    for (size_t k = 0; k < n; ++k) {
      double expected[3] = {kNaN, kNaN, kNaN};
      double qa[4], qb[4], qc[4];
      const double dt = k > 0 && k + 1 < n ? t[k + 1] - t[k - 1] : kNaN;
      if (k > 0 && k + 1 < n && tracked[k - 1] && tracked[k] && tracked[k + 1] &&
          projected_quaternion(rot.data() + 9 * (k - 1), kMaxDeviation, qa) &&
          projected_quaternion(rot.data() + 9 * k, kMaxDeviation, qb) &&
          projected_quaternion(rot.data() + 9 * (k + 1), kMaxDeviation, qc) && std::isfinite(dt) && dt > 0 &&
          t[k] > t[k - 1] && t[k + 1] > t[k]) {
        const double b[4] = {qa[0], -qa[1], -qa[2], -qa[3]};
        const double* l = local ? b : qc;
        const double* r = local ? qc : b;
        double d[4];
        quaternion_product(l, r, d);
        double v[3];
        rotation_vector_of(d, v);
        for (int i = 0; i < 3; ++i) expected[i] = finite_or_nan(v[i] * (kDeg / dt));
        ++defined;
      }
      for (int i = 0; i < 3; ++i) {
        const bool same = std::isnan(expected[i]) ? std::isnan(w.v[i][k]) : std::memcmp(&expected[i], &w.v[i][k], 8) == 0;
        EXPECT_TRUE(same) << "local " << local << " frame " << k << " component " << i << ": " << w.v[i][k]
                          << " expected " << expected[i];
      }
    }
    EXPECT_GT(defined, n * 3 / 4);
  }
}

TEST(AnalysisKinematics, ButterworthMatchesScipy) {
  const nlohmann::json g = nlohmann::json::parse(test::read_file(test::data_path("golden/analysis/butter.json")));
  for (const auto& c : g["cases"]) {
    Biquad f;
    ASSERT_TRUE(butterworth_lowpass(c["fc"], c["fs"], &f));
    const std::vector<double> sos = c["sos"];
    EXPECT_NEAR(f.b0, sos[0], 1e-15);
    EXPECT_NEAR(f.b1, sos[1], 1e-15);
    EXPECT_NEAR(f.b2, sos[2], 1e-15);
    EXPECT_NEAR(f.a1, sos[4], 1e-14);
    EXPECT_NEAR(f.a2, sos[5], 1e-14);
    std::vector<double> x = c["x"];
    const std::vector<double> y = c["y"];
    // The padding SciPy was given is filter_pad's, at most n - 1.
    const size_t pad = filter_pad(c["fc"], c["fs"]);
    EXPECT_EQ(std::min(pad, x.size() - 1), c["pad"].get<size_t>()) << c["fc"];
    ASSERT_TRUE(filtfilt(f, x.data(), x.size(), pad));
    // Every sample, edges included: the same odd padding and the same initial state.
    for (size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(x[i], y[i], 1e-9 * (1 + std::abs(y[i]))) << c["fc"] << " " << i;
  }
  Biquad f;
  EXPECT_FALSE(butterworth_lowpass(50, 100, &f));
  EXPECT_FALSE(butterworth_lowpass(0, 100, &f));
  EXPECT_FALSE(butterworth_lowpass(std::nan(""), 100, &f));
  double nine[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_FALSE(filtfilt(f, nine, 9));
  EXPECT_EQ(nine[8], 9);
}

// A point moving at 190 mm/s with a slow sway, 300 Hz, filtered at 8 Hz, tracked in two stretches:
// the filtered velocity is within 3 mm/s of the true one at every frame, the ends of each stretch
// included (what is left there is the odd extension's turn of the sway's curvature). With scipy's
// default padding (9 samples) the filter's start-up is left at the ends, 64 mm/s off at the last
// frames, and this fails.
TEST(AnalysisKinematics, FilteredVelocityHoldsToTheEndsOfEachStretch) {
  const double fs = 300, w = 2 * std::acos(-1.0) * 0.5;
  const size_t n = 1000;
  Track m;
  for (size_t k = 0; k < n; ++k) {
    const double t = k / fs;
    m.t.push_back(t);
    m.x.push_back(190 * t + 20 * std::sin(w * t));
    m.y.push_back(-40 * t);
    m.z.push_back(5);
    m.tracked.push_back(k < 400 || k >= 420);  // a gap of 20 frames
  }
  KinematicsOptions o;
  o.cutoff = 8;
  const Kinematics kin = kinematics(m.ref(), m.t.data(), n, o);
  EXPECT_TRUE(kin.warnings.empty());
  size_t checked = 0;
  double worst = 0;
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(kin.velocity.v[0][k])) continue;
    worst = std::max(worst, std::abs(kin.velocity.v[0][k] - (190 + 20 * w * std::cos(w * m.t[k]))));
    EXPECT_NEAR(kin.velocity.v[1][k], -40, 0.5) << k;
    ++checked;
  }
  EXPECT_EQ(checked, n - 20 - 4);  // every frame but the gap and the first and last of each stretch
  EXPECT_LT(worst, 3.0);
}

TEST(AnalysisKinematics, FilteredVelocityPerStretchMatchesScipy) {
  const nlohmann::json g = nlohmann::json::parse(test::read_file(test::data_path("golden/analysis/butter.json")))["gapped"];
  const double fs = g["fs"];
  const size_t gap = g["gap"];
  Track m;
  std::vector<double> expected;  // SciPy's filtered x, NaN in gaps
  for (const auto& s : g["stretches"]) {
    if (!m.t.empty()) {
      for (size_t i = 0; i < gap; ++i) {
        m.t.push_back(static_cast<double>(m.t.size()) / fs);
        m.x.push_back(0);
        m.y.push_back(0);
        m.z.push_back(0);
        m.tracked.push_back(0);
        expected.push_back(std::nan(""));
      }
    }
    const std::vector<double> x = s["x"], y = s["y"];
    for (size_t i = 0; i < x.size(); ++i) {
      m.t.push_back(static_cast<double>(m.t.size()) / fs);
      m.x.push_back(x[i]);
      m.y.push_back(-2 * x[i]);
      m.z.push_back(0.5 * x[i]);
      m.tracked.push_back(1);
      expected.push_back(y[i]);
    }
  }
  KinematicsOptions o;
  o.cutoff = g["fc"];  // fs from the median step of Time
  const Kinematics k = kinematics(m.ref(), m.t.data(), m.t.size(), o);
  EXPECT_EQ(k.short_stretches, 1u);
  ASSERT_EQ(k.warnings.size(), 1u);
  EXPECT_NE(k.warnings[0].find("too short"), std::string::npos);
  size_t checked = 0;
  for (size_t i = 1; i + 1 < m.t.size(); ++i) {
    const bool interior = !std::isnan(expected[i - 1]) && !std::isnan(expected[i]) && !std::isnan(expected[i + 1]);
    if (!interior) {
      EXPECT_TRUE(std::isnan(k.velocity.v[0][i])) << i;
      continue;
    }
    const double v = (expected[i + 1] - expected[i - 1]) * fs / 2;
    EXPECT_NEAR(k.velocity.v[0][i], v, 1e-6) << i;
    EXPECT_NEAR(k.velocity.v[1][i], -2 * v, 2e-6) << i;
    EXPECT_NEAR(k.velocity.v[2][i], 0.5 * v, 1e-6) << i;
    ++checked;
  }
  EXPECT_EQ(checked, 118u + 7u + 38u);
}

TEST(AnalysisKinematics, ConstantAngularVelocityIsExact) {
  const size_t n = 60;
  const std::vector<double> t = irregular_time(n);
  const Eigen::Vector3d w_global(0.3, -1.2, 2.5), w_body(-0.7, 0.4, 1.9);  // rad/s
  const Eigen::Matrix3d r0 = Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  std::vector<double> global(9 * n), body(9 * n);
  for (size_t k = 0; k < n; ++k) {
    const double s = t[k] - t[0];
    Eigen::Map<Eigen::Matrix3d>(global.data() + 9 * k) =
        Eigen::AngleAxisd(w_global.norm() * s, w_global.normalized()).toRotationMatrix() * r0;
    Eigen::Map<Eigen::Matrix3d>(body.data() + 9 * k) =
        r0 * Eigen::AngleAxisd(w_body.norm() * s, w_body.normalized()).toRotationMatrix();
  }
  std::vector<uint8_t> tracked(n, 1);
  tracked[40] = 0;
  const Vector3Series g = angular_velocity(global.data(), tracked.data(), t.data(), n, false);
  const Vector3Series b = angular_velocity(body.data(), tracked.data(), t.data(), n, true);
  const double deg = 180 / M_PI;
  for (size_t k = 1; k + 1 < n; ++k) {
    if (k >= 39 && k <= 41) {
      EXPECT_TRUE(std::isnan(g.v[0][k])) << k;
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(g.v[i][k], w_global[i] * deg, 1e-8) << k;
      EXPECT_NEAR(b.v[i][k], w_body[i] * deg, 1e-8) << k;
    }
  }
  EXPECT_TRUE(std::isnan(g.v[0][0]));
  EXPECT_TRUE(std::isnan(g.v[0][n - 1]));
}

// The angular velocity's per-frame quaternion (projected_quaternion) is the quaternion of
// project_rotation's polar factor, on matrices printed to 6 and to 3 decimals (its two Newton
// paths), far from orthogonal (the general path), degenerate and not finite (not valid).
TEST(AnalysisKinematics, ProjectedQuaternionIsTheProjectionsQuaternion) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  size_t compared = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    Eigen::Matrix3d m = Eigen::AngleAxisd(M_PI * u(rng), axis).toRotationMatrix();
    const int kind = trial % 6;
    const double step = kind == 0 ? 1e-6 : kind == 1 ? 1e-3 : 0;
    if (step > 0) m = (m / step).array().round().matrix() * step;  // as a file prints it
    if (kind == 2) m += 0.01 * Eigen::Matrix3d::NullaryExpr([&] { return u(rng); });  // e > 1e-3
    if (kind == 3) m.col(0) = -m.col(0);                                              // det < 0
    if (kind == 4) m(1, 2) = trial % 12 == 4 ? NAN : INFINITY;
    double q[4];
    const bool ok = projected_quaternion(m.data(), kMaxDeviation, q);
    const Projection p = project_rotation(m.data(), kMaxDeviation);
    ASSERT_EQ(ok, p.valid) << trial;
    if (!ok) continue;
    double want[4];
    quaternion_of(p.r.data(), want);
    const double sign = q[0] * want[0] + q[1] * want[1] + q[2] * want[2] + q[3] * want[3] < 0 ? -1 : 1;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(q[i], sign * want[i], 1e-13) << trial;
    ++compared;
  }
  EXPECT_GT(compared, 1500u);
}

// The rotation vector of a small rotation (atan's series) against atan2, on both sides of the
// switch at |v| / w = 0.01.
TEST(AnalysisKinematics, SmallRotationVectorsMatchAtan2) {
  for (double angle : {0.0, 1e-12, 1e-6, 1e-3, 0.0199, 0.02, 0.0201, 0.5, 3.0}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    const double q[4] = {std::cos(angle / 2), std::sin(angle / 2) * axis.x(), std::sin(angle / 2) * axis.y(),
                         std::sin(angle / 2) * axis.z()};
    double v[3];
    rotation_vector_of(q, v);
    const double n = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double f = n > 0 ? 2 * std::atan2(n, q[0]) / n : 2;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(v[i], f * q[i + 1], 1e-16 + 1e-15 * std::abs(f * q[i + 1])) << angle;
  }
}

Body make_body(const std::string& name, size_t n, const std::function<Eigen::Matrix3d(size_t)>& r,
               const std::function<Eigen::Vector3d(size_t)>& p) {
  Body b;
  b.name = name;
  b.x.resize(n);
  b.y.resize(n);
  b.z.resize(n);
  b.rotation.resize(9 * n);
  b.tracked.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d v = p(k);
    b.x[k] = v.x();
    b.y[k] = v.y();
    b.z[k] = v.z();
    Eigen::Map<Eigen::Matrix3d>(b.rotation.data() + 9 * k) = r(k);
    b.tracked[k] = 1;
  }
  return b;
}

TEST(AnalysisKinematics, RelativePoseRecoversTheLocalMotion) {
  const size_t n = 20;
  auto ra = [](size_t k) { return Eigen::Matrix3d(Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d(0, 0.6, 0.8))); };
  auto rl = [](size_t k) { return Eigen::Matrix3d(Eigen::AngleAxisd(0.05 * k + 0.2, Eigen::Vector3d::UnitX())); };
  auto pa = [](size_t k) { return Eigen::Vector3d(100.0 + k, -50, 300); };
  auto pl = [](size_t k) { return Eigen::Vector3d(10, 20.0 * k, -5); };
  const Body a = make_body("A", n, ra, pa);
  Body b = make_body("B", n, [&](size_t k) { return Eigen::Matrix3d(ra(k) * rl(k)); },
                     [&](size_t k) { return Eigen::Vector3d(pa(k) + ra(k) * pl(k)); });
  b.tracked[5] = 0;
  const RelativePose rel = relative_pose(a, b);
  for (size_t k = 0; k < n; ++k) {
    if (k == 5) {
      EXPECT_FALSE(rel.rotation.valid[5]);
      EXPECT_TRUE(std::isnan(rel.position.v[0][5]));
      continue;
    }
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(rel.position.v[i][k], pl(k)[i], 1e-10);
    const Eigen::Map<const Eigen::Matrix3d> r(rel.rotation.matrix.data() + 9 * k);
    EXPECT_LT((r - rl(k)).norm(), 1e-14);
  }
}

TEST(AnalysisKinematics, DistanceAndAngle) {
  const std::vector<double> px = {0, 1, 5}, py = {0, 0, 5}, pz = {0, 0, 5};
  const std::vector<double> qx = {3, 0, 5}, qy = {4, 0, 5}, qz = {0, 0, 5};
  const std::vector<double> rx = {3, 0, 1}, ry = {0, 1, 2}, rz = {0, 0, 3};
  const std::vector<uint8_t> tr = {1, 1, 1};
  const PointRef p{px.data(), py.data(), pz.data(), tr.data()}, q{qx.data(), qy.data(), qz.data(), tr.data()},
      r{rx.data(), ry.data(), rz.data(), tr.data()};
  const Array<double> d = distance(p, q, 3);
  EXPECT_DOUBLE_EQ(d[0], 5);
  EXPECT_DOUBLE_EQ(d[1], 1);
  const Array<double> a = angle3(p, q, r, 3);
  EXPECT_NEAR(a[0], std::acos(0.8) * 180 / M_PI, 1e-12);  // at (3,4,0) between (0,0,0) and (3,0,0)
  EXPECT_NEAR(a[1], 90, 1e-12);
  EXPECT_TRUE(std::isnan(a[2]));  // P coincides with Q
}

TEST(AnalysisStatistics, NumbersTimesAndGaps) {
  const double nan = std::nan("");
  const std::vector<double> v = {nan, 2, 4, nan, nan, nan, 4, 5, 7, 9, nan};
  std::vector<double> t;
  for (size_t i = 0; i < v.size(); ++i) t.push_back(0.5 * i);
  const Stats s = statistics(v.data(), t.data(), 0, v.size());
  EXPECT_EQ(s.count, 6u);
  EXPECT_EQ(s.min, 2);
  EXPECT_EQ(s.max, 9);
  EXPECT_EQ(s.range, 7);
  EXPECT_DOUBLE_EQ(s.mean, 31.0 / 6);
  EXPECT_NEAR(s.sd, 2.48327740429189, 1e-12);  // numpy.std([2, 4, 4, 5, 7, 9], ddof=1)
  EXPECT_NEAR(s.rms, std::sqrt(191.0 / 6), 1e-12);
  EXPECT_EQ(s.time_of_min, 0.5);
  EXPECT_EQ(s.time_of_max, 4.5);
  EXPECT_DOUBLE_EQ(s.tracked_share, 6.0 / 11);
  EXPECT_EQ(s.longest_gap, 3u);
  EXPECT_DOUBLE_EQ(s.longest_gap_seconds, 2.0);  // from t = 1.0 to t = 3.0
  const Stats sub = statistics(v.data(), t.data(), 6, 9);
  EXPECT_EQ(sub.count, 3u);
  EXPECT_EQ(sub.longest_gap, 0u);
  const Stats none = statistics(v.data(), t.data(), 3, 6);
  EXPECT_EQ(none.count, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_EQ(none.tracked_share, 0);
}

TEST(AnalysisFill, LinearCubicAndSlerpOnlyUpToTheMaximum) {
  Track m = motion(30, [](double t, int c) { return (c + 1) * (t * t * t - 2 * t) + 7.0; });
  for (size_t i : {5, 6, 7, 15, 16, 17, 18, 19}) m.tracked[i] = 0;
  const FilledPoint cubic = fill_point(m.ref(), m.t.data(), 30, 3, FillMethod::kCubic);
  EXPECT_EQ(cubic.gaps_filled, 1u);
  for (size_t i : {5, 6, 7}) {
    EXPECT_EQ(cubic.filled[i], 1);
    EXPECT_NEAR(cubic.p.v[1][i], 2 * (std::pow(m.t[i], 3) - 2 * m.t[i]) + 7.0, 1e-9);  // a cubic: exact
  }
  for (size_t i : {15, 19}) {
    EXPECT_EQ(cubic.filled[i], 0);  // 5 frames: beyond max_gap, stays a gap
    EXPECT_TRUE(std::isnan(cubic.p.v[0][i]));
  }
  EXPECT_EQ(cubic.filled[4], 0);
  EXPECT_EQ(cubic.p.v[0][4], m.x[4]);
  const FilledPoint lin = fill_point(m.ref(), m.t.data(), 30, 10, FillMethod::kLinear);
  EXPECT_EQ(lin.gaps_filled, 2u);
  const double u = (m.t[17] - m.t[14]) / (m.t[20] - m.t[14]);
  EXPECT_NEAR(lin.p.v[2][17], m.z[14] + u * (m.z[20] - m.z[14]), 1e-12);

  // SLERP: a constant-rate rotation is recovered inside the gap.
  const size_t n = 10;
  std::vector<double> rot(9 * n), t(n);
  for (size_t k = 0; k < n; ++k) {
    t[k] = 0.1 * k;
    Eigen::Map<Eigen::Matrix3d>(rot.data() + 9 * k) = Eigen::AngleAxisd(0.25 * k, Eigen::Vector3d(1, 2, 2) / 3).toRotationMatrix();
  }
  std::vector<uint8_t> tr(n, 1);
  tr[3] = tr[4] = tr[5] = 0;
  const FilledRotations fr = fill_rotations(project_rotations(rot.data(), tr.data(), n), t.data(), n, 3);
  EXPECT_EQ(fr.gaps_filled, 1u);
  for (size_t k : {3, 4, 5}) {
    EXPECT_EQ(fr.filled[k], 1);
    EXPECT_TRUE(fr.rotation.valid[k]);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(fr.rotation.matrix[9 * k + i], rot[9 * k + i], 1e-12);
  }
  EXPECT_EQ(fill_rotations(project_rotations(rot.data(), tr.data(), n), t.data(), n, 2).gaps_filled, 0u);
}

}  // namespace
}  // namespace sixdof::analysis
