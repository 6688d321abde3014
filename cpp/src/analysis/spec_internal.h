// The SPEC layer's shared pieces (spec_kinds.cpp, spec_parse.cpp, spec.cpp, spec_filled.cpp):
// field splitting, the name resolver and its sentences, column helpers. Not part of the public
// contract.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sixdof/analysis.h"
#include "sixdof/spec.h"

namespace sixdof::analysis::spec_detail {

// "a:b:c" -> {"a", "b", "c"}; join(f, i, j) is f[i..j) joined by ':'.
std::vector<std::string> split(std::string_view s);
std::string join(const std::vector<std::string>& f, size_t from, size_t to);
// 'a', 'b', ... (at most 10 shown of more than 12), or "none".
std::string quoted_list(const std::vector<const std::string*>& names);
void add_use(std::vector<ItemUse>* list, size_t index, uint8_t what);
// "6", "0", "12.5" -> true; anything else (negative, not finite, trailing text) false.
bool parse_hz(const std::string& s, double* hz);
// "20-450", "1.5-3" -> true (both numbers, 0 or more, lo < hi); anything else false.
bool parse_range(const std::string& s, double* lo, double* hi);
SpecError error(std::string code, std::string message, std::vector<std::pair<std::string, std::string>> fields = {});

constexpr uint8_t kUsePoint = kUseX | kUseY | kUseZ | kUseTracked;
constexpr uint8_t kUsePose = kUsePoint | kUseRotation;

// The capture's names as a SPEC sees them, and the sentences that name them.
struct Names {
  const Capture& c;
  std::string_view spec;
  std::string this_file;  // "this file", or "this file (walk.tsv)"

  const Body* body(const std::string& name) const;
  // A body (its origin) or a marker of that name, bodies first.
  bool point(const std::string& name, SpecItem* out) const;
  SpecItem item(const Body* b, const char* role) const;
  std::string bodies_list() const;
  SpecError no_body(const std::string& name) const;
  SpecError no_point(const std::string& name) const;
  SpecError bad_sequence(const std::string& seq) const;
};

// Columns: three of one part ("<spec> <components[i]>"), the three angles of r in seq ("<spec>
// X", ...) with the gimbal-lock and degenerate-matrix warnings about `what`, or one column named
// as the SPEC. Each opens or extends its part in d->parts.
void add3(Derived* d, Vector3Series&& v, const char* components[3], const char* part, const char* unit);
void add_angles(Derived* d, const Rotations& r, const Sequence& seq, const std::string& what, const std::string& title,
                bool unwrap = false);
void add1(Derived* d, Array<double>&& v, const char* component, const char* part, const char* unit);

// A parsed SPEC's start of a result: spec, kind, items, subject.
Derived begin_result(const ParsedSpec& p);
DeriveResult failed(const SpecError& e);

// What compute functions need beside the parsed SPEC.
struct Run {
  const Capture& c;
  size_t frames;
  const double* time;  // the times to take differences on (grid_time)
  DeriveContext* context;
};

// filled:ITEM[:linear|cubic][:MAXGAP_S] (spec_filled.cpp): its fields after the kind, and its
// result.
SpecError parse_filled(const Names& n, const std::vector<std::string>& f, ParsedSpec* p);
DeriveResult filled_result(const Run& run, const ParsedSpec& p);

// grf:PLATE[:KG] and freemoment:PLATE (spec_plates.cpp): the plate after the kind, and the result.
SpecError parse_plate(const Names& n, const std::vector<std::string>& f, ParsedSpec* p);
DeriveResult plate_result(const Run& run, const ParsedSpec& p);
// emg:CHANNEL[...] (spec_emg.cpp): its fields after the kind, and its result.
SpecError parse_emg(const Names& n, const std::vector<std::string>& f, ParsedSpec* p);
DeriveResult emg_result(const Run& run, const ParsedSpec& p);

}  // namespace sixdof::analysis::spec_detail
