// The SPEC strings ("angles:BODY:XYZ", "velocity:ITEM:6", ...): parsed against the capture's
// names and evaluated to named columns. No I/O: the CLI and the wasm build call derive().
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "analysis_internal.h"
#include "sixdof/analysis.h"
#include "spec_internal.h"

namespace sixdof::analysis {

namespace {
const char* const kKinds = "angles, relative, velocity, speed, acceleration, angvel, distance, angle3, filled";
}  // namespace

namespace spec_detail {

std::vector<std::string> split(std::string_view s) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t c = s.find(':', start);
    out.emplace_back(s.substr(start, c == std::string_view::npos ? std::string_view::npos : c - start));
    if (c == std::string_view::npos) return out;
    start = c + 1;
  }
}

std::string join(const std::vector<std::string>& f, size_t from, size_t to) {
  std::string s;
  for (size_t i = from; i < to; ++i) s += (i > from ? ":" : "") + f[i];
  return s;
}

std::string quoted_list(const std::vector<const std::string*>& names) {
  if (names.empty()) return "none";
  std::string s;
  const size_t shown = names.size() > 12 ? 10 : names.size();
  for (size_t i = 0; i < shown; ++i) s += (i ? ", '" : "'") + *names[i] + "'";
  if (shown < names.size()) s += ", ... (" + std::to_string(names.size()) + " in all)";
  return s;
}

void add_use(std::vector<ItemUse>* list, size_t index, uint8_t what) {
  for (ItemUse& u : *list) {
    if (u.index == index) {
      u.what = static_cast<uint8_t>(u.what | what);
      return;
    }
  }
  list->push_back({index, what});
}

void add3(Derived* d, Vector3Series&& v, const char* names[3]) {
  for (int i = 0; i < 3; ++i) d->columns.push_back({d->spec + " " + names[i], std::move(v.v[i])});
}

void add_angles(Derived* d, const Rotations& r, const Sequence& seq, const std::string& what) {
  EulerAngles e = euler_series(r, seq);
  const std::string n = seq.name();
  for (int i = 0; i < 3; ++i) {
    std::string comp(1, n[i]);
    if (i == 2 && n[2] == n[0]) comp += "2";
    d->columns.push_back({d->spec + " " + comp, std::move(e.angles[i])});
  }
  if (e.gimbal_frames) {
    d->warnings.push_back(what + ": " + std::to_string(e.gimbal_frames) + " frame" + (e.gimbal_frames == 1 ? "" : "s") +
                          " within 1 degree of gimbal lock in " + n + ", where the first and last angles are not well defined.");
  }
  if (r.degenerate) {
    d->warnings.push_back(what + ": " + std::to_string(r.degenerate) + " tracked frame" + (r.degenerate == 1 ? " has" : "s have") +
                          " a rotation matrix that is not a rotation (zero, not finite, or far from orthogonal): left undefined.");
  }
}

// "6", "0", "12.5" -> true; anything else false.
bool parse_hz(const std::string& s, double* hz) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v) || v < 0) return false;
  *hz = v;
  return true;
}

DeriveResult fail(std::string message) {
  DeriveResult r;
  r.error = std::move(message);
  return r;
}

}  // namespace spec_detail

