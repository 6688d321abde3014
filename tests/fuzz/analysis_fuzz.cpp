// libFuzzer target: the analysis functions on random captures built from the bytes (NaN, inf,
// zero, huge, degenerate and non-orthogonal matrices, zero and non-unit quaternions, repeated or
// backward times, one-frame stretches). No crash, no infinity, and no NaN where a value is defined.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "sixdof/analysis.h"
#include "sixdof/events.h"
#include "sixdof/marker_segments.h"
#include "sixdof/spec.h"

namespace {

using namespace sixdof;
namespace an = sixdof::analysis;

struct Bytes {
  const uint8_t* p;
  size_t n;
  uint8_t u8() {
    if (!n) return 0;
    --n;
    return *p++;
  }
  double raw() {
    uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = bits << 8 | u8();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  // Mostly ordinary numbers, sometimes the hostile ones.
  double value(double scale) {
    const uint8_t k = u8();
    switch (k % 16) {
      case 0: return std::nan("");
      case 1: return k & 16 ? INFINITY : -INFINITY;
      case 2: return 0;
      case 3: return k & 16 ? 1e300 : -1e-300;
      case 4: return raw();
      default: return scale * (static_cast<int>(u8()) - 128) / 128.0 + (k >> 4);
    }
  }
};

void require(bool ok) {
  if (!ok) std::abort();
}
bool finite_or_nan(double v) { return std::isfinite(v) || std::isnan(v); }
bool moderate(double v) { return std::isfinite(v) && std::abs(v) < 1e6; }

// Frame k of a body, marker or segment: untracked one time in `one_in`, a position within ~scale.
template <class Item>
void place(Bytes& b, Item& it, size_t k, int one_in, double scale) {
  it.tracked[k] = b.u8() % one_in != 0;
  it.x[k] = b.value(scale);
  it.y[k] = b.value(scale);
  it.z[k] = b.value(scale);
}

Capture make_capture(Bytes& b) {
  Capture c;
  c.kind = Kind::k6D;
  const size_t frames = 1 + b.u8() % 40;
  c.frame.resize(frames);
  c.time.resize(frames);
  double t = 0;
  for (size_t k = 0; k < frames; ++k) {
    c.frame[k] = static_cast<int32_t>(k + 1);
    const uint8_t s = b.u8();
    t = s < 200 ? t + 0.01 : s < 230 ? t : s < 245 ? t - 0.01 : b.value(1);  // steady, repeated, backward, anything
    c.time[k] = t;
  }
  const size_t bodies = 1 + b.u8() % 2;
  for (size_t i = 0; i < bodies; ++i) {
    Body body;
    body.name = "b" + std::to_string(i);
    for (Array<double>* a : {&body.x, &body.y, &body.z, &body.residual}) a->resize(frames);
    for (auto& a : body.angles) a.resize(frames);
    body.rotation.resize(9 * frames);
    body.tracked.resize(frames);
    for (size_t k = 0; k < frames; ++k) {
      place(b, body, k, 8, 1000);
      const uint8_t kind = b.u8() % 4;
      const double a = b.value(3), e = b.value(3);
      const double m[9] = {std::cos(a), std::sin(a), 0, -std::sin(a) * std::cos(e), std::cos(a) * std::cos(e), std::sin(e),
                           std::sin(a) * std::sin(e), -std::cos(a) * std::sin(e), std::cos(e)};
      for (int j = 0; j < 9; ++j) {
        // A rotation, a perturbed one, anything, or zeros.
        body.rotation[9 * k + j] = kind == 0 ? m[j] : kind == 1 ? m[j] + b.value(0.01) : kind == 2 ? b.value(1) : 0;
      }
      for (int j = 0; j < 3; ++j) body.angles[j][k] = b.value(180);
    }
    c.bodies.push_back(std::move(body));
  }
  Marker m;
  m.name = "m";
  for (Array<double>* a : {&m.x, &m.y, &m.z}) a->resize(frames);
  m.tracked.resize(frames);
  for (size_t k = 0; k < frames; ++k) place(b, m, k, 5, 500);
  c.markers.push_back(std::move(m));
  Segment seg;
  seg.name = "s";
  for (Array<double>* a : {&seg.x, &seg.y, &seg.z}) a->resize(frames);
  seg.quaternion.resize(4 * frames);
  seg.tracked.resize(frames);
  for (size_t k = 0; k < frames; ++k) {
    place(b, seg, k, 6, 500);
    const uint8_t kind = b.u8() % 3;
    double q[4], n = 0;
    for (double& v : q) {
      v = b.value(1);
      n += v * v;
    }
    n = std::sqrt(n);
    // A unit quaternion, anything, or zeros.
    for (int j = 0; j < 4; ++j) seg.quaternion[4 * k + j] = kind == 0 ? (std::isfinite(n) && n > 0.1 ? q[j] / n : j == 3) : kind == 1 ? q[j] : 0;
  }
  c.segments.push_back(std::move(seg));
  return c;
}

// A quaternion of frame k that is a rotation: finite and of unit length.
bool unit_quaternion(const Segment& s, size_t k) {
  const double* q = s.quaternion.data() + 4 * k;
  const double n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return std::isfinite(n) && std::abs(n - 1) < 1e-9;
}

bool point_defined(const an::PointRef& p, size_t k) {
  return p.tracked[k] && moderate(p.x[k]) && moderate(p.y[k]) && moderate(p.z[k]);
}
bool steps_ok(const double* t, size_t k) {
  return moderate(t[k - 1]) && moderate(t[k]) && moderate(t[k + 1]) && t[k] - t[k - 1] > 1e-6 && t[k + 1] - t[k] > 1e-6;
}

void check_rotations(const an::Rotations& r) {
  for (size_t k = 0; k < r.valid.size(); ++k) {
    if (!r.valid[k]) continue;
    const double* m = r.matrix.data() + 9 * k;
    for (int i = 0; i < 9; ++i) require(std::isfinite(m[i]));
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const double dot = m[3 * i] * m[3 * j] + m[3 * i + 1] * m[3 * j + 1] + m[3 * i + 2] * m[3 * j + 2];
        require(std::abs(dot - (i == j)) < 1e-9);
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes b{data, size};
  const Capture c = make_capture(b);
  const size_t frames = c.frame_count();
  const double* t = c.time.data();
  for (const Body& body : c.bodies) {
    const an::Rotations r = an::project_rotations(body.rotation.data(), body.tracked.data(), frames);
    check_rotations(r);
    const Array<double> q = an::quaternions(r), v = an::rotation_vectors(r);
    for (size_t k = 0; k < frames; ++k) {
      for (int i = 0; i < 4; ++i) require(r.valid[k] ? std::isfinite(q[4 * k + i]) : std::isnan(q[4 * k + i]));
      for (int i = 0; i < 3; ++i) require(r.valid[k] ? std::isfinite(v[3 * k + i]) : std::isnan(v[3 * k + i]));
    }
    for (const std::string& name : an::sequence_names()) {
      an::Sequence s;
      an::parse_sequence(name, &s);
      an::EulerOptions o;
      o.unwrap = b.u8() & 1;
      const an::EulerAngles e = an::euler_series(r, s, o);
      for (size_t k = 0; k < frames; ++k) {
        for (int i = 0; i < 3; ++i) require(r.valid[k] ? std::isfinite(e.angles[i][k]) : std::isnan(e.angles[i][k]));
      }
    }
    an::detect_convention(body);
    const an::PointRef p = an::point_of(body);
    an::KinematicsOptions ko;
    ko.cutoff = b.u8() % 3 == 0 ? b.value(40) : 0;
    const an::Kinematics kin = an::kinematics(p, t, frames, ko);
    for (size_t k = 0; k < frames; ++k) {
      require(finite_or_nan(kin.speed[k]));
      for (int i = 0; i < 3; ++i) require(finite_or_nan(kin.velocity.v[i][k]) && finite_or_nan(kin.acceleration.v[i][k]));
      if (ko.cutoff == 0 && k > 0 && k + 1 < frames && point_defined(p, k - 1) && point_defined(p, k) &&
          point_defined(p, k + 1) && steps_ok(t, k)) {
        require(std::isfinite(kin.speed[k]) && std::isfinite(kin.acceleration.v[0][k]));
      }
    }
    for (bool local : {false, true}) {
      const an::Vector3Series w = an::angular_velocity(body.rotation.data(), body.tracked.data(), t, frames, local);
      for (size_t k = 0; k < frames; ++k) {
        const bool defined = k > 0 && k + 1 < frames && r.valid[k - 1] && r.valid[k] && r.valid[k + 1] && steps_ok(t, k);
        for (int i = 0; i < 3; ++i) require(defined ? std::isfinite(w.v[i][k]) : finite_or_nan(w.v[i][k]));
      }
    }
    const an::Stats st = an::statistics(body.x.data(), t, 0, frames);
    require(st.count == 0 || finite_or_nan(st.mean));
    const an::FilledPoint fp = an::fill_point(p, t, frames, b.u8() % 6, b.u8() & 1 ? an::FillMethod::kCubic : an::FillMethod::kLinear);
    for (size_t k = 0; k < frames; ++k) {
      // A filled frame was missing and now has a value; a measured one is kept as it was.
      if (fp.filled[k]) require(!point_defined(p, k) && std::isfinite(fp.p.v[0][k]) && std::isfinite(fp.p.v[2][k]));
      else if (point_defined(p, k)) require(fp.p.v[1][k] == body.y[k]);
    }
    check_rotations(an::fill_rotations(r, t, frames, b.u8() % 6).rotation);
  }
  const an::RelativePose rel = an::relative_pose(c.bodies.front(), c.bodies.back());
  check_rotations(rel.rotation);
  const an::PointRef m = an::point_of(c.markers[0]), o = an::point_of(c.bodies[0]);
  const Array<double> d = an::distance(m, o, frames), a = an::angle3(m, o, an::point_of(c.bodies.back()), frames);
  for (size_t k = 0; k < frames; ++k) {
    require(finite_or_nan(d[k]) && finite_or_nan(a[k]));
    if (point_defined(m, k) && point_defined(o, k)) require(std::isfinite(d[k]));
  }
  const Segment& seg = c.segments.front();
  for (const char* name : {"XYZ", "zxz", "ZYX"}) {
    an::Sequence seq;
    require(an::parse_sequence(name, &seq));
    const std::array<Array<double>, 3> ang = an::segment_angles(seg, seq);
    for (size_t k = 0; k < frames; ++k) {
      for (int i = 0; i < 3; ++i) {
        require(finite_or_nan(ang[i][k]));
        if (!seg.tracked[k]) require(std::isnan(ang[i][k]));
        else if (unit_quaternion(seg, k)) require(std::isfinite(ang[i][k]) && std::abs(ang[i][k]) <= 360);
      }
    }
  }
  // Segments from markers: two more markers where the bodies are, a segment, a point on it and
  // a segment through that point; where tracked, each rotation is orthonormal and right-handed.
  Capture ms = c;
  for (size_t k = 0; k < 2 && k < c.bodies.size(); ++k) {
    Marker extra;
    extra.name = "m" + std::to_string(k + 2);
    extra.x = c.bodies[k].x;
    extra.y = c.bodies[k].y;
    extra.z = c.bodies[k].z;
    extra.tracked = c.bodies[k].tracked;
    ms.markers.push_back(std::move(extra));
  }
  std::vector<an::SegmentDef> defs;
  for (const char* text : {"S=m;y:m>m2;z:m>m3", "P=S@1.5,-2,3e2", "T=m+P;x:P>m3;y:m2>m", "U=m;y:m>m;z:m2>m3"}) {
    an::SegmentDef d;
    if (an::parse_segment_def(text, &d).empty()) defs.push_back(d);
  }
  an::append_marker_segments(&ms, defs);
  for (const Body& body : ms.bodies) {
    if (body.name.size() != 1) continue;  // the segments from markers: S, T, U
    for (size_t k = 0; k < frames; ++k) {
      const double* r = body.rotation.data() + 9 * k;
      if (!body.tracked[k]) {
        require(std::isnan(r[0]) && std::isnan(body.x[k]));
        continue;
      }
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          const double dot = r[3 * i] * r[3 * j] + r[3 * i + 1] * r[3 * j + 1] + r[3 * i + 2] * r[3 * j + 2];
          require(std::abs(dot - (i == j ? 1.0 : 0.0)) < 1e-9);
        }
      }
      const double det = r[0] * (r[4] * r[8] - r[7] * r[5]) - r[3] * (r[1] * r[8] - r[7] * r[2]) + r[6] * (r[1] * r[5] - r[4] * r[2]);
      require(std::abs(det - 1) < 1e-9);
    }
  }
  for (const char* spec : {"joint:S:T", "joint:S:b0", "joint:T:S:XYZ", "joint:U:S"}) {
    const an::DeriveResult r = an::derive(ms, spec);
    for (const an::Column& col : r.derived.columns) {
      for (double x : col.values) require(finite_or_nan(x));
    }
  }
  // Foot contacts from the fuzzed markers (Zeni: heels and toes where the bodies are, the pelvis
  // the marker), and crossings of a body's x: events in time order, at the capture's times.
  {
    an::GaitMarkers g;
    g.time = t;
    g.frames = frames;
    const auto path = [](const Body& body) { return an::MarkerPath{body.x.data(), body.y.data(), body.z.data(), body.tracked.data()}; };
    for (int f = 0; f < 2; ++f) {
      g.heel[f] = path(c.bodies[f % c.bodies.size()]);
      g.toe[f] = path(c.bodies.back());
    }
    const Marker& pm = c.markers.front();
    g.pelvis.push_back({pm.x.data(), pm.y.data(), pm.z.data(), pm.tracked.data()});
    an::ContactOptions co;
    co.min_contact = b.value(0.2);
    co.min_flight = b.value(0.2);
    const an::MarkerEvents me = an::marker_events(g, co);
    for (size_t k = 1; k < me.events.size(); ++k) require(me.events[k - 1].time <= me.events[k].time || std::isnan(me.events[k].time));
    require(std::isfinite(me.progression.x) && std::isfinite(me.progression.y));
    an::CrossingOptions xo;
    xo.value = b.value(1000);
    xo.min_contact = b.value(0.1);
    xo.min_flight = b.value(0.1);
    const an::Crossings cr = an::detect_crossings(c.bodies[0].x.data(), t, frames, xo);
    for (size_t k = 0; k < cr.crossings.size(); ++k) {
      require(cr.crossings[k].index < frames);
      if (k) require(cr.crossings[k - 1].index < cr.crossings[k].index);
    }
  }
  // A definition's text from the input: read or refused, never a crash.
  {
    std::string text;
    for (int i = 0; i < 40 && b.n; ++i) text += static_cast<char>(b.u8());
    an::SegmentDef d;
    an::parse_segment_def(text, &d);
  }
  for (const char* spec : {"angles:s", "angles:s:zyx", "relative:s:b0", "angvel:s", "speed:s", "angles:b0", "angles:b1:zxz", "relative:b0:b1", "velocity:m:5", "speed:b0", "acceleration:m",
                           "angvel:b0:local", "distance:m:b0", "angle3:m:b0:b1", "angles:nope", "velocity:m:x",
                           "filled:m:cubic:0.05", "filled:b1", "filled:b0:linear:1e300"}) {
    const an::DeriveResult r = an::derive(c, spec);
    if (!r) continue;
    for (const an::Column& col : r.derived.columns) {
      require(col.values.size() == frames);
      for (double x : col.values) require(finite_or_nan(x));
    }
  }
  return 0;
}
