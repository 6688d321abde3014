// synth_6d, the template of synth.h.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace sixdof::cli {

namespace synth_detail {

// 5 decimals, as QTM writes 6D values.
inline void put5(std::string& s, double v) {
  char buf[48];
  const int n = std::snprintf(buf, sizeof buf, "%.5f", v);
  s.append(buf, static_cast<size_t>(n));
}

}  // namespace synth_detail

template <typename Sink>
void synth_6d(const SynthOptions& o, Sink&& sink) {
  using synth_detail::put5;
  const int nb = o.bodies;
  // The header, with the frame count it announces.
  auto header = [&](uint64_t frames, std::string& s) {
    s += "NO_OF_FRAMES\t" + std::to_string(frames) + "\r\nNO_OF_CAMERAS\t8\r\nNO_OF_BODIES\t" +
         std::to_string(nb) + "\r\n";
    s += "FREQUENCY\t" + std::to_string(static_cast<int>(o.frequency)) + "\r\n";
    s += "NO_OF_ANALOG\t0\r\nANALOG_FREQUENCY\t0\r\nDESCRIPTION\t--\r\n";
    s += "TIME_STAMP\t2022-05-12, 10:21:33.118\t8802.15546300\r\nDATA_INCLUDED\t6D\r\nBODY_NAMES";
    for (int b = 0; b < nb; ++b) s += "\tbody-" + std::to_string(b);
    s += "\r\nBODY_FILTERS";
    for (int b = 0; b < nb; ++b) s += "\tNo filter";
    s += "\r\nFrame\tTime";
    for (int b = 0; b < nb; ++b) {
      s += "\tbody-" + std::to_string(b) +
           " X\tY\tZ\tRoll\tPitch\tYaw\tResidual\tRot[0]\tRot[1]\tRot[2]\tRot[3]\tRot[4]\tRot[5]\t"
           "Rot[6]\tRot[7]\tRot[8]";
      if (b + 1 < nb) s += '\t';
    }
    s += "\r\n";
  };
  const double kDeg = 3.14159265358979323846 / 180;
  // Row `frame` (from 1) appended to s.
  auto row = [&](uint64_t frame, std::string& s) {
    const double t = static_cast<double>(frame - 1) / o.frequency;
    s += std::to_string(frame);
    s += '\t';
    put5(s, t);
    for (int b = 0; b < nb; ++b) {
      s += '\t';
      const bool gap = o.gaps && ((frame + static_cast<uint64_t>(b) * 977) % 5000) < 12;
      if (gap) {
        for (int k = 0; k < 16; ++k) s += k ? "\t0.000" : "0.000";
      } else {
        const double ph = b * 0.7;
        const double x = 400 * std::sin(0.5 * t + ph) + 100 * b;
        const double y = 300 * std::cos(0.3 * t + ph) - 50 * b;
        const double z = 1000 + 150 * std::sin(0.8 * t + ph);
        const double roll = 30 * std::sin(1.1 * t + ph), pitch = 20 * std::sin(0.7 * t + ph);
        const double yaw = 170 * std::sin(0.2 * t + ph);
        const double cr = std::cos(roll * kDeg), sr = std::sin(roll * kDeg);
        const double cp = std::cos(pitch * kDeg), sp = std::sin(pitch * kDeg);
        const double cy = std::cos(yaw * kDeg), sy = std::sin(yaw * kDeg);
        // R = Rx(roll) Ry(pitch) Rz(yaw), written column-major.
        // clang-format off
        const double r[9] = {cp * cy, cr * sy + sr * sp * cy, sr * sy - cr * sp * cy,
                             -cp * sy, cr * cy - sr * sp * sy, sr * cy + cr * sp * sy,
                             sp, -sr * cp, cr * cp};
        // clang-format on
        put5(s, x);
        s += '\t';
        put5(s, y);
        s += '\t';
        put5(s, z);
        s += '\t';
        put5(s, roll);
        s += '\t';
        put5(s, pitch);
        s += '\t';
        put5(s, yaw);
        s += '\t';
        put5(s, 0.3 + 0.1 * std::sin(3 * t + ph));
        for (double v : r) {
          s += '\t';
          put5(s, v);
        }
      }
      if (b + 1 < nb) s += '\t';
    }
    s += "\r\n";
  };
  // The rows up to the one that passes target_bytes, counted first for NO_OF_FRAMES.
  uint64_t frames = 0;
  {
    std::string s;
    header(0, s);
    uint64_t size = s.size();
    do {
      s.clear();
      row(++frames, s);
      size += s.size();
    } while (size < o.target_bytes);
  }
  std::string s;
  s.reserve(1 << 20);
  header(frames, s);
  for (uint64_t frame = 1; frame <= frames; ++frame) {
    row(frame, s);
    if (s.size() >= (1u << 20)) {
      sink(s.data(), s.size());
      s.clear();
    }
  }
  if (!s.empty()) sink(s.data(), s.size());
}

}  // namespace sixdof::cli
