#include "c3d/frames.h"

#include <cmath>
#include <new>

namespace sixdof::c3d {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

}  // namespace

namespace {

// The points of every frame, for one processor type and storage.
template <Processor P, bool Float>
void points_as(const Bytes& b, const FrameLayout& l, std::vector<Marker>* markers) {
  const double nan = std::nan("");
  const size_t word = Float ? 4 : 2;
  const double unit = Float ? l.to_mm : l.point_scale * l.to_mm;
  const auto value = [](const uint8_t* p) { return Float ? float_at<P>(p) : int16_at<P>(p); };
  for (size_t f = 0; f < l.frames; ++f) {
    const uint8_t* at = b.data + l.data_offset + f * l.frame_bytes;
    for (size_t p = 0; p < l.points; ++p, at += 4 * word) {
      Marker& m = (*markers)[p];
      const bool valid = value(at + 3 * word) >= 0;
      m.tracked[f] = valid;
      m.x[f] = valid ? value(at) * unit : nan;
      m.y[f] = valid ? value(at + word) * unit : nan;
      m.z[f] = valid ? value(at + 2 * word) * unit : nan;
    }
  }
}

// n elements, not zeroed: every one is written.
template <typename T>
void uninitialized(Array<T>* a, size_t n) {
  if (!a->try_reserve(n)) throw std::bad_alloc();
  a->set_size(n);
}

}  // namespace

std::vector<Marker> read_points(const Bytes& b, const FrameLayout& l) {
  std::vector<Marker> markers(l.points);
  for (Marker& m : markers) {
    uninitialized(&m.x, l.frames);
    uninitialized(&m.y, l.frames);
    uninitialized(&m.z, l.frames);
    uninitialized(&m.tracked, l.frames);
  }
  switch (b.processor) {
    case Processor::kIntel: l.floats ? points_as<Processor::kIntel, true>(b, l, &markers) : points_as<Processor::kIntel, false>(b, l, &markers); break;
    case Processor::kDec: l.floats ? points_as<Processor::kDec, true>(b, l, &markers) : points_as<Processor::kDec, false>(b, l, &markers); break;
    case Processor::kMips: l.floats ? points_as<Processor::kMips, true>(b, l, &markers) : points_as<Processor::kMips, false>(b, l, &markers); break;
  }
  return markers;
}

namespace {

// The analog samples of every frame, for one processor type and storage.
template <Processor P, bool Float>
void analog_as(const Bytes& b, const FrameLayout& l, std::vector<Channel>* channels) {
  const size_t word = Float ? 4 : 2;
  const size_t point_bytes = l.points * 4 * word;
  for (size_t f = 0; f < l.frames; ++f) {
    const uint8_t* at = b.data + l.data_offset + f * l.frame_bytes + point_bytes;
    for (size_t s = 0; s < l.samples_per_frame; ++s) {
      const size_t i = f * l.samples_per_frame + s;
      for (size_t c = 0; c < l.channels; ++c, at += word) {
        const double raw = Float ? float_at<P>(at)
                           : l.analog_unsigned ? static_cast<uint16_t>(int16_at<P>(at))
                                               : int16_at<P>(at);
        (*channels)[c].values[i] = (raw - l.analog_offset[c]) * l.analog_scale[c];
      }
    }
  }
}

}  // namespace

std::vector<Channel> read_analog(const Bytes& b, const FrameLayout& l) {
  std::vector<Channel> channels(l.channels);
  for (Channel& c : channels) uninitialized(&c.values, l.frames * l.samples_per_frame);
  switch (b.processor) {
    case Processor::kIntel: l.floats ? analog_as<Processor::kIntel, true>(b, l, &channels) : analog_as<Processor::kIntel, false>(b, l, &channels); break;
    case Processor::kDec: l.floats ? analog_as<Processor::kDec, true>(b, l, &channels) : analog_as<Processor::kDec, false>(b, l, &channels); break;
    case Processor::kMips: l.floats ? analog_as<Processor::kMips, true>(b, l, &channels) : analog_as<Processor::kMips, false>(b, l, &channels); break;
  }
  return channels;
}

std::vector<Body> read_rotations(const Bytes& b, const RotationLayout& l) {
  std::vector<Body> bodies(l.segments);
  for (Body& body : bodies) {
    body.angle_names = {"Roll", "Pitch", "Yaw"};
    body.x.resize(l.frames);
    body.y.resize(l.frames);
    body.z.resize(l.frames);
    for (auto& a : body.angles) a.resize(l.frames);
    body.residual.resize(l.frames);
    body.rotation.resize(l.frames * 9);
    body.tracked.resize(l.frames);
  }
  const double nan = std::nan("");
  size_t at = static_cast<size_t>(l.offset);
  for (size_t f = 0; f < l.frames; ++f) {
    for (size_t s = 0; s < l.segments; ++s, at += 17 * 4) {
      Body& body = bodies[s];
      double m[17];
      bool finite = true;
      for (int k = 0; k < 17; ++k) {
        m[k] = b.f32(at + 4 * k);
        finite = finite && std::isfinite(m[k]);
      }
      // m[col * 4 + row]; the rotation is the upper-left 3x3, the position the last column.
      const bool tracked = finite && m[16] >= 0;
      body.tracked[f] = tracked;
      body.residual[f] = tracked ? m[16] : nan;
      double* r = &body.rotation[f * 9];
      for (int col = 0; col < 3; ++col) {
        for (int row = 0; row < 3; ++row) r[col * 3 + row] = tracked ? m[col * 4 + row] : nan;
      }
      body.x[f] = tracked ? m[12] * l.to_mm : nan;
      body.y[f] = tracked ? m[13] * l.to_mm : nan;
      body.z[f] = tracked ? m[14] * l.to_mm : nan;
      // R = Rx(roll) Ry(pitch) Rz(yaw): R02 = sin(pitch), R12 = -sin(roll) cos(pitch),
      // R22 = cos(roll) cos(pitch), R01 = -cos(pitch) sin(yaw), R00 = cos(pitch) cos(yaw).
      const double s02 = std::fmax(-1.0, std::fmin(1.0, r[6]));
      body.angles[0][f] = tracked ? std::atan2(-r[7], r[8]) * kRadToDeg : nan;
      body.angles[1][f] = tracked ? std::asin(s02) * kRadToDeg : nan;
      body.angles[2][f] = tracked ? std::atan2(-r[3], r[0]) * kRadToDeg : nan;
    }
  }
  return bodies;
}

}  // namespace sixdof::c3d