namespace {

using namespace spec_detail;

DeriveResult angles_spec(const Resolver& rs, const std::vector<std::string>& f, Derived d) {
  const std::string whole = join(f, 1, f.size());
  const Body* body = rs.body(whole);
  std::string seq_name;
  if (!body && f.size() > 2) {
    body = rs.body(join(f, 1, f.size() - 1));
    if (!body) return fail(rs.no_body(whole));
    seq_name = f.back();
  }
  if (!body) return fail(rs.no_body(whole));
  Sequence seq;
  std::string how;
  if (seq_name.empty() && rs.uses) {
    how = " (convention)";  // the dry run reads no values
  } else if (seq_name.empty()) {
    const Convention conv = detect_convention(*body);
    seq_name = conv.sequence.empty() ? "XYZ" : conv.sequence;
    how = conv.sequence.empty() ? " (no convention found in the file)" : " (the file's own)";
  } else if (!parse_sequence(seq_name, &seq)) {
    return fail(rs.bad_sequence(seq_name));
  }
  rs.use(body, kUseRotation | kUseTracked | (how.empty() ? 0 : kUseAngles));
  if (rs.uses) return {};
  parse_sequence(seq_name, &seq);
  d.label = body->name + " angles, " + seq_name + how + ", deg";
  const Rotations r = project_rotations(body->rotation.data(), body->tracked.data(), body->tracked.size());
  add_angles(&d, r, seq, body->name);
  DeriveResult out;
  out.derived = std::move(d);
  return out;
}

DeriveResult relative_spec(const Resolver& rs, const std::vector<std::string>& f, Derived d) {
  const std::string usage = "The SPEC '" + d.spec + "' must be relative:A:B or relative:A:B:SEQ, with A and B bodies of this file (" +
                            rs.bodies_list() + ").";
  // Every split into A, B and an optional sequence; the first that names two bodies.
  for (int with_seq = 0; with_seq < 2; ++with_seq) {
    const size_t n = f.size() - static_cast<size_t>(with_seq);
    for (size_t cut = 2; cut < n; ++cut) {
      const Body* a = rs.body(join(f, 1, cut));
      const Body* b = rs.body(join(f, cut, n));
      if (!a || !b) continue;
      Sequence seq;
      const std::string seq_name = with_seq ? f.back() : "XYZ";
      if (!parse_sequence(seq_name, &seq)) return fail(rs.bad_sequence(seq_name));
      rs.use(a, kUsePose);
      rs.use(b, kUsePose);
      if (rs.uses) return {};
      RelativePose rel = relative_pose(*a, *b);
      const char* xyz[3] = {"x", "y", "z"};
      add3(&d, std::move(rel.position), xyz);
      add_angles(&d, rel.rotation, seq, b->name + " in " + a->name);
      d.label = b->name + " in " + a->name + ", " + seq_name + ": position mm, angles deg";
      DeriveResult out;
      out.derived = std::move(d);
      return out;
    }
  }
  if (f.size() == 3 || f.size() == 4) {
    for (size_t i = 1; i < 3 && i < f.size(); ++i) {
      if (!rs.body(f[i])) return fail(rs.no_body(f[i]));
    }
  }
  return fail(usage);
}

// Index 0, 1, 2 of a point SPEC's kind (velocity, speed, acceleration) in DeriveContext::expected;
// 1 << it is its KinematicsOutput bit.
int point_kind(const std::string& kind) {
  return kind == "velocity" ? 0 : kind == "speed" ? 1 : kind == "acceleration" ? 2 : -1;
}

// The outputs of `from` that `outputs` (KinematicsOutput bits) names, moved into a Kinematics of
// their own with `from`'s warnings and counts; `from` keeps the others.
Kinematics take(Kinematics* from, unsigned outputs) {
  Kinematics out;
  out.warnings = from->warnings;
  out.short_stretches = from->short_stretches;
  out.filter_ok = from->filter_ok;
  if (outputs & kVelocity) std::swap(out.velocity, from->velocity);
  if (outputs & kSpeed) std::swap(out.speed, from->speed);
  if (outputs & kAcceleration) std::swap(out.acceleration, from->acceleration);
  return out;
}

// Which of the outputs `outputs` names `k` holds.
unsigned held(const Kinematics& k, unsigned outputs) {
  return ((outputs & kVelocity) && !k.velocity.v[0].empty() ? kVelocity : 0u) | ((outputs & kSpeed) && !k.speed.empty() ? kSpeed : 0u) |
         ((outputs & kAcceleration) && !k.acceleration.v[0].empty() ? kAcceleration : 0u);
}

// The differences of kind `kind` of the point `key` (ITEM[:HZ]) with options `o`: those an
// earlier SPEC of the context left for it, else computed together with those the context's SPECs
// to come will ask for, which it keeps for them.
Kinematics point_kinematics(const Resolver& rs, const std::string& key, int kind, const PointRef& p,
                            KinematicsOptions o) {
  DeriveContext* cx = rs.context;
  if (!cx) return kinematics(p, rs.time, rs.frames, o);
  const unsigned own = 1u << kind;  // kVelocity, kSpeed, kAcceleration
  unsigned later = 0;               // the outputs SPECs to come ask for
  for (auto& [k, counts] : cx->expected) {
    if (k != key) continue;
    if (counts[kind]) --counts[kind];  // this one has come
    for (int i = 0; i < 3; ++i) later |= counts[i] ? 1u << i : 0u;
  }
  for (size_t i = 0; i < cx->kept.size(); ++i) {
    Kinematics& kept = cx->kept[i].second;
    if (cx->kept[i].first != key || !held(kept, own)) continue;
    Kinematics out = take(&kept, own);
    if (!held(kept, kAllKinematics)) cx->kept.erase(cx->kept.begin() + static_cast<std::ptrdiff_t>(i));
    return out;
  }
  o.outputs = own | later;
  Kinematics k = kinematics(p, rs.time, rs.frames, o);
  if (o.outputs != own) cx->kept.emplace_back(key, take(&k, o.outputs & ~own));
  return k;
}

DeriveResult point_spec(const Resolver& rs, const std::string& kind, const std::vector<std::string>& f, Derived d) {
  const double* time = rs.time;
  const std::string whole = join(f, 1, f.size());
  PointRef p;
  Item item;
  double hz = 0;
  std::string name = whole, hz_text;
  if (!rs.point(whole, &p, &item)) {
    if (f.size() < 3 || !rs.point(join(f, 1, f.size() - 1), &p, &item)) return fail(rs.no_point(whole));
    name = join(f, 1, f.size() - 1);
    hz_text = f.back();
    if (!parse_hz(hz_text, &hz)) {
      return fail("The SPEC '" + d.spec + "' gives '" + hz_text +
                  "' as the low-pass cutoff: it must be a number of Hz (0 for no filter).");
    }
  }
  KinematicsOptions o;
  o.cutoff = hz;
  o.outputs = kind == "velocity" ? kVelocity : kind == "speed" ? kSpeed : kAcceleration;
  // The file's FREQUENCY where it has one (Time is printed to 5 decimals); else from Time.
  const double nominal = rs.c.metadata.frequency;
  const bool rate_from_time = !(std::isfinite(nominal) && nominal > 0);
  rs.use(item);
  rs.use_time();
  if (rs.uses && rate_from_time) return {};
  o.fs = rate_from_time ? sampling_rate(time, rs.frames) : nominal;
  Biquad unused;
  if (hz > 0 && !butterworth_lowpass(hz, o.fs, &unused)) {
    char half[32];
    std::snprintf(half, sizeof half, "%g", o.fs / 2);
    return fail("The SPEC '" + d.spec + "' asks for a " + hz_text +
                " Hz low-pass, but the cutoff must be below half the sampling rate (" + half + " Hz).");
  }
  if (rs.uses) return {};
  Kinematics k = point_kinematics(rs, whole, point_kind(kind), p, o);
  const std::string filt = hz > 0 ? "low-pass " + hz_text + " Hz" : "unfiltered";
  const char* v[3] = {"vx", "vy", "vz"};
  const char* a[3] = {"ax", "ay", "az"};
  if (kind == "velocity") {
    add3(&d, std::move(k.velocity), v);
    d.label = name + " velocity, " + filt + ", mm/s";
  } else if (kind == "speed") {
    d.columns.push_back({d.spec, std::move(k.speed)});
    d.label = name + " speed, " + filt + ", mm/s";
  } else {
    add3(&d, std::move(k.acceleration), a);
    d.label = name + " acceleration, " + filt + ", mm/s\u00b2";  // as the plot axis writes it
  }
  for (std::string& w : k.warnings) d.warnings.push_back(name + ": " + w);
  DeriveResult out;
  out.derived = std::move(d);
  return out;
}

DeriveResult angvel_spec(const Resolver& rs, const std::vector<std::string>& f, Derived d) {
  const std::string whole = join(f, 1, f.size());
  const Body* body = rs.body(whole);
  bool local = false;
  if (!body && f.size() > 2 && (f.back() == "global" || f.back() == "local")) {
    body = rs.body(join(f, 1, f.size() - 1));
    local = f.back() == "local";
    if (!body) return fail(rs.no_body(join(f, 1, f.size() - 1)));
  }
  if (!body) {
    if (f.size() > 2 && rs.body(join(f, 1, f.size() - 1))) {
      return fail("The SPEC '" + d.spec + "' asks for the frame '" + f.back() + "': it must be 'global' or 'local'.");
    }
    return fail(rs.no_body(whole));
  }
  rs.use(body, kUseRotation | kUseTracked);
  rs.use_time();
  if (rs.uses) return {};
  Vector3Series w = angular_velocity(body->rotation.data(), body->tracked.data(), rs.time,
                                           body->tracked.size(), local);
  const char* xyz[3] = {"wx", "wy", "wz"};
  add3(&d, std::move(w), xyz);
  d.label = body->name + " angular velocity, " + (local ? "body" : "global") + " frame, deg/s";
  DeriveResult out;
  out.derived = std::move(d);
  return out;
}

// Splits f[1..] into `count` (2 or 3) point names: every split, the first that resolves.
bool split_points(const Resolver& rs, const std::vector<std::string>& f, size_t count, std::vector<PointRef>* pts,
                  std::vector<std::string>* names, std::vector<Item>* items) {
  const size_t n = f.size();
  pts->assign(count, PointRef{});
  names->assign(count, "");
  items->assign(count, Item{});
  auto try_cuts = [&](const std::vector<size_t>& cuts) {
    for (size_t i = 0; i < count; ++i) {
      (*names)[i] = join(f, cuts[i], cuts[i + 1]);
      if (!rs.point((*names)[i], &(*pts)[i], &(*items)[i])) return false;
    }
    return true;
  };
  for (size_t c1 = 2; c1 < n; ++c1) {
    if (count == 2) {
      if (try_cuts({1, c1, n})) return true;
      continue;
    }
    for (size_t c2 = c1 + 1; c2 < n; ++c2) {
      if (try_cuts({1, c1, c2, n})) return true;
    }
  }
  return false;
}

DeriveResult geometry_spec(const Resolver& rs, const std::string& kind, const std::vector<std::string>& f, Derived d) {
  const size_t count = kind == "distance" ? 2 : 3;
  std::vector<PointRef> p;
  std::vector<std::string> names;
  std::vector<Item> items;
  if (f.size() < count + 1 || !split_points(rs, f, count, &p, &names, &items)) {
    if (f.size() == count + 1) {
      PointRef tmp;
      for (size_t i = 1; i <= count; ++i) {
        if (!rs.point(f[i], &tmp)) return fail(rs.no_point(f[i]));
      }
    }
    return fail("The SPEC '" + d.spec + "' must be " + (count == 2 ? "distance:P:Q" : "angle3:P:Q:R") +
                ", with each name a body or a marker of this file.");
  }
  for (const Item& item : items) rs.use(item);
  if (rs.uses) return {};
  const size_t frames = rs.frames;
  if (count == 2) {
    d.columns.push_back({d.spec, distance(p[0], p[1], frames)});
    d.label = "distance " + names[0] + " to " + names[1] + ", mm";
  } else {
    d.columns.push_back({d.spec, angle3(p[0], p[1], p[2], frames)});
    d.label = "angle " + names[0] + "-" + names[1] + "-" + names[2] + " at " + names[1] + ", deg";
  }
  DeriveResult out;
  out.derived = std::move(d);
  return out;
}

// The SPEC's kind and names, then (dry run) what it reads or (uses null) its columns, with
// differences taken on `time` (null in a dry run).
DeriveResult evaluate(const Capture& capture, std::string_view spec, size_t frames, SpecUses* uses,
                      const double* time = nullptr, DeriveContext* context = nullptr) {
  const std::vector<std::string> f = split(spec);
  const std::string& kind = f[0];
  Derived d;
  d.spec = std::string(spec);
  const Resolver rs{capture, spec, frames, uses, time, context};
  const bool known = kind == "angles" || kind == "relative" || kind == "velocity" || kind == "speed" ||
                     kind == "acceleration" || kind == "angvel" || kind == "distance" || kind == "angle3" ||
                     kind == "filled";
  if (!known) {
    return fail("The SPEC '" + std::string(spec) + "' starts with '" + kind + "', which is not one of " + kKinds + ".");
  }
  if (f.size() < 2 || f[1].empty()) {
    return fail("The SPEC '" + std::string(spec) + "' names nothing after '" + kind + ":'.");
  }
  if (kind == "angles") return angles_spec(rs, f, std::move(d));
  if (kind == "relative") return relative_spec(rs, f, std::move(d));
  if (kind == "angvel") return angvel_spec(rs, f, std::move(d));
  if (kind == "distance" || kind == "angle3") return geometry_spec(rs, kind, f, std::move(d));
  if (kind == "filled") return filled_spec(rs, f, std::move(d));
  return point_spec(rs, kind, f, std::move(d));
}

// "" when every array the SPEC reads holds one element per frame (nine for rotations).
std::string check_sizes(const Capture& c, const SpecUses& uses, size_t frames) {
  for (const ItemUse& u : uses.bodies) {
    const Body& b = c.bodies[u.index];
    const bool ok = (!(u.what & kUseX) || b.x.size() == frames) && (!(u.what & kUseY) || b.y.size() == frames) &&
                    (!(u.what & kUseZ) || b.z.size() == frames) &&
                    (!(u.what & kUseTracked) || b.tracked.size() == frames) &&
                    (!(u.what & kUseRotation) || b.rotation.size() == 9 * frames) &&
                    (!(u.what & kUseAngles) ||
                     (b.angles[0].size() == frames && b.angles[1].size() == frames && b.angles[2].size() == frames));
    if (!ok) return "The capture's body '" + b.name + "' does not hold one pose per frame.";
  }
  for (const ItemUse& u : uses.markers) {
    const Marker& m = c.markers[u.index];
    if (m.x.size() != frames || m.y.size() != frames || m.z.size() != frames || m.tracked.size() != frames) {
      return "The capture's marker '" + m.name + "' does not hold one position per frame.";
    }
  }
  if (uses.time && c.time.size() != frames) return "The capture's time base does not have one time per frame.";
  return "";
}

}  // namespace

