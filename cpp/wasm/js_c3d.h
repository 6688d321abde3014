// sixdof::parse_c3d as the bindings expose it (bindings.cpp): JS copies the whole file into the
// object's buffer in the heap (HEAPU8.set(bytes, _buffer())), calls _parse(), then for each part
// (_suffixes(): "", "_6D", "_a", "_f_1", ...) _take(i), which gives that part's skeleton and makes
// its arrays the block that _blockArrays() / _blockPaths() give, as JsReader does (js_reader.h),
// so each part's values are copied out of the heap once (web/lib/assemble.js). The file's bytes
// are freed by _parse(); a taken part's arrays by the next _take().
#pragma once

#include <emscripten/val.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <string>
#include <vector>

#include "buffers.h"
#include "convert.h"
#include "sixdof/c3d.h"

namespace sixdof::wasm {

class JsC3d {
 public:
  explicit JsC3d(double bytes) { allocate(&bytes_, count_of(bytes, SIZE_MAX)); }

  uintptr_t buffer() const { return reinterpret_cast<uintptr_t>(bytes_.data()); }

  bool parse() {
    C3dResult r = parse_c3d(bytes_.data(), bytes_.size());
    bytes_ = Array<char>();
    error_ = r.error;
    c3d_ = std::move(r.c3d);
    parts_ = c3d_.parts();
    return !error_;
  }

  emscripten::val error() const { return wasm::error(error_); }

  emscripten::val suffixes() const {
    emscripten::val out = emscripten::val::array();
    for (const C3dPart& p : parts_) out.call<void>("push", p.suffix);
    return out;
  }

  // Part i's skeleton; its arrays become the block. The part taken before is freed.
  emscripten::val take(size_t i) {
    block_ = Capture();
    angles_.clear();
    if (i >= parts_.size()) return emscripten::val::null();
    block_ = std::move(*parts_[i].capture);
    angles_ = segment_angles(block_);
    return skeleton(block_);
  }

  emscripten::val block_arrays() const { return array_views(block_, angles_); }
  emscripten::val block_paths() const { return array_paths(block_, angles_); }

 private:
  Array<char> bytes_;
  Error error_;
  C3d c3d_;
  std::vector<C3dPart> parts_;
  Capture block_;
  SegmentAngles angles_;
};

// Whether the first bytes of a file (at ptr in the heap) are a C3D's (sixdof::starts_like_c3d).
inline bool starts_like_c3d(uintptr_t ptr, size_t n) {
  return sixdof::starts_like_c3d(reinterpret_cast<const char*>(ptr), n);
}

}  // namespace sixdof::wasm
