// Analysis of a capture: rotations, Euler/Cardan angles in the 24 sequences, the file's own
// convention, relative pose, velocities, angular velocity, marker geometry, statistics, gap
// filling. The SPEC strings ("angles:BODY:XYZ") that the CLI and the wasm build evaluate are
// sixdof/spec.h.
//
// Portable C++17 with Eigen, no I/O, no exceptions for bad input. Every function reads the
// capture's own arrays (no copy of the capture) and writes new arrays with one element per frame
// (nine per frame for rotations), NaN where the value is undefined: an untracked frame, a
// degenerate rotation matrix, a missing neighbour. Safe for any values: NaN, inf, zero or
// non-orthogonal matrices and one-frame stretches give NaN or a flag, never a crash or a NaN
// where a value is defined (tests/fuzz/analysis_fuzz.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sixdof/array.h"
#include "sixdof/capture.h"

namespace sixdof::analysis {

// ---- Rotations --------------------------------------------------------------------------------

// Rot[] as the reader returns it: nine doubles per frame, column-major (capture.h).
// The nearest rotation (Frobenius norm, i.e. the orthogonal polar factor) of a 3x3 matrix M.
// A matrix is degenerate, and not used, when an entry is not finite, det(M) <= 0, or the
// distance ||M - R||_F exceeds `max_deviation`.
struct Projection {
  std::array<double, 9> r;  // column-major; NaN when !valid
  double deviation;         // ||M - R||_F; NaN when an entry is not finite or det(M) <= 0
  bool valid;
};
constexpr double kMaxDeviation = 0.05;
Projection project_rotation(const double* m9, double max_deviation = kMaxDeviation);

struct Rotations {
  Array<double> matrix;      // 9 per frame, column-major, the projected rotation; NaN where !valid
  Array<double> deviation;   // per frame; NaN where untracked or not finite
  Array<uint8_t> valid;      // 1 where tracked and not degenerate
  size_t degenerate = 0;     // tracked frames whose matrix was degenerate
};
// `tracked` may be null (every frame tracked).
Rotations project_rotations(const double* rot, const uint8_t* tracked, size_t frames,
                            double max_deviation = kMaxDeviation);

// Unit quaternions (w, x, y, z per frame) of valid rotations, each on the hemisphere of the
// previous valid one (q_k . q_k-1 >= 0; the first of the capture has w >= 0). NaN where !valid.
Array<double> quaternions(const Rotations& rotations);
// Rotation vectors (axis * angle, radians, angle in [0, pi]) per frame; NaN where !valid.
Array<double> rotation_vectors(const Rotations& rotations);

// A skeleton segment as a body (its name, position, tracked, and the rotation of its quaternion,
// column-major as Rot[]; angles all NaN, so no convention of its own; no residual): every SPEC that takes a body takes it then. A
// frame whose quaternion is zero or not finite is untracked.
Body segment_as_body(const Segment& segment);
// Appends every segment of `capture` to its bodies, as segment_as_body makes them.
void append_segment_bodies(Capture* capture);

// ---- Euler / Cardan angles --------------------------------------------------------------------

// A sequence as SciPy's Rotation.as_euler names it: "XYZ" intrinsic (R = Rx(a) Ry(b) Rz(c)),
// "xyz" extrinsic (R = Rz(c) Ry(b) Rx(a)); angles in sequence order. Two adjacent axes differ.
struct Sequence {
  std::array<int, 3> axes;  // 0 = x, 1 = y, 2 = z
  bool intrinsic;
  std::string name() const;
};
// The 24 names in a fixed order: the 12 intrinsic, then the 12 extrinsic; "XYZ" first.
const std::vector<std::string>& sequence_names();
// false (and *out unchanged) for anything but the 24 names.
bool parse_sequence(std::string_view name, Sequence* out);

// Angles (degrees) of one rotation (column-major). Ranges as SciPy's: first and third in
// [-180, 180]; the middle in [-90, 90] (Cardan) or [0, 180] (proper Euler). At the singularity
// itself (middle angle within 1e-7 rad of it) the last angle is 0, as SciPy sets it. Never NaN
// for a finite rotation. `singular_distance` gets the middle angle's distance to its
// singularity, in degrees.
std::array<double, 3> euler_angles(const double* r9, const Sequence& seq, double* singular_distance = nullptr);

struct EulerOptions {
  double gimbal_tolerance = 1.0;  // degrees: flag a frame whose middle angle is this near lock
  bool unwrap = false;            // remove ±360 jumps; restarts after each undefined frame
};
struct EulerAngles {
  std::array<Array<double>, 3> angles;  // degrees, sequence order; NaN where the rotation is not valid
  Array<uint8_t> gimbal_lock;           // 1 where the middle angle is within the tolerance
  size_t gimbal_frames = 0;
};
EulerAngles euler_series(const Rotations& rotations, const Sequence& seq, const EulerOptions& options = {});
// A skeleton segment's angles in `seq` (degrees, sequence order; NaN where the segment is
// untracked): what `angles:SEGMENT:SEQ` gives, to rounding (the quaternion's rotation through
// euler_angles, without the SVD projection). The viewer's segment angle plots are these, in XYZ
// (cpp/wasm/convert.h).
std::array<Array<double>, 3> segment_angles(const Segment& segment, const Sequence& seq);

// ---- The file's own convention ----------------------------------------------------------------

struct Convention {
  std::string sequence;  // the sequence found, "" for none
  double max_error = 0;  // degrees, the largest difference on the frames compared
  size_t frames = 0;     // frames compared (valid, finite file angles, not within 1 deg of lock)
  std::vector<std::string> also;  // other sequences that reproduce the same frames as well
};
constexpr double kConventionTolerance = 0.01;  // degrees
// The sequence of the 24 whose angles, in sequence order, reproduce the body's angle columns
// (in file order) from Rot[] on every compared frame to within `tolerance` (differences taken
// modulo 360), on the frames where its middle angle is at least 1 deg from gimbal lock. Of
// several: the most frames compared, then the smallest max_error, then sequence_names() order.
// None when no sequence holds on a frame (never tracked, no finite angles).
Convention detect_convention(const Body& body, double tolerance = kConventionTolerance);

// ---- Relative pose, points, kinematics --------------------------------------------------------

// A point through time: three coordinate arrays (mm) and the tracked flags (may be null).
struct PointRef {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const uint8_t* tracked = nullptr;
};
PointRef point_of(const Body& body);
PointRef point_of(const Marker& marker);

struct Vector3Series {
  std::array<Array<double>, 3> v;  // NaN where undefined
};

// B in A's frame: R = R_A^T R_B, p = R_A^T (p_B - p_A). Undefined where either is untracked or
// either rotation is degenerate.
struct RelativePose {
  Vector3Series position;  // mm
  Rotations rotation;
};
RelativePose relative_pose(const Body& a, const Body& b, double max_deviation = kMaxDeviation);

// Butterworth low-pass, 2nd order, as scipy.signal.butter(2, cutoff, fs=fs, output='sos').
struct Biquad {
  double b0, b1, b2, a1, a2;  // a0 = 1
};
// false when not 0 < cutoff < fs / 2 or either is not finite.
bool butterworth_lowpass(double cutoff, double fs, Biquad* out);
// The zero-lag filter of scipy.signal.sosfiltfilt(sos, x, padlen=min(pad, n - 1)) (padtype
// 'odd', the steady state of a step scaled by the first sample as initial state): x[0..n)
// filtered in place. Needs n > kFiltfiltPad (scipy's default padlen for one section, and the
// shortest stretch filtered): returns false and leaves x unchanged else.
constexpr size_t kFiltfiltPad = 9;
bool filtfilt(const Biquad& f, double* x, size_t n, size_t pad = kFiltfiltPad);
// The padding kinematics() filters with: two periods of the cutoff (2 fs / cutoff samples), at
// least kFiltfiltPad. The initial state is a constant's, so a moving point starts the filter off
// its course; the error dies away with the time constant of the 2nd-order Butterworth (0.225 /
// cutoff s, 0.225 fs / cutoff samples). scipy's 9 samples are one time constant at 8 Hz and 300
// Hz and leave 37% of it at each end of a stretch: a velocity 40% off where tracking stops. Two
// periods are 8.9 time constants: under 2e-4 of it left.
size_t filter_pad(double cutoff, double fs);

// 1 / the median step of `time` over consecutive increasing finite times; 0 when there is none.
double sampling_rate(const double* time, size_t frames);

// The times derive() takes differences on (velocity, acceleration, angular velocity, the length
// of gaps to fill). QTM prints Time to 5 decimals, so at 120 or 300 Hz each step is off by up to
// 0.3% (1/300 s printed 0.00333 or 0.00334), which puts into an acceleration a pattern repeating
// every three frames of about v * 0.003 / h (120 mm/s^2 at 130 mm/s and 300 Hz). Where every
// finite time lies within 1% of a period of t0 + j / fs (t0 the first finite time, j whole:
// dropped frames skip some j), `out` gets those times and the result is true; else (another
// clock, a rate that does not fit, fs not positive) false. Also false where the column already
// is that grid to 1e-9 of a period (computed, not printed: nothing to copy). `out` is left alone
// when false.
bool grid_time(const double* time, size_t frames, double fs, std::vector<double>* out);

// Which of Kinematics's velocity, speed and acceleration kinematics() writes (a bit mask).
enum KinematicsOutput : unsigned { kVelocity = 1, kSpeed = 2, kAcceleration = 4, kAllKinematics = 7 };
struct KinematicsOptions {
  double cutoff = 0;  // Hz; 0 = unfiltered
  double fs = 0;      // sampling rate for the filter; 0 = from the median step of `time`
  unsigned outputs = kAllKinematics;  // the arrays not asked for are left empty
};
// Per tracked stretch (consecutive frames tracked, with finite values and strictly increasing
// finite time): optionally low-pass filtered (a stretch of at most kFiltfiltPad frames is left
// unfiltered and counted in `short_stretches`), then central differences on the real time base,
// with h1 = t_k - t_k-1, h2 = t_k+1 - t_k, d1 = (p_k - p_k-1) / h1, d2 = (p_k+1 - p_k) / h2:
//   v_k = (h2 d1 + h1 d2) / (h1 + h2)     (= (p_k+1 - p_k-1) / 2h when h1 = h2 = h)
//   a_k = 2 (d2 - d1) / (h1 + h2)
// the derivatives of the parabola through the three samples, so exact for quadratics even where
// frames were dropped. Undefined (NaN) at the first and last frame of each stretch.
// The filter's padding: odd extension by filter_pad(cutoff, fs) samples at each end (at most n - 1).
struct Kinematics {
  Vector3Series velocity;      // mm/s
  Vector3Series acceleration;  // mm/s^2
  Array<double> speed;         // mm/s
  std::array<Array<double>, 3> position;  // the filtered x, y, z (mm); empty when unfiltered
  size_t short_stretches = 0;  // stretches too short to filter, left unfiltered
  bool filter_ok = true;       // false when the cutoff was not valid for fs (nothing filtered)
  std::vector<std::string> warnings;
};
// `want_acceleration` false skips that array (left empty), as does options.outputs without it.
Kinematics kinematics(const PointRef& p, const double* time, size_t frames, const KinematicsOptions& options = {},
                      bool want_acceleration = true);
// The same into `out`, reusing the memory of its arrays where they are large enough: the first
// write to fresh pages costs far more than the arithmetic (bench: `sixdof derive --bench`).
void kinematics(const PointRef& p, const double* time, size_t frames, const KinematicsOptions& options,
                bool want_acceleration, Kinematics* out);

// Angular velocity (deg/s) from the rotations between neighbouring frames:
// global: log(R_k+1 R_k-1^T) / (t_k+1 - t_k-1); body (local): log(R_k-1^T R_k+1) / (...).
// Undefined where either neighbour is not valid or the time step is not positive.
// Rotations are projected on the fly from `rot` (column-major): no array of 9 per frame.
Vector3Series angular_velocity(const double* rot, const uint8_t* tracked, const double* time, size_t frames,
                               bool local, double max_deviation = kMaxDeviation);
// The same into `out`, reusing its arrays' memory.
void angular_velocity(const double* rot, const uint8_t* tracked, const double* time, size_t frames, bool local,
                      double max_deviation, Vector3Series* out);

// Low-pass filters series computed without a filter (angular velocity) as kinematics() filters
// positions: in place, zero-phase (filtfilt padded by filter_pad(cutoff, fs)), each stretch of
// consecutive frames where all `count` series are finite on its own. A stretch of at most
// kFiltfiltPad frames is left as it is and counted. ok is false (nothing filtered) where the
// cutoff is not between 0 and fs / 2.
struct StretchFilter {
  bool ok = false;
  size_t short_stretches = 0;
  size_t longest = 0;  // frames in the longest stretch filtered
};
StretchFilter lowpass_stretches(double* const* series, size_t count, size_t frames, double cutoff, double fs);

// |P - Q| (mm) and the angle P-Q-R at Q (degrees, [0, 180]); NaN where a point is untracked or
// (angle) P or R coincides with Q.
Array<double> distance(const PointRef& p, const PointRef& q, size_t frames);
Array<double> angle3(const PointRef& p, const PointRef& q, const PointRef& r, size_t frames);

// ---- Statistics and gap filling ---------------------------------------------------------------

// Over frames [begin, end) of a series (NaN = missing). SD is the sample SD (n - 1; 0 for n = 1).
// With no defined value: count 0, every number NaN, tracked_share 0.
struct Stats {
  size_t count = 0;
  double min, max, range, mean, sd, rms;
  double time_of_min, time_of_max;  // seconds; the first frame where reached
  double tracked_share;             // count / (end - begin)
  size_t longest_gap;               // frames, the longest run of missing values
  double longest_gap_seconds;       // from the last defined time before it to the first after (or the range's edge)
};
Stats statistics(const double* values, const double* time, size_t begin, size_t end);

enum class FillMethod : uint8_t { kLinear, kCubic };
// Fills gaps of at most `max_gap` missing frames that have a defined frame on both sides, on
// the real time base. Linear: between the two edge samples. Cubic: the cubic through two samples
// on each side (linear where one side has only one). `filled[k]` is 1 for each filled frame.
struct FilledPoint {
  Vector3Series p;
  Array<uint8_t> filled;
  size_t gaps_filled = 0;
};
FilledPoint fill_point(const PointRef& p, const double* time, size_t frames, size_t max_gap, FillMethod method);
// SLERP between the edge rotations (valid ones), on the real time base; `filled` as above.
struct FilledRotations {
  Rotations rotation;  // valid = measured or filled
  Array<uint8_t> filled;
  size_t gaps_filled = 0;
};
FilledRotations fill_rotations(const Rotations& r, const double* time, size_t frames, size_t max_gap);

}  // namespace sixdof::analysis