std::string spec_uses(const Capture& capture, std::string_view spec, SpecUses* out) {
  *out = SpecUses{};
  return evaluate(capture, spec, 0, out).error;
}

void merge_uses(SpecUses* into, const SpecUses& more) {
  for (const ItemUse& b : more.bodies) add_use(&into->bodies, b.index, b.what);
  for (const ItemUse& m : more.markers) add_use(&into->markers, m.index, m.what);
  into->time = into->time || more.time;
}

DeriveResult derive(const Capture& capture, std::string_view spec) { return derive(capture, spec, capture.frame_count()); }

DeriveResult derive(const Capture& capture, std::string_view spec, size_t frames) {
  return derive(capture, spec, frames, nullptr);
}

DeriveResult derive(const Capture& capture, std::string_view spec, size_t frames, DeriveContext* context) {
  SpecUses uses;
  const DeriveResult dry = evaluate(capture, spec, frames, &uses);
  if (!dry) return dry;
  std::string sizes = check_sizes(capture, uses, frames);
  if (!sizes.empty()) return fail(std::move(sizes));
  if (!uses.time) return evaluate(capture, spec, frames, nullptr, capture.time.data(), context);
  DeriveContext own;  // without a context, one for this SPEC
  DeriveContext& cx = context ? *context : own;
  if (!cx.grid_found) {  // the Time column unrounded, where it is a rounded grid
    cx.on_grid = grid_time(capture.time.data(), frames, capture.metadata.frequency, &cx.grid);
    cx.grid_found = true;
  }
  return evaluate(capture, spec, frames, nullptr, cx.on_grid ? cx.grid.data() : capture.time.data(), context);
}

void DeriveContext::expect(std::string_view spec) {
  const std::vector<std::string> f = split(spec);
  const int kind = point_kind(f[0]);
  if (kind < 0 || f.size() < 2) return;
  const std::string key = join(f, 1, f.size());
  for (auto& [k, counts] : expected) {
    if (k == key) {
      ++counts[kind];
      return;
    }
  }
  std::array<unsigned, 3> counts{0, 0, 0};
  counts[kind] = 1;
  expected.emplace_back(key, counts);
}

}  // namespace sixdof::analysis
