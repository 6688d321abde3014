// derive(): a parsed SPEC (spec_parse.cpp) evaluated to columns that say what they are (kind,
// items, parts with units, sequence). No I/O: the CLI and the wasm build call it.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis_internal.h"
#include "sixdof/marker_segments.h"
#include "sixdof/spec.h"
#include "spec_internal.h"

namespace sixdof::analysis {

namespace spec_detail {

namespace {

// The part `name` of d, opened at the next column where it is not the last part.
void extend_part(Derived* d, const std::string& name, const std::string& title, const std::string& unit, size_t count) {
  if (d->parts.empty() || d->parts.back().name != name) d->parts.push_back({name, title, unit, d->columns.size(), 0});
  d->parts.back().count += count;
}

}  // namespace

void add3(Derived* d, Vector3Series&& v, const char* components[3], const char* part, const char* unit) {
  extend_part(d, part, "", unit, 3);
  for (int i = 0; i < 3; ++i) d->columns.push_back({d->spec + " " + components[i], std::move(v.v[i]), components[i], part, unit});
}

void add1(Derived* d, Array<double>&& v, const char* component, const char* part, const char* unit) {
  extend_part(d, part, "", unit, 1);
  d->columns.push_back({d->spec, std::move(v), component, part, unit});
}

void add_angles(Derived* d, const Rotations& r, const Sequence& seq, const std::string& what, const std::string& title,
                bool unwrap) {
  EulerOptions options;
  options.unwrap = unwrap;
  EulerAngles e = euler_series(r, seq, options);
  const std::string n = seq.name();
  extend_part(d, "angles", title, "deg", 3);
  for (int i = 0; i < 3; ++i) {
    std::string comp(1, n[i]);
    if (i == 2 && n[2] == n[0]) comp += "2";
    d->columns.push_back({d->spec + " " + comp, std::move(e.angles[i]), comp, "angles", "deg"});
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

Derived begin_result(const ParsedSpec& p) {
  Derived d;
  d.spec = p.spec;
  d.kind = p.kind->name;
  d.items = p.items;
  d.subject = p.kind->subject;
  return d;
}

DeriveResult failed(const SpecError& e) {
  DeriveResult r;
  r.error = e.message;
  r.code = e.code;
  r.fields = e.fields;
  return r;
}

}  // namespace spec_detail

namespace {

using namespace spec_detail;

DeriveResult done(Derived&& d, std::string heading, std::string name, std::string units) {
  d.heading = std::move(heading);
  d.name = std::move(name);
  if (d.of.empty()) d.of = d.name;
  d.label = d.heading + units;
  DeriveResult out;
  out.derived = std::move(d);
  return out;
}

// The sequence a body's angles are given in: the SPEC's, else the file's own, else XYZ.
void angles_sequence(const Body& body, const ParsedSpec& p, Derived* d) {
  if (!p.sequence.empty()) {
    d->sequence = p.sequence;
    d->sequence_source = "given";
    return;
  }
  const Convention conv = detect_convention(body);
  d->sequence = conv.sequence.empty() ? "XYZ" : conv.sequence;
  d->sequence_source = conv.sequence.empty() ? "none found" : "file";
}

// "ZYX (the file's own)", "XYZ (no convention found in the file)", "XYZ".
std::string sequence_text(const Derived& d) {
  if (d.sequence_source == "file") return d.sequence + " (the file's own)";
  if (d.sequence_source == "none found") return d.sequence + " (no convention found in the file)";
  return d.sequence;
}

DeriveResult angles_result(const Run& run, const ParsedSpec& p) {
  const Body& body = run.c.bodies[p.items[0].index];
  Derived d = begin_result(p);
  angles_sequence(body, p, &d);
  Sequence seq;
  parse_sequence(d.sequence, &seq);
  const Rotations r = project_rotations(body.rotation.data(), body.tracked.data(), body.tracked.size());
  add_angles(&d, r, seq, body.name, "", p.unwrap);
  return done(std::move(d), body.name + " angles, " + sequence_text(d) + (p.unwrap ? ", unwrapped" : ""), body.name + " angles",
              ", deg");
}

DeriveResult relative_result(const Run& run, const ParsedSpec& p) {
  const Body& a = run.c.bodies[p.items[0].index];
  const Body& b = run.c.bodies[p.items[1].index];
  Derived d = begin_result(p);
  d.sequence = p.sequence.empty() ? "XYZ" : p.sequence;
  d.sequence_source = p.sequence.empty() ? "default" : "given";
  Sequence seq;
  parse_sequence(d.sequence, &seq);
  RelativePose rel = relative_pose(a, b);
  const char* xyz[3] = {"x", "y", "z"};
  add3(&d, std::move(rel.position), xyz, "position", "mm");
  d.parts.back().title = "Position";
  add_angles(&d, rel.rotation, seq, b.name + " in " + a.name, p.unwrap ? "Angles, unwrapped" : "Angles", p.unwrap);
  const std::string name = b.name + " in " + a.name;
  return done(std::move(d), name + ", " + d.sequence + (p.unwrap ? ", unwrapped" : ""), name, ": position mm, angles deg");
}

SpecError filter_rate(const Run& run, const ParsedSpec& p, double* fs);

// joint:PROXIMAL:DISTAL[:SEQ][:unwrap][:HZ]: the distal body's rotation in the proximal one's, as
// relative's angles, low-passed at HZ where given; in the ISB's ZXY (the default) for a joint the names say (joint_meaning: "Right knee")
// with the clinical signs and names (flexion, adduction, rotation: internal positive); in another
// sequence, or between segments whose names say no joint, as it comes.
DeriveResult joint_result(const Run& run, const ParsedSpec& p) {
  const Body& a = run.c.bodies[p.items[0].index];
  const Body& b = run.c.bodies[p.items[1].index];
  Derived d = begin_result(p);
  d.sequence = p.sequence.empty() ? "ZXY" : p.sequence;
  d.sequence_source = p.sequence.empty() ? "default" : "given";
  const JointMeaning m = joint_meaning(a.name, b.name);
  const std::string name = joint_name(m, a.name, b.name);
  Sequence seq;
  parse_sequence(d.sequence, &seq);
  double fs = 0;
  if (SpecError e = filter_rate(run, p, &fs)) return failed(e);
  RelativePose rel = relative_pose(a, b);
  // A low-pass runs on the angles unwrapped (a jump of 360 degrees is no motion), wrapped after.
  const bool filter = p.cutoff > 0;
  add_angles(&d, rel.rotation, seq, name, p.unwrap ? "Joint angles, unwrapped" : "Joint angles", p.unwrap || filter);
  if (filter) {
    double* series[3];
    for (int k = 0; k < 3; ++k) series[k] = d.columns[d.columns.size() - 3 + static_cast<size_t>(k)].values.data();
    const StretchFilter f = lowpass_stretches(series, 3, run.frames, p.cutoff, fs);
    if (f.short_stretches) {
      d.warnings.push_back(name + ": " + std::to_string(f.short_stretches) + " tracked stretch" + (f.short_stretches == 1 ? " is" : "es are") +
                           " at most " + std::to_string(kFiltfiltPad) + " frames long, too short for the filter: left unfiltered.");
    }
    if (!p.unwrap) {
      for (double* v : series) {
        for (size_t i = 0; i < run.frames; ++i) v[i] = std::isfinite(v[i]) ? std::remainder(v[i], 360.0) : v[i];
      }
    }
  }
  const std::string filt = filter ? ", low-pass " + p.cutoff_text + " Hz" : "";
  // Clinical names and signs where the segments' names say which joint it is; else the Cardan
  // angles as they come, named by their axes (a gimbal in an aircraft has no flexion).
  const bool clinical = d.sequence == "ZXY" && m.type != JointType::kOther;
  if (clinical) {
    const std::array<double, 3> sign = joint_signs(m);
    static const char* const kComponents[3] = {"flexion", "adduction", "rotation"};
    for (int k = 0; k < 3; ++k) {
      Column& col = d.columns[d.columns.size() - 3 + static_cast<size_t>(k)];
      if (sign[k] < 0) {
        for (size_t i = 0; i < col.values.size(); ++i) col.values[i] = -col.values[i];
      }
      col.component = kComponents[k];
      col.name = d.spec + " " + kComponents[k];
    }
  }
  d.of = name;
  // The side of a joint the names place, so that it is normalised over its own side's cycles.
  if (m.type != JointType::kOther) d.context = m.side == JointSide::kLeft ? "Left" : m.side == JointSide::kRight ? "Right" : "";
  return done(std::move(d),
              name + (clinical ? " flexion, adduction, rotation (ISB)" : ", " + d.sequence + (p.sequence.empty() ? " (the ISB's order)" : "")) +
                  (p.unwrap ? ", unwrapped" : "") + filt,
              name, ", deg");
}

// Index 0, 1, 2 of a point SPEC's kind (velocity, speed, acceleration) in DeriveContext::expected;
// 1 << it is its KinematicsOutput bit.
int point_kind(std::string_view kind) {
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
Kinematics point_kinematics(const Run& run, const std::string& key, int kind, const PointRef& p, KinematicsOptions o) {
  DeriveContext* cx = run.context;
  if (!cx) return kinematics(p, run.time, run.frames, o);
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
  Kinematics k = kinematics(p, run.time, run.frames, o);
  if (o.outputs != own) cx->kept.emplace_back(key, take(&k, o.outputs & ~own));
  return k;
}

PointRef point_ref(const Capture& c, const SpecItem& item) {
  return item.body ? point_of(c.bodies[item.index]) : point_of(c.markers[item.index]);
}

// The rate a SPEC's low-pass runs at: the file's FREQUENCY where it has one (Time is printed to
// 5 decimals), else from Time; CUTOFF_TOO_HIGH where the cutoff is not below half of it.
SpecError filter_rate(const Run& run, const ParsedSpec& p, double* fs) {
  const double nominal = run.c.metadata.frequency;
  *fs = std::isfinite(nominal) && nominal > 0 ? nominal : sampling_rate(run.time, run.frames);
  Biquad unused;
  if (!(p.cutoff > 0) || butterworth_lowpass(p.cutoff, *fs, &unused)) return {};
  char half[32];
  std::snprintf(half, sizeof half, "%g", *fs / 2);
  return error("CUTOFF_TOO_HIGH",
               "The SPEC '" + p.spec + "' asks for a " + p.cutoff_text +
                   " Hz low-pass, but the cutoff must be below half the sampling rate (" + half + " Hz).",
               {{"value", p.cutoff_text}, {"nyquist", half}});
}

DeriveResult point_result(const Run& run, const ParsedSpec& p) {
  const std::string kind = p.kind->name;
  KinematicsOptions o;
  o.cutoff = p.cutoff;
  o.outputs = kind == "velocity" ? kVelocity : kind == "speed" ? kSpeed : kAcceleration;
  if (SpecError e = filter_rate(run, p, &o.fs)) return failed(e);
  Kinematics k = point_kinematics(run, p.point_key, point_kind(kind), point_ref(run.c, p.items[0]), o);
  const std::string& name = p.items[0].name;
  const std::string filt = p.cutoff > 0 ? "low-pass " + p.cutoff_text + " Hz" : "unfiltered";
  Derived d = begin_result(p);
  const char* v[3] = {"vx", "vy", "vz"};
  const char* a[3] = {"ax", "ay", "az"};
  std::string units;
  if (kind == "velocity") {
    add3(&d, std::move(k.velocity), v, "velocity", "mm/s");
    units = ", mm/s";
  } else if (kind == "speed") {
    add1(&d, std::move(k.speed), "speed", "speed", "mm/s");
    d.of = name;  // its one column says "speed"
    units = ", mm/s";
  } else {
    add3(&d, std::move(k.acceleration), a, "acceleration", "mm/s\u00b2");
    units = ", mm/s\u00b2";  // as the plot axis writes it
  }
  for (std::string& w : k.warnings) d.warnings.push_back(name + ": " + w);
  return done(std::move(d), name + " " + kind + ", " + filt, name + " " + kind, units);
}

DeriveResult angvel_result(const Run& run, const ParsedSpec& p) {
  const Body& body = run.c.bodies[p.items[0].index];
  double fs = 0;
  if (SpecError e = filter_rate(run, p, &fs)) return failed(e);
  Vector3Series w = angular_velocity(body.rotation.data(), body.tracked.data(), run.time, body.tracked.size(), p.local);
  Derived d = begin_result(p);
  std::string label = body.name + " angular velocity, " + (p.local ? "body" : "global") + " frame";
  if (p.cutoff > 0) {
    double* const series[3] = {w.v[0].data(), w.v[1].data(), w.v[2].data()};
    const StretchFilter f = lowpass_stretches(series, 3, run.frames, p.cutoff, fs);
    label += ", low-pass " + p.cutoff_text + " Hz";
    if (f.short_stretches) {
      d.warnings.push_back(body.name + ": " + std::to_string(f.short_stretches) + " tracked stretch" +
                           (f.short_stretches == 1 ? " is" : "es are") + " at most " + std::to_string(kFiltfiltPad) +
                           " frames long, too short for the filter: left unfiltered.");
    }
  }
  const char* xyz[3] = {"wx", "wy", "wz"};
  add3(&d, std::move(w), xyz, "angular velocity", "deg/s");
  return done(std::move(d), label, body.name + " angular velocity", ", deg/s");
}

DeriveResult geometry_result(const Run& run, const ParsedSpec& p) {
  std::vector<PointRef> pts;
  for (const SpecItem& item : p.items) pts.push_back(point_ref(run.c, item));
  Derived d = begin_result(p);
  const std::vector<SpecItem>& n = p.items;
  if (pts.size() == 2) {
    add1(&d, distance(pts[0], pts[1], run.frames), "distance", "distance", "mm");
    const std::string name = "distance " + n[0].name + " to " + n[1].name;
    return done(std::move(d), name, name, ", mm");
  }
  add1(&d, angle3(pts[0], pts[1], pts[2], run.frames), "angle", "angle", "deg");
  const std::string name = "angle " + n[0].name + "-" + n[1].name + "-" + n[2].name + " at " + n[1].name;
  return done(std::move(d), name, name, ", deg");
}

// "" when every array the SPEC reads holds one element per frame (nine for rotations).
SpecError check_sizes(const Capture& c, const SpecUses& uses, size_t frames) {
  for (const ItemUse& u : uses.bodies) {
    const Body& b = c.bodies[u.index];
    const bool ok = (!(u.what & kUseX) || b.x.size() == frames) && (!(u.what & kUseY) || b.y.size() == frames) &&
                    (!(u.what & kUseZ) || b.z.size() == frames) &&
                    (!(u.what & kUseTracked) || b.tracked.size() == frames) &&
                    (!(u.what & kUseRotation) || b.rotation.size() == 9 * frames) &&
                    (!(u.what & kUseAngles) ||
                     (b.angles[0].size() == frames && b.angles[1].size() == frames && b.angles[2].size() == frames));
    if (!ok) return error("BAD_SIZES", "The capture's body '" + b.name + "' does not hold one pose per frame.", {{"name", b.name}});
  }
  for (const ItemUse& u : uses.markers) {
    const Marker& m = c.markers[u.index];
    if (m.x.size() != frames || m.y.size() != frames || m.z.size() != frames || m.tracked.size() != frames) {
      return error("BAD_SIZES", "The capture's marker '" + m.name + "' does not hold one position per frame.", {{"name", m.name}});
    }
  }
  if (uses.time && c.time.size() != frames) return error("BAD_SIZES", "The capture's time base does not have one time per frame.");
  for (size_t i : uses.plates) {
    const ForcePlate& plate = c.force_plates[i];
    for (const auto* group : {&plate.force, &plate.moment, &plate.cop}) {
      for (int32_t k : *group) {
        if (k >= 0 && (static_cast<size_t>(k) >= c.channels.size() || c.channels[k].values.size() != frames)) {
          return error("BAD_SIZES", "The capture's force plate '" + plate.name + "' does not hold one value per sample.", {{"name", plate.name}});
        }
      }
    }
  }
  for (size_t i : uses.channels) {
    const Channel& ch = c.channels[i];
    if (ch.values.size() != frames) {
      return error("BAD_SIZES", "The capture's channel '" + ch.name + "' does not hold one value per sample.", {{"name", ch.name}});
    }
  }
  return {};
}

}  // namespace

DeriveResult derive(const Capture& capture, const ParsedSpec& p, size_t frames, DeriveContext* context) {
  if (!p.kind) return failed(error("NO_ITEM", "The SPEC '" + p.spec + "' was not parsed."));
  if (SpecError e = check_sizes(capture, p.uses, frames)) return failed(e);
  DeriveContext own;  // without a context, one for this SPEC
  const double* time = capture.time.data();
  if (p.uses.time) {
    DeriveContext& cx = context ? *context : own;
    if (!cx.grid_found) {  // the Time column unrounded, where it is a rounded grid
      cx.on_grid = grid_time(capture.time.data(), frames, capture.metadata.frequency, &cx.grid);
      cx.grid_found = true;
    }
    if (cx.on_grid) time = cx.grid.data();
  }
  const Run run{capture, frames, time, context};
  const std::string_view kind = p.kind->name;
  if (kind == "angles") return angles_result(run, p);
  if (kind == "relative") return relative_result(run, p);
  if (kind == "joint") return joint_result(run, p);
  if (kind == "angvel") return angvel_result(run, p);
  if (kind == "distance" || kind == "angle3") return geometry_result(run, p);
  if (kind == "filled") return filled_result(run, p);
  if (kind == "grf" || kind == "freemoment") return plate_result(run, p);
  if (kind == "emg") return emg_result(run, p);
  return point_result(run, p);
}

DeriveResult derive(const Capture& capture, std::string_view spec) { return derive(capture, spec, capture.frame_count()); }

DeriveResult derive(const Capture& capture, std::string_view spec, size_t frames) {
  return derive(capture, spec, frames, nullptr);
}

DeriveResult derive(const Capture& capture, std::string_view spec, size_t frames, DeriveContext* context) {
  ParsedSpec p;
  if (SpecError e = parse_spec(capture, spec, &p)) return failed(e);
  return derive(capture, p, frames, context);
}

namespace {

void expect_key(DeriveContext* cx, int kind, const std::string& key) {
  if (kind < 0) return;
  for (auto& [k, counts] : cx->expected) {
    if (k == key) {
      ++counts[kind];
      return;
    }
  }
  std::array<unsigned, 3> counts{0, 0, 0};
  counts[kind] = 1;
  cx->expected.emplace_back(key, counts);
}

}  // namespace

void DeriveContext::expect(std::string_view spec) {
  const std::vector<std::string> f = split(spec);
  if (f.size() >= 2) expect_key(this, point_kind(f[0]), join(f, 1, f.size()));
}

void DeriveContext::expect(const ParsedSpec& spec) {
  if (spec.kind) expect_key(this, point_kind(spec.kind->name), spec.point_key);
}

}  // namespace sixdof::analysis
