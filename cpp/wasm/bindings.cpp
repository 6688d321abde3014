// The one Embind file: sixdof::Reader bound for the JS API in web/lib/ (the only public surface).
//
// Bound: one class, _Reader. It owns a staging buffer in the wasm heap, allocated once; JS copies
// each chunk of the file into it (HEAPU8.set) and calls _feed(n).
//
// The arrays leave the heap block by block, so the heap stays a few MB however large the file:
// after a feed, _drain() moves the rows read so far out of the reader into this object's block
// (freeing the previous one) and _blockArrays() returns views of the block's arrays, which JS
// copies at once into its own growing arrays (web/lib/assemble.js). After _finish(), _take()
// returns the capture's skeleton: everything but the arrays, which are `undefined` (a marker's
// type is null where it has none), and the last rows become the block. So every value is copied
// out of the heap exactly once.
//
// The views: _blockArrays() allocates nothing in the wasm heap (typed_memory_view and setting an
// array element do not), and JS uses them before its next call into the module, so no view
// outlives a memory growth. Array order (the same in web/lib/assemble.js): frame, time; per
// body x, y, z, residual, angles 0-2, rotation, tracked; per marker x, y, z, tracked, type (where
// it has one); per channel values.
//
// No exception crosses into JavaScript: the reader reports failures as values (_error()). The one
// thing that can still escape is running out of memory (operator new with exceptions disabled);
// the JS side treats any throw from here as fatal and drops this module instance.

#include <emscripten/bind.h>
#include <emscripten/heap.h>
#include <emscripten/val.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sixdof/array.h"
#include "sixdof/capture.h"
#include "sixdof/errors.h"
#include "sixdof/reader.h"

namespace {

using emscripten::val;

// A view of an Array<T> in the heap: valid until the next call into the module.
template <typename T>
val view(const sixdof::Array<T>& a) {
  return val(emscripten::typed_memory_view(a.size(), a.data()));
}

val strings(const std::vector<std::string>& items) {
  val out = val::array();
  for (size_t i = 0; i < items.size(); ++i) out.set(i, items[i]);
  return out;
}

// uint64 counts and offsets: exact in a double up to 2^53, far past any file we accept.
double number(uint64_t n) { return static_cast<double>(n); }
double number(int64_t n) { return static_cast<double>(n); }

val to_js(const sixdof::Metadata& m) {
  val keys = val::array();
  for (size_t i = 0; i < m.keys.size(); ++i) {
    val kv = val::object();
    kv.set("key", m.keys[i].key);
    kv.set("values", strings(m.keys[i].values));
    kv.set("line", number(m.keys[i].line));
    keys.set(i, kv);
  }
  val time_stamp = val::object();
  time_stamp.set("dateTime", m.time_stamp.date_time);
  time_stamp.set("secondsSinceBoot", m.time_stamp.seconds_since_boot);

  val out = val::object();
  out.set("keys", keys);
  out.set("fileVersion", m.file_version);
  out.set("frames", number(m.frames));
  out.set("cameras", number(m.cameras));
  out.set("bodies", number(m.bodies));
  out.set("markers", number(m.markers));
  out.set("analog", number(m.analog));
  out.set("frequency", m.frequency);
  out.set("analogFrequency", m.analog_frequency);
  out.set("description", m.description);
  out.set("timeStamp", time_stamp);
  out.set("dataIncluded", m.data_included);
  out.set("bodyNames", strings(m.body_names));
  out.set("bodyFilters", strings(m.body_filters));
  out.set("markerNames", strings(m.marker_names));
  out.set("trajectoryTypes", strings(m.trajectory_types));
  out.set("translationOrigin", strings(m.translation_origin));
  out.set("rotationOrigin", strings(m.rotation_origin));
  return out;
}

val to_js(const sixdof::Body& b) {
  val names = val::array();
  val values = val::array();
  for (size_t i = 0; i < 3; ++i) {
    names.set(i, b.angle_names[i]);
    values.set(i, val::undefined());
  }
  val angles = val::object();
  angles.set("names", names);
  angles.set("values", values);

  val out = val::object();
  out.set("name", b.name);
  out.set("x", val::undefined());
  out.set("y", val::undefined());
  out.set("z", val::undefined());
  out.set("residual", val::undefined());
  out.set("angles", angles);
  out.set("rotation", val::undefined());
  out.set("tracked", val::undefined());
  return out;
}

val to_js(const sixdof::Marker& mk) {
  val out = val::object();
  out.set("name", mk.name);
  out.set("x", val::undefined());
  out.set("y", val::undefined());
  out.set("z", val::undefined());
  out.set("type", mk.has_type ? val::undefined() : val::null());
  out.set("tracked", val::undefined());
  return out;
}

// The capture without its arrays (see the top of this file).
val skeleton(const sixdof::Capture& c) {
  val events = val::array();
  for (size_t i = 0; i < c.events.size(); ++i) {
    val e = val::object();
    e.set("name", c.events[i].name);
    e.set("frame", number(c.events[i].frame));
    e.set("time", c.events[i].time);
    events.set(i, e);
  }
  val warnings = val::array();
  for (size_t i = 0; i < c.warnings.size(); ++i) {
    val w = val::object();
    w.set("code", std::string(sixdof::to_string(c.warnings[i].code)));
    w.set("line", number(c.warnings[i].line));
    w.set("message", c.warnings[i].message);
    warnings.set(i, w);
  }
  val bodies = val::array();
  for (size_t i = 0; i < c.bodies.size(); ++i) bodies.set(i, to_js(c.bodies[i]));
  val markers = val::array();
  for (size_t i = 0; i < c.markers.size(); ++i) markers.set(i, to_js(c.markers[i]));
  val channels = val::array();
  for (size_t i = 0; i < c.channels.size(); ++i) {
    val ch = val::object();
    ch.set("name", c.channels[i].name);
    ch.set("values", val::undefined());
    channels.set(i, ch);
  }

  val out = val::object();
  out.set("kind", std::string(sixdof::to_string(c.kind)));
  out.set("metadata", to_js(c.metadata));
  out.set("events", events);
  out.set("warnings", warnings);
  out.set("frame", val::undefined());
  out.set("time", val::undefined());
  out.set("bodies", bodies);
  out.set("markers", markers);
  out.set("channels", channels);
  out.set("typeNames", strings(c.type_names));
  return out;
}

// Views of every array of a capture (or block), in the order at the top of this file.
val array_views(const sixdof::Capture& c) {
  val out = val::array();
  unsigned n = 0;
  out.set(n++, view(c.frame));
  out.set(n++, view(c.time));
  for (const sixdof::Body& b : c.bodies) {
    out.set(n++, view(b.x));
    out.set(n++, view(b.y));
    out.set(n++, view(b.z));
    out.set(n++, view(b.residual));
    for (const auto& a : b.angles) out.set(n++, view(a));
    out.set(n++, view(b.rotation));
    out.set(n++, view(b.tracked));
  }
  for (const sixdof::Marker& m : c.markers) {
    out.set(n++, view(m.x));
    out.set(n++, view(m.y));
    out.set(n++, view(m.z));
    out.set(n++, view(m.tracked));
    if (m.has_type) out.set(n++, view(m.type));
  }
  for (const sixdof::Channel& ch : c.channels) out.set(n++, view(ch.values));
  return out;
}

// The reader plus its staging buffer. JS: ptr = r._buffer(); HEAPU8.set(chunk, ptr); r._feed(n).
// HEAPU8 must be re-read after every call: _feed, _drain and _take allocate and may grow the heap.
class JsReader {
 public:
  // size_hint: the input's size in bytes where it is known for certain (a Blob, a buffer), else 0.
  // It is not passed on: the reader would reserve the whole capture in the heap, and here the
  // rows leave it block by block. JS sizes its arrays from estimatedRows() instead.
  JsReader(size_t buffer_bytes, double size_hint)
      : reader_(std::make_unique<sixdof::Reader>()),
        buffer_(buffer_bytes),
        size_hint_(size_hint > 0 && size_hint < 9e15 ? size_hint : 0) {}

