// Shared helpers for the reader tests: files, chunked parsing, the fixtures' expectations.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sixdof/reader.h"

// gtest prints a parameter with each test: for a fixture's expectations, its file name.
namespace nlohmann {
inline void PrintTo(const json& j, std::ostream* os) {
  *os << (j.is_object() && j.contains("file") ? j["file"].get<std::string>() : j.dump());
}
}  // namespace nlohmann

namespace sixdof::test {

inline std::string data_path(const std::string& rel) { return std::string(SIXDOF_DATA_DIR) + "/" + rel; }

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline ParseResult parse_string(const std::string& text) { return parse(text.data(), text.size()); }

inline ParseResult parse_file(const std::string& rel) { return parse_string(read_file(data_path(rel))); }

// The demo capture (public/demo/gimbal-aircraft_6D.tsv, made by scripts/make-demo.mjs), parsed.
inline Capture demo_capture() {
  ParseResult r = parse_string(read_file(std::string(SIXDOF_DATA_DIR) + "/../../public/demo/gimbal-aircraft_6D.tsv"));
  EXPECT_FALSE(r.error) << r.error.message;
  return std::move(r.capture);
}

// Parses in chunks of the given sizes, cycling through them.
inline ParseResult parse_chunked(const std::string& text, const std::vector<size_t>& sizes,
                                 ReaderOptions options = {}) {
  ParseResult result;
  Reader reader(options);
  size_t at = 0, k = 0;
  bool ok = true;
  while (at < text.size() && ok) {
    const size_t n = std::min(sizes[k++ % sizes.size()], text.size() - at);
    ok = reader.feed(text.data() + at, n);
    at += n;
  }
  if (ok) ok = reader.finish();
  if (ok) result.capture = reader.take();
  else result.error = reader.error();
  return result;
}

inline nlohmann::json expectations(const std::string& dir) {
  return nlohmann::json::parse(read_file(data_path(dir + "/expected.json")));
}

inline size_t count_tracked(const Array<uint8_t>& t) {
  size_t n = 0;
  for (uint8_t v : t) n += v;
  return n;
}

// Two arrays equal value for value, NaN equal to NaN, -0 distinct from 0.
template <typename T>
::testing::AssertionResult same_values(const Array<T>& a, const Array<T>& b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size();
  }
  for (size_t i = 0; i < a.size(); ++i) {
    const bool both_nan = std::isnan(static_cast<double>(a[i])) && std::isnan(static_cast<double>(b[i]));
    if (!both_nan && (a[i] != b[i] || std::signbit(static_cast<double>(a[i])) != std::signbit(static_cast<double>(b[i])))) {
      return ::testing::AssertionFailure() << "index " << i << ": " << a[i] << " vs " << b[i];
    }
  }
  return ::testing::AssertionSuccess();
}

// Every array of two captures equal.
inline ::testing::AssertionResult same_capture(const Capture& a, const Capture& b) {
  auto fail = [](const std::string& what, ::testing::AssertionResult r) {
    return ::testing::AssertionFailure() << what << ": " << r.message();
  };
  if (a.kind != b.kind) return ::testing::AssertionFailure() << "kinds differ";
  if (auto r = same_values(a.frame, b.frame); !r) return fail("frame", r);
  if (auto r = same_values(a.time, b.time); !r) return fail("time", r);
  if (a.bodies.size() != b.bodies.size() || a.markers.size() != b.markers.size() ||
      a.channels.size() != b.channels.size()) {
    return ::testing::AssertionFailure() << "item counts differ";
  }
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    const Body &x = a.bodies[i], &y = b.bodies[i];
    if (x.name != y.name || x.angle_names != y.angle_names) return ::testing::AssertionFailure() << "body names";
    for (auto [p, q, what] : {std::tuple{&x.x, &y.x, "x"}, {&x.y, &y.y, "y"}, {&x.z, &y.z, "z"},
                              {&x.residual, &y.residual, "residual"}, {&x.rotation, &y.rotation, "rotation"},
                              {&x.angles[0], &y.angles[0], "a0"}, {&x.angles[1], &y.angles[1], "a1"},
                              {&x.angles[2], &y.angles[2], "a2"}}) {
      if (auto r = same_values(*p, *q); !r) return fail(x.name + " " + what, r);
    }
    if (auto r = same_values(x.tracked, y.tracked); !r) return fail(x.name + " tracked", r);
  }
  for (size_t i = 0; i < a.markers.size(); ++i) {
    const Marker &x = a.markers[i], &y = b.markers[i];
    if (x.name != y.name) return ::testing::AssertionFailure() << "marker names";
    for (auto [p, q] : {std::pair{&x.x, &y.x}, {&x.y, &y.y}, {&x.z, &y.z}}) {
      if (auto r = same_values(*p, *q); !r) return fail(x.name, r);
    }
    if (auto r = same_values(x.type, y.type); !r) return fail(x.name + " type", r);
  }
  for (size_t i = 0; i < a.channels.size(); ++i) {
    if (a.channels[i].name != b.channels[i].name) return ::testing::AssertionFailure() << "channel names";
    if (auto r = same_values(a.channels[i].values, b.channels[i].values); !r) return fail(a.channels[i].name, r);
  }
  if (a.segments.size() != b.segments.size()) return ::testing::AssertionFailure() << "segment counts differ";
  for (size_t i = 0; i < a.segments.size(); ++i) {
    const Segment &x = a.segments[i], &y = b.segments[i];
    if (x.name != y.name) return ::testing::AssertionFailure() << "segment names";
    for (auto [p, q] : {std::pair{&x.x, &y.x}, {&x.y, &y.y}, {&x.z, &y.z}, {&x.quaternion, &y.quaternion}}) {
      if (auto r = same_values(*p, *q); !r) return fail(x.name, r);
    }
    if (auto r = same_values(x.tracked, y.tracked); !r) return fail(x.name + " tracked", r);
  }
  if (a.skeleton_name != b.skeleton_name) return ::testing::AssertionFailure() << "skeleton names differ";
  if (a.force_plates.size() != b.force_plates.size()) return ::testing::AssertionFailure() << "plate counts differ";
  if (a.warnings.size() != b.warnings.size()) return ::testing::AssertionFailure() << "warning counts differ";
  if (a.type_names != b.type_names) return ::testing::AssertionFailure() << "type names differ";
  return ::testing::AssertionSuccess();
}

}  // namespace sixdof::test
