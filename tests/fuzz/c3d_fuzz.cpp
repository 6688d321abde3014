// libFuzzer target: the C3D reader on any bytes (tests/fuzz/c3d.dict holds its words).
//
// Whatever the bytes, parse_c3d must return the captures or an error (never crash, hang, or read
// out of bounds), bytes is_c3d refuses must be an error, and every array of a result must have
// the length its capture's frames say.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "sixdof/c3d.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void check_capture(const sixdof::Capture& c) {
  const size_t n = c.frame_count();
  check(c.time.size() == n);
  for (const sixdof::Marker& m : c.markers) {
    check(m.x.size() == n && m.y.size() == n && m.z.size() == n && m.tracked.size() == n);
  }
  for (const sixdof::Body& b : c.bodies) {
    check(b.x.size() == n && b.rotation.size() == 9 * n && b.tracked.size() == n && b.residual.size() == n);
    for (const auto& a : b.angles) check(a.size() == n);
  }
  for (const sixdof::Channel& ch : c.channels) check(ch.values.size() == n);
  for (const sixdof::ForcePlate& p : c.force_plates) {
    for (int k = 0; k < 3; ++k) {
      check(p.force[k] >= 0 && static_cast<size_t>(p.force[k]) < c.channels.size());
      check(p.cop[k] >= 0 && static_cast<size_t>(p.cop[k]) < c.channels.size());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* bytes = reinterpret_cast<const char*>(data);
  sixdof::C3dOptions options;
  options.max_bytes = uint64_t{64} << 20;  // keep the fuzzer fast; the limit itself is tested
  options.max_warnings = 8;
  sixdof::C3dResult r = sixdof::parse_c3d(bytes, size, options);
  if (!sixdof::is_c3d(bytes, size)) check(static_cast<bool>(r.error));
  if (r.error) {
    check(!r.error.message.empty() && r.error.offset <= size);
    return 0;
  }
  for (sixdof::C3dPart& part : r.c3d.parts()) check_capture(*part.capture);
  // The analog samples are a whole number per frame; none where the points' frames were cut to
  // none (the file ends before them, while its ROTATION frames lie earlier).
  const size_t frames = r.c3d.points.frame_count();
  const size_t samples = r.c3d.analog.frame_count();
  check(r.c3d.analog.channels.empty() || (frames > 0 ? samples % frames == 0 : samples == 0));
  return 0;
}
