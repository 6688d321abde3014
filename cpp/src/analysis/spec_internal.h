// The SPEC layer's shared pieces (spec.cpp, spec_filled.cpp): field splitting, the name
// resolver with its dry run (spec_uses), column helpers and the one-sentence failure.
// Not part of the public contract.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sixdof/analysis.h"

namespace sixdof::analysis::spec_detail {

// "a:b:c" -> {"a", "b", "c"}; join(f, i, j) is f[i..j) joined by ':'.
std::vector<std::string> split(std::string_view s);
std::string join(const std::vector<std::string>& f, size_t from, size_t to);
// 'a', 'b', ... (at most 10 shown of more than 12), or "none".
std::string quoted_list(const std::vector<const std::string*>& names);
void add_use(std::vector<ItemUse>* list, size_t index, uint8_t what);
// Columns "<spec> <names[i]>" from v, and the three angles of r in seq ("<spec> X", ...) with
// the gimbal-lock and degenerate-matrix warnings about `what`.
void add3(Derived* d, Vector3Series&& v, const char* names[3]);
void add_angles(Derived* d, const Rotations& r, const Sequence& seq, const std::string& what);
// "6", "0", "12.5" -> true; anything else (negative, not finite, trailing text) false.
bool parse_hz(const std::string& s, double* hz);
DeriveResult fail(std::string message);

// A point's item: a body's origin or a marker, by index.
struct Item {
  bool body = false;
  size_t index = 0;
};

constexpr uint8_t kUsePoint = kUseX | kUseY | kUseZ | kUseTracked;
constexpr uint8_t kUsePose = kUsePoint | kUseRotation;

// Resolves names; with `uses` set, a dry run: each *_spec records what it would read in *uses
// and returns success before computing anything.
struct Resolver {
  const Capture& c;
  std::string_view spec;
  size_t frames;
  SpecUses* uses;
  const double* time;  // the times to take differences on (grid_time), null in a dry run
  DeriveContext* context = nullptr;  // what SPECs before and after this one share; may be null

  const Body* body(const std::string& name) const {
    for (const Body& b : c.bodies) {
      if (b.name == name) return &b;
    }
    return nullptr;
  }
  bool point(const std::string& name, PointRef* out, Item* item = nullptr) const {
    if (const Body* b = body(name)) {
      *out = point_of(*b);
      if (item) *item = {true, static_cast<size_t>(b - c.bodies.data())};
      return true;
    }
    for (size_t i = 0; i < c.markers.size(); ++i) {
      if (c.markers[i].name == name) {
        *out = point_of(c.markers[i]);
        if (item) *item = {false, i};
        return true;
      }
    }
    return false;
  }
  void use(const Body* b, uint8_t what) const {
    if (uses) add_use(&uses->bodies, static_cast<size_t>(b - c.bodies.data()), what);
  }
  void use(const Item& item) const {
    if (uses) add_use(item.body ? &uses->bodies : &uses->markers, item.index, kUsePoint);
  }
  void use_time() const {
    if (uses) uses->time = true;
  }
  std::string bodies_list() const {
    std::vector<const std::string*> n;
    for (const Body& b : c.bodies) n.push_back(&b.name);
    return quoted_list(n);
  }
  std::string no_body(const std::string& name) const {
    return "The SPEC '" + std::string(spec) + "' names the body '" + name +
           "', which this file does not have; its 6D bodies are " + bodies_list() + ".";
  }
  std::string no_point(const std::string& name) const {
    std::vector<const std::string*> m;
    for (const Marker& x : c.markers) m.push_back(&x.name);
    return "The SPEC '" + std::string(spec) + "' names '" + name +
           "', which is neither a body nor a marker of this file; its bodies are " + bodies_list() +
           " and its markers " + quoted_list(m) + ".";
  }
  std::string bad_sequence(const std::string& seq) const {
    std::string all;
    for (const std::string& s : sequence_names()) all += (all.empty() ? "" : ", ") + s;
    return "The SPEC '" + std::string(spec) + "' asks for the rotation sequence '" + seq +
           "', which is not one of the 24: " + all +
           " (upper case: intrinsic, on moving axes; lower case: extrinsic).";
  }
};

// filled:ITEM[:linear|cubic][:MAXGAP_S] (spec_filled.cpp).
DeriveResult filled_spec(const Resolver& rs, const std::vector<std::string>& f, Derived d);

}  // namespace sixdof::analysis::spec_detail
