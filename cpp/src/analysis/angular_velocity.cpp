// Angular velocity from the rotations between neighbouring frames (analysis.h), two frames at a
// time where both take the common path (SSE2 natively, wasm SIMD128 where built with it), the
// same operations in the same order lane by lane as the one-frame path: the same bits.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>

#include "analysis_internal.h"
#include "pairs.h"
#include "sixdof/analysis.h"

namespace sixdof::analysis {

namespace {

// kBlock output frames at a time; the window holds the quaternions of the frames from the one
// before the block to the one after it (slot j: frame first + j).
constexpr size_t kBlock = 256;
struct Window {
  double q[4][kBlock + 2];
  uint8_t valid[kBlock + 2];
};

void quaternion_one(const double* rot, const uint8_t* tracked, size_t k, double max_deviation, Window* w, size_t j) {
  double q[4] = {0, 0, 0, 0};
  w->valid[j] = (!tracked || tracked[k]) && projected_quaternion(rot + 9 * k, max_deviation, q);
  for (int i = 0; i < 4; ++i) w->q[i][j] = q[i];
}

// projected_quaternion() of the matrices m (frame k) and m + 9 (frame k + 1) into window slots j,
// j + 1 where both are near orthogonal with the same number of Newton steps and det > 0 after
// them; else false with nothing written (the caller takes them one by one).
bool quaternion_pair(const double* m, double max_deviation, Window* w, size_t j) {
  if (!(max_deviation >= 1e-3)) return false;
  F2 x[9];
  for (int e = 0; e < 9; ++e) x[e] = F2{m[e], m[9 + e]};
  auto dot = [](const F2* a, const F2* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const F2 g00 = dot(x, x) - 1, g11 = dot(x + 3, x + 3) - 1, g22 = dot(x + 6, x + 6) - 1;
  const F2 g01 = dot(x, x + 3), g02 = dot(x, x + 6), g12 = dot(x + 3, x + 6);
  const F2 e2 = g00 * g00 + g11 * g11 + g22 * g22 + 2 * (g01 * g01 + g02 * g02 + g12 * g12);
  if (!all(e2 < 1e-6)) return false;
  const M2 one = e2 < 1e-14;
  if (one[0] != one[1]) return false;
  const int steps = one[0] ? 1 : 2;
  for (int it = 0; it < steps; ++it) {
    auto cross = [](const F2* a, const F2* b, F2* out) {
      out[0] = a[1] * b[2] - a[2] * b[1];
      out[1] = a[2] * b[0] - a[0] * b[2];
      out[2] = a[0] * b[1] - a[1] * b[0];
    };
    F2 cof[9];
    cross(x + 3, x + 6, cof);
    cross(x + 6, x, cof + 3);
    cross(x, x + 3, cof + 6);
    const F2 det = dot(x, cof);
    if (!all(det > 0)) return false;
    const F2 r = 1 / det;
    for (int i = 0; i < 9; ++i) x[i] = 0.5 * (x[i] + cof[i] * r);
  }
  // Shepperd's method (shepperd_quaternion in rotation.cpp), its case chosen lane by lane: the
  // trace where it is positive, else the largest diagonal entry (a body turned past 120 degrees).
  const F2 m00 = x[0], m10 = x[1], m20 = x[2], m01 = x[3], m11 = x[4], m21 = x[5], m02 = x[6], m12 = x[7], m22 = x[8];
  const F2 trace = m00 + m11 + m22;
  const M2 c0 = trace > 0;
  if (all(c0)) {  // both turned less than 120 degrees, nearly every frame: the trace case alone
    const F2 t = F2{std::sqrt(trace[0] + 1), std::sqrt(trace[1] + 1)};
    const F2 s = 0.5 / t;
    const F2 q[4] = {0.5 * t, (m21 - m12) * s, (m02 - m20) * s, (m10 - m01) * s};
    for (int i = 0; i < 4; ++i) std::memcpy(&w->q[i][j], &q[i], sizeof q[i]);
    w->valid[j] = w->valid[j + 1] = 1;
    return true;
  }
  const M2 c1 = ~c0 & (m00 >= m11) & (m00 >= m22);
  const M2 c2 = ~c0 & ~c1 & (m11 >= m22);
  const F2 u = select2(c0, trace + 1,
                       select2(c1, m00 - m11 - m22 + 1, select2(c2, m11 - m22 - m00 + 1, m22 - m00 - m11 + 1)));
  const F2 t = F2{std::sqrt(u[0]), std::sqrt(u[1])};
  const F2 s = 0.5 / t;
  const F2 h = 0.5 * t;
  const F2 a = (m21 - m12) * s, b = (m02 - m20) * s, c = (m10 - m01) * s;
  const F2 d = (m01 + m10) * s, e = (m02 + m20) * s, f = (m12 + m21) * s;
  const F2 q[4] = {select2(c0, h, select2(c1, a, select2(c2, b, c))),
                   select2(c0, a, select2(c1, h, select2(c2, d, e))),
                   select2(c0, b, select2(c1, d, select2(c2, h, f))),
                   select2(c0, c, select2(c1, e, select2(c2, f, h)))};
  for (int i = 0; i < 4; ++i) std::memcpy(&w->q[i][j], &q[i], sizeof q[i]);
  w->valid[j] = w->valid[j + 1] = 1;
  return true;
}

// The window's quaternions for frames first..first+n-1 (slots 0..n-1).
void quaternions(const double* rot, const uint8_t* tracked, size_t first, size_t n, double max_deviation, Window* w) {
  size_t j = 0;
  while (j < n) {
    const size_t k = first + j;
    if (j + 1 < n && (!tracked || (tracked[k] && tracked[k + 1])) && quaternion_pair(rot + 9 * k, max_deviation, w, j)) {
      j += 2;
      continue;
    }
    quaternion_one(rot, tracked, k, max_deviation, w, j++);
  }
}

// Frame k (window slot j) from slots j - 1 and j + 1, one frame: global q+ * conj(q-), the
// quaternion of R_k+1 R_k-1^T; local conj(q-) * q+.
void angular_velocity_one(const Window& w, size_t j, const double* time, size_t k, bool local, double* const out[3]) {
  const double dt = time[k + 1] - time[k - 1];
  if (!(w.valid[j - 1] && w.valid[j] && w.valid[j + 1] && std::isfinite(dt) && dt > 0 && time[k] > time[k - 1] &&
        time[k + 1] > time[k])) {
    for (int i = 0; i < 3; ++i) out[i][k] = kNaN;
    return;
  }
  const double a[4] = {w.q[0][j + 1], w.q[1][j + 1], w.q[2][j + 1], w.q[3][j + 1]};
  const double b[4] = {w.q[0][j - 1], -w.q[1][j - 1], -w.q[2][j - 1], -w.q[3][j - 1]};
  const double* l = local ? b : a;
  const double* r = local ? a : b;
  double d[4];
  quaternion_product(l, r, d);
  double v[3];
  rotation_vector_of(d, v);
  const double scale = kDeg / dt;
  for (int i = 0; i < 3; ++i) out[i][k] = finite_or_nan(v[i] * scale);
}

// Frames k and k + 1 (slots j, j + 1) at once where all four neighbouring rotations are valid,
// time increases from k - 1 to k + 2 and both rotations between neighbours are small enough for
// rotation_vector_of's series; else false with nothing written.
bool angular_velocity_pair(const Window& w, size_t j, const double* time, size_t k, bool local, double* const out[3]) {
  if (!(w.valid[j - 1] && w.valid[j] && w.valid[j + 1] && w.valid[j + 2])) return false;
  if (!(time[k] > time[k - 1] && time[k + 1] > time[k] && time[k + 2] > time[k + 1])) return false;
  const F2 dt = F2{time[k + 1], time[k + 2]} - F2{time[k - 1], time[k]};
  if (!std::isfinite(dt[0]) || !std::isfinite(dt[1])) return false;
  F2 a[4], b[4];
  for (int i = 0; i < 4; ++i) {
    a[i] = load2(&w.q[i][j + 1]);
    b[i] = load2(&w.q[i][j - 1]);
    if (i) b[i] = -b[i];
  }
  const F2* l = local ? b : a;
  const F2* r = local ? a : b;
  F2 d[4];
  quaternion_product(l, r, d);
  // rotation_vector_of: the shorter way round (negation flips the sign bit), then the series.
  const M2 flip = (d[0] < 0) & M2{INT64_MIN, INT64_MIN};
  for (F2& c : d) c = (F2)((M2)c ^ flip);
  const F2 n2 = d[1] * d[1] + d[2] * d[2] + d[3] * d[3];
  if (!all(n2 < 1e-4 * d[0] * d[0])) return false;
  const F2 rw = 1 / d[0];
  const F2 x2 = n2 * rw * rw;
  const F2 f = 2 * rw * (1 + x2 * (-1.0 / 3 + x2 * (1.0 / 5 + x2 * (-1.0 / 7 + x2 * (1.0 / 9)))));
  const F2 scale = kDeg / dt;
  for (int i = 0; i < 3; ++i) store2(out[i] + k, finite_or_nan2(f * d[i + 1] * scale));
  return true;
}

}  // namespace

Vector3Series angular_velocity(const double* rot, const uint8_t* tracked, const double* time, size_t frames,
                               bool local, double max_deviation) {
  Vector3Series out;
  angular_velocity(rot, tracked, time, frames, local, max_deviation, &out);
  return out;
}

void angular_velocity(const double* rot, const uint8_t* tracked, const double* time, size_t frames, bool local,
                      double max_deviation, Vector3Series* result) {
  Vector3Series& out = *result;
  for (auto& a : out.v) {
    if (!a.try_reserve(frames)) throw std::bad_alloc();
    a.set_size(frames);
  }
  if (frames < 3) {
    for (auto& a : out.v) std::fill(a.begin(), a.end(), kNaN);
    return;
  }
  for (auto& a : out.v) a[0] = a[frames - 1] = kNaN;
  Window w;
  double* const o[3] = {out.v[0].data(), out.v[1].data(), out.v[2].data()};
  for (size_t k0 = 1; k0 + 1 < frames; k0 += kBlock) {
    const size_t k1 = std::min(k0 + kBlock, frames - 1);  // output frames k0..k1-1
    quaternions(rot, tracked, k0 - 1, k1 - k0 + 2, max_deviation, &w);
    for (size_t k = k0; k < k1;) {
      const size_t j = k - k0 + 1;
      if (k + 1 < k1 && angular_velocity_pair(w, j, time, k, local, o)) {
        k += 2;
        continue;
      }
      angular_velocity_one(w, j, time, k, local, o);
      ++k;
    }
  }
}

}  // namespace sixdof::analysis