  uintptr_t buffer() const { return reinterpret_cast<uintptr_t>(buffer_.data()); }
  size_t buffer_size() const { return buffer_.size(); }

  bool feed(size_t n) {
    if (n > buffer_.size()) n = buffer_.size();
    return reader_->feed(buffer_.data(), n);
  }

  bool finish() { return reader_->finish(); }

  double bytes_read() const { return number(reader_->bytes_read()); }
  double rows_read() const { return number(reader_->rows_read()); }

  // The rows the whole input holds (0 when its size is unknown or no row was read yet).
  double estimated_rows() const {
    return size_hint_ > 0 ? reader_->estimated_rows(static_cast<uint64_t>(size_hint_)) : 0;
  }

  // Moves the rows read so far into the block (the previous block is freed); returns how many.
  double drain() {
    block_ = sixdof::Capture();
    block_ = reader_->take_rows();
    return number(static_cast<uint64_t>(block_.frame_count()));
  }

  val block_arrays() const { return array_views(block_); }

  val error() const {
    const sixdof::Error& e = reader_->error();
    if (!e) return val::null();
    val out = val::object();
    out.set("code", std::string(sixdof::to_string(e.code)));
    out.set("line", number(e.line));
    out.set("column", e.column);
    out.set("offset", number(e.offset));
    out.set("message", e.message);
    return out;
  }

  // After a successful finish(): the capture's skeleton; its arrays (the rows after the last
  // drain) become the block.
  val take() {
    block_ = sixdof::Capture();
    block_ = reader_->take();
    return skeleton(block_);
  }

 private:
  std::unique_ptr<sixdof::Reader> reader_;
  std::vector<char> buffer_;
  double size_hint_;
  sixdof::Capture block_;
};

// The size of the wasm memory in bytes, for diagnostics (the benchmark reports it).
double heap_bytes() { return static_cast<double>(emscripten_get_heap_size()); }

}  // namespace

EMSCRIPTEN_BINDINGS(sixdof) {
  emscripten::class_<JsReader>("_Reader")
      .constructor<size_t, double>()
      .function("_buffer", &JsReader::buffer)
      .function("_bufferSize", &JsReader::buffer_size)
      .function("_feed", &JsReader::feed)
      .function("_finish", &JsReader::finish)
      .function("_bytesRead", &JsReader::bytes_read)
      .function("_rowsRead", &JsReader::rows_read)
      .function("_error", &JsReader::error)
      .function("_estimatedRows", &JsReader::estimated_rows)
      .function("_drain", &JsReader::drain)
      .function("_blockArrays", &JsReader::block_arrays)
      .function("_take", &JsReader::take);
  emscripten::function("_heapBytes", &heap_bytes);
}
