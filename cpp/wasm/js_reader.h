// sixdof::Reader with a staging buffer in the wasm heap, as the bindings expose it (bindings.cpp).
//
// JS copies each chunk into the buffer (HEAPU8.set(chunk, _buffer())) and calls _feed(n); HEAPU8
// must be read again after every call, since _feed, _drain and _take allocate and may grow the
// heap. The rows leave the heap block by block: _drain() moves the rows read so far into this
// object's block, whose arrays _blockArrays() gives as views for JS to copy at once
// (web/lib/assemble.js); after _finish(), _take() gives the capture's skeleton and its last rows
// become the block. So every value is copied out of the heap once, and the heap stays small. Each
// block's segment angles (convert.h segment_angles) are computed with it and cross with it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "convert.h"
#include "sixdof/reader.h"

namespace sixdof::wasm {

class JsReader {
 public:
  // size_hint: the input's size in bytes where it is known for certain (a Blob, a buffer), else
  // 0. It is not passed on: the reader would reserve the whole capture in the heap, and here the
  // rows leave it block by block. JS sizes its arrays from estimated_rows() instead.
  JsReader(size_t buffer_bytes, double size_hint)
      : reader_(std::make_unique<Reader>()),
        buffer_(buffer_bytes),
        size_hint_(size_hint > 0 && size_hint < 9e15 ? size_hint : 0) {}

  uintptr_t buffer() const { return reinterpret_cast<uintptr_t>(buffer_.data()); }
  size_t buffer_size() const { return buffer_.size(); }

  bool feed(size_t n) { return reader_->feed(buffer_.data(), n < buffer_.size() ? n : buffer_.size()); }
  bool finish() { return reader_->finish(); }
  double bytes_read() const { return static_cast<double>(reader_->bytes_read()); }
  double rows_read() const { return static_cast<double>(reader_->rows_read()); }
  emscripten::val error() const { return wasm::error(reader_->error()); }

  // The rows the whole input holds (0 when its size is unknown or no row was read yet).
  double estimated_rows() const {
    return size_hint_ > 0 ? reader_->estimated_rows(static_cast<uint64_t>(size_hint_)) : 0;
  }

  // Moves the rows read so far into the block (the previous block is freed); returns how many.
  double drain() {
    block_ = Capture();
    angles_.clear();
    block_ = reader_->take_rows();
    angles_ = segment_angles(block_);
    return static_cast<double>(block_.frame_count());
  }

  emscripten::val block_arrays() const { return array_views(block_, angles_); }

  // Where each of block_arrays() goes in the skeleton (convert.h).
  emscripten::val block_paths() const { return array_paths(block_, angles_); }

  // After a successful finish(): the capture's skeleton; the rows after the last drain become
  // the block.
  emscripten::val take() {
    block_ = Capture();
    angles_.clear();
    block_ = reader_->take();
    angles_ = segment_angles(block_);
    return skeleton(block_);
  }

 private:
  std::unique_ptr<Reader> reader_;
  std::vector<char> buffer_;
  double size_hint_;
  Capture block_;
  SegmentAngles angles_;  // block_'s segments' angles
};

}  // namespace sixdof::wasm
