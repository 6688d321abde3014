// The second stage of the C3D reader: the data section's frames into the model's arrays, from a
// layout the parameters gave and that has been checked against the file's length.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "c3d/bytes.h"
#include "sixdof/capture.h"

namespace sixdof::c3d {

// Where the frames of POINT and ANALOG data are and how to read them. Every frame lies inside
// the file: data_offset + frames * frame_bytes <= size.
struct FrameLayout {
  uint64_t data_offset = 0;
  uint64_t frame_bytes = 0;
  size_t frames = 0;
  size_t points = 0;
  bool floats = false;         // POINT:SCALE < 0
  double point_scale = 1;      // |POINT:SCALE|: integer storage's unit, and the residual's
  double to_mm = 1;            // POINT:UNITS to millimetres
  size_t channels = 0;
  size_t samples_per_frame = 0;  // analog samples per channel in one frame
  bool analog_unsigned = false;  // ANALOG:FORMAT UNSIGNED
  std::vector<double> analog_offset;  // per channel
  std::vector<double> analog_scale;   // per channel: SCALE x GEN_SCALE
};

// One Marker per point (names left empty): x, y, z in mm; NaN and tracked 0 where the fourth
// word (residual and camera mask) is negative.
std::vector<Marker> read_points(const Bytes& b, const FrameLayout& l);

// One Channel per analog channel (names left empty), frames x samples_per_frame values each:
// (raw - OFFSET) x SCALE x GEN_SCALE.
std::vector<Channel> read_analog(const Bytes& b, const FrameLayout& l);

// ROTATION's data: per frame and segment a 4x4 pose (16 floats, column-major) and a reliability.
// Every frame lies inside the file: offset + frames * segments * 68 <= size.
struct RotationLayout {
  uint64_t offset = 0;
  size_t frames = 0;
  size_t segments = 0;
  double to_mm = 1;
};

// One Body per segment (names left empty): position (mm), rotation (column-major, as the TSV
// export's Rot[]), Roll/Pitch/Yaw in QTM's default R = Rx(roll) Ry(pitch) Rz(yaw), residual the
// reliability. Untracked (all NaN) where the reliability is negative or a value is not finite.
std::vector<Body> read_rotations(const Bytes& b, const RotationLayout& l);

}  // namespace sixdof::c3d
