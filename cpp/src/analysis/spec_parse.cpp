// parse_spec(): a SPEC string against a capture's names, once, into its kind, its items (names
// may hold ':': every split of the fields is tried), its options and what it reads.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sixdof/spec.h"
#include "spec_internal.h"

namespace sixdof::analysis {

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

bool parse_hz(const std::string& s, double* hz) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v) || v < 0) return false;
  *hz = v;
  return true;
}

bool parse_range(const std::string& s, double* lo, double* hi) {
  const size_t dash = s.find('-', 1);  // not a leading sign
  if (dash == std::string::npos) return false;
  double a = 0, b = 0;
  if (!parse_hz(s.substr(0, dash), &a) || !parse_hz(s.substr(dash + 1), &b) || !(a < b)) return false;
  *lo = a;
  *hi = b;
  return true;
}

SpecError error(std::string code, std::string message, std::vector<std::pair<std::string, std::string>> fields) {
  return SpecError{std::move(code), std::move(message), std::move(fields)};
}

const Body* Names::body(const std::string& name) const {
  for (const Body& b : c.bodies) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

SpecItem Names::item(const Body* b, const char* role) const {
  return {role, b->name, true, static_cast<size_t>(b - c.bodies.data())};
}

bool Names::point(const std::string& name, SpecItem* out) const {
  if (const Body* b = body(name)) {
    *out = item(b, out->role.c_str());
    return true;
  }
  for (size_t i = 0; i < c.markers.size(); ++i) {
    if (c.markers[i].name == name) {
      *out = {out->role, name, false, i};
      return true;
    }
  }
  return false;
}

std::string Names::bodies_list() const {
  std::vector<const std::string*> n;
  for (const Body& b : c.bodies) n.push_back(&b.name);
  return quoted_list(n);
}

SpecError Names::no_body(const std::string& name) const {
  return error("UNKNOWN_BODY",
               "The SPEC '" + std::string(spec) + "' names the body '" + name + "', which " + this_file +
                   " does not have; its 6D bodies are " + bodies_list() + ".",
               {{"name", name}});
}

SpecError Names::no_point(const std::string& name) const {
  std::vector<const std::string*> m;
  for (const Marker& x : c.markers) m.push_back(&x.name);
  return error("UNKNOWN_ITEM",
               "The SPEC '" + std::string(spec) + "' names '" + name + "', which is neither a body nor a marker of " +
                   this_file + "; its bodies are " + bodies_list() + " and its markers " + quoted_list(m) + ".",
               {{"name", name}});
}

SpecError Names::bad_sequence(const std::string& seq) const {
  std::string all;
  for (const std::string& s : sequence_names()) all += (all.empty() ? "" : ", ") + s;
  return error("BAD_SEQUENCE",
               "The SPEC '" + std::string(spec) + "' asks for the rotation sequence '" + seq + "', which is not one of the 24: " +
                   all + " (upper case: intrinsic, on moving axes; lower case: extrinsic).",
               {{"value", seq}});
}

}  // namespace spec_detail

namespace {

using namespace spec_detail;

void use(ParsedSpec* p, const SpecItem& item, uint8_t what) {
  add_use(item.body ? &p->uses.bodies : &p->uses.markers, item.index, what);
}

// A last field "unwrap" that is not part of a name: taken off `f` (angles, relative).
void take_unwrap(const Names& n, std::vector<std::string>* f, ParsedSpec* p) {
  if (f->size() > 2 && f->back() == "unwrap" && !n.body(join(*f, 1, f->size()))) {
    p->unwrap = true;
    f->pop_back();
  }
}

SpecError parse_angles(const Names& n, std::vector<std::string> f, ParsedSpec* p) {
  take_unwrap(n, &f, p);
  const std::string whole = join(f, 1, f.size());
  const Body* body = n.body(whole);
  if (!body && f.size() > 2) {
    body = n.body(join(f, 1, f.size() - 1));
    if (!body) return n.no_body(whole);
    p->sequence = f.back();
    Sequence seq;
    if (!parse_sequence(p->sequence, &seq)) return n.bad_sequence(p->sequence);
  }
  if (!body) return n.no_body(whole);
  p->items = {n.item(body, "body")};
  use(p, p->items[0], kUseRotation | kUseTracked | (p->sequence.empty() ? kUseAngles : 0));
  return {};
}

// relative:A:B[:SEQ] and joint:PROXIMAL:DISTAL[:SEQ]: two bodies, then a sequence, optionally.
SpecError parse_pair(const Names& n, std::vector<std::string> f, ParsedSpec* p) {
  const bool joint = std::string_view(p->kind->name) == "joint";
  const char* first = joint ? "proximal" : "a";
  const char* second = joint ? "distal" : "b";
  take_unwrap(n, &f, p);
  // Every split into A, B and an optional sequence; the first that names two bodies.
  for (int with_seq = 0; with_seq < 2; ++with_seq) {
    const size_t end = f.size() - static_cast<size_t>(with_seq);
    for (size_t cut = 2; cut < end; ++cut) {
      const Body* a = n.body(join(f, 1, cut));
      const Body* b = n.body(join(f, cut, end));
      if (!a || !b) continue;
      if (with_seq) {
        Sequence seq;
        if (!parse_sequence(f.back(), &seq)) return n.bad_sequence(f.back());
        p->sequence = f.back();
      }
      p->items = {n.item(a, first), n.item(b, second)};
      use(p, p->items[0], kUsePose);
      use(p, p->items[1], kUsePose);
      return {};
    }
  }
  if (f.size() == 3 || f.size() == 4) {
    for (size_t i = 1; i < 3 && i < f.size(); ++i) {
      if (!n.body(f[i])) return n.no_body(f[i]);
    }
  }
  const std::string form = joint ? "joint:PROXIMAL:DISTAL[:SEQ]" : "relative:A:B[:SEQ]";
  const std::string forms = joint ? "joint:PROXIMAL:DISTAL or joint:PROXIMAL:DISTAL:SEQ" : "relative:A:B or relative:A:B:SEQ";
  const std::string which = joint ? "PROXIMAL and DISTAL" : "A and B";
  return error("BAD_FORM",
               "The SPEC '" + p->spec + "' must be " + forms + " (then :unwrap, optionally), with " + which + " bodies of " + n.this_file +
                   " (" + n.bodies_list() + ").",
               {{"form", form}});
}

// "" unless the SPEC's cutoff is at or above half the file's FREQUENCY (a rate found from Time
// is derive()'s to check).
SpecError check_cutoff(const Names& n, const ParsedSpec& p) {
  const double nominal = n.c.metadata.frequency;
  Biquad unused;
  if (!(std::isfinite(nominal) && nominal > 0 && p.cutoff > 0) || butterworth_lowpass(p.cutoff, nominal, &unused)) return {};
  char half[32];
  std::snprintf(half, sizeof half, "%g", nominal / 2);
  return error("CUTOFF_TOO_HIGH",
               "The SPEC '" + p.spec + "' asks for a " + p.cutoff_text +
                   " Hz low-pass, but the cutoff must be below half the sampling rate (" + half + " Hz).",
               {{"value", p.cutoff_text}, {"nyquist", half}});
}

// joint:PROXIMAL:DISTAL[:SEQ][:unwrap][:HZ]: a pair, then a low-pass cutoff, optionally (names
// that end in a number are tried whole first).
SpecError parse_joint(const Names& n, std::vector<std::string> f, ParsedSpec* p) {
  ParsedSpec filtered = *p;
  SpecError whole = parse_pair(n, f, p);
  double hz = 0;
  if (!whole || f.size() < 4 || !parse_hz(f.back(), &hz)) return whole;
  const std::string text = f.back();
  f.pop_back();
  if (SpecError e = parse_pair(n, f, &filtered)) return whole;
  *p = std::move(filtered);
  p->cutoff = hz;
  p->cutoff_text = text;
  p->uses.time = true;
  return check_cutoff(n, *p);
}

SpecError parse_point(const Names& n, const std::vector<std::string>& f, ParsedSpec* p) {
  const std::string whole = join(f, 1, f.size());
  SpecItem item{"item", "", false, 0};
  if (!n.point(whole, &item)) {
    if (f.size() < 3 || !n.point(join(f, 1, f.size() - 1), &item)) return n.no_point(whole);
    p->cutoff_text = f.back();
    if (!parse_hz(p->cutoff_text, &p->cutoff)) {
      return error("BAD_CUTOFF",
                   "The SPEC '" + p->spec + "' gives '" + p->cutoff_text +
                       "' as the low-pass cutoff: it must be a number of Hz (0 for no filter).",
                   {{"value", p->cutoff_text}});
    }
  }
  p->items = {item};
  p->point_key = whole;
  use(p, item, kUsePoint);
  p->uses.time = true;
  return check_cutoff(n, *p);
}

bool is_frame(const std::string& s) { return s == "global" || s == "local"; }

// angvel:BODY[:global|local][:HZ]: the body's name may end in what looks like a frame or a
// number; the whole name is tried first, then each option taken off the end.
SpecError parse_angvel(const Names& n, const std::vector<std::string>& f, ParsedSpec* p) {
  size_t end = f.size();  // f[1, end) names the body (and the frame)
  const auto body_before = [&](size_t e) { return e > 1 ? n.body(join(f, 1, e)) : nullptr; };
  const auto body_or_frame_before = [&](size_t e) { return body_before(e) || (e > 2 && is_frame(f[e - 1]) && body_before(e - 1)); };
  if (!body_before(end) && end > 2 && body_or_frame_before(end - 1)) {
    const std::string& hz = f[end - 1];
    if (!is_frame(hz)) {
      if (!parse_hz(hz, &p->cutoff)) {
        if (hz.empty() || !(std::isdigit(static_cast<unsigned char>(hz[0])) || hz[0] == '-' || hz[0] == '+' || hz[0] == '.')) {
          return error("BAD_FRAME", "The SPEC '" + p->spec + "' asks for the frame '" + hz + "': it must be 'global' or 'local'.",
                       {{"value", hz}});
        }
        return error("BAD_CUTOFF",
                     "The SPEC '" + p->spec + "' gives '" + hz + "' as the low-pass cutoff: it must be a number of Hz (0 for no filter).",
                     {{"value", hz}});
      }
      p->cutoff_text = hz;
      --end;
    }
  }
  const Body* body = body_before(end);
  if (!body && end > 2 && is_frame(f[end - 1])) {
    body = body_before(end - 1);
    p->local = f[end - 1] == "local";
    if (!body) return n.no_body(join(f, 1, end - 1));
  }
  if (!body) {
    if (end > 2 && body_before(end - 1)) {
      return error("BAD_FRAME", "The SPEC '" + p->spec + "' asks for the frame '" + f[end - 1] + "': it must be 'global' or 'local'.",
                   {{"value", f[end - 1]}});
    }
    return n.no_body(join(f, 1, f.size()));
  }
  p->items = {n.item(body, "body")};
  use(p, p->items[0], kUseRotation | kUseTracked);
  p->uses.time = true;
  return check_cutoff(n, *p);
}

// Splits f[1..] into as many point names as the kind has roles: every split, the first that
// resolves.
bool split_points(const Names& n, const std::vector<std::string>& f, const SpecKind& kind, std::vector<SpecItem>* items) {
  const size_t count = kind.roles.size(), end = f.size();
  items->assign(count, SpecItem{});
  for (size_t i = 0; i < count; ++i) (*items)[i].role = kind.roles[i].name;
  auto try_cuts = [&](const std::vector<size_t>& cuts) {
    for (size_t i = 0; i < count; ++i) {
      if (!n.point(join(f, cuts[i], cuts[i + 1]), &(*items)[i])) return false;
    }
    return true;
  };
  for (size_t c1 = 2; c1 < end; ++c1) {
    if (count == 2) {
      if (try_cuts({1, c1, end})) return true;
      continue;
    }
    for (size_t c2 = c1 + 1; c2 < end; ++c2) {
      if (try_cuts({1, c1, c2, end})) return true;
    }
  }
  return false;
}

SpecError parse_geometry(const Names& n, const std::vector<std::string>& f, ParsedSpec* p) {
  const size_t count = p->kind->roles.size();
  if (f.size() < count + 1 || !split_points(n, f, *p->kind, &p->items)) {
    if (f.size() == count + 1) {
      for (size_t i = 1; i <= count; ++i) {
        SpecItem tmp;
        if (!n.point(f[i], &tmp)) return n.no_point(f[i]);
      }
    }
    const char* form = count == 2 ? "distance:P:Q" : "angle3:P:Q:R";
    return error("BAD_FORM",
                 "The SPEC '" + p->spec + "' must be " + form + ", with each name a body or a marker of " + n.this_file + ".",
                 {{"form", form}});
  }
  for (const SpecItem& item : p->items) use(p, item, kUsePoint);
  return {};
}

const char* const kKinds = "angles, relative, velocity, speed, acceleration, angvel, distance, angle3, filled, grf, freemoment, emg";

}  // namespace

SpecError parse_spec(const Capture& capture, std::string_view spec, ParsedSpec* out, std::string_view file_name) {
  *out = ParsedSpec{};
  out->spec = std::string(spec);
  const std::vector<std::string> f = split(spec);
  const std::string& kind = f[0];
  const Names n{capture, spec, file_name.empty() ? "this file" : "this file (" + std::string(file_name) + ")"};
  out->kind = find_kind(kind);
  if (!out->kind) {
    return error("UNKNOWN_KIND", "The SPEC '" + out->spec + "' starts with '" + kind + "', which is not one of " + kKinds + ".",
                 {{"kind", kind}});
  }
  if (f.size() < 2 || f[1].empty()) {
    return error("NO_ITEM", "The SPEC '" + out->spec + "' names nothing after '" + kind + ":'.", {{"kind", kind}});
  }
  if (kind == "angles") return parse_angles(n, f, out);
  if (kind == "relative") return parse_pair(n, f, out);
  if (kind == "joint") return parse_joint(n, f, out);
  if (kind == "angvel") return parse_angvel(n, f, out);
  if (kind == "distance" || kind == "angle3") return parse_geometry(n, f, out);
  if (kind == "filled") return parse_filled(n, f, out);
  if (kind == "grf" || kind == "freemoment") return parse_plate(n, f, out);
  if (kind == "emg") return parse_emg(n, f, out);
  return parse_point(n, f, out);
}

std::string spec_uses(const Capture& capture, std::string_view spec, SpecUses* out) {
  ParsedSpec p;
  const SpecError e = parse_spec(capture, spec, &p);
  *out = e ? SpecUses{} : std::move(p.uses);
  return e.message;
}

void merge_uses(SpecUses* into, const SpecUses& more) {
  for (const ItemUse& b : more.bodies) add_use(&into->bodies, b.index, b.what);
  for (const ItemUse& m : more.markers) add_use(&into->markers, m.index, m.what);
  into->time = into->time || more.time;
  for (size_t i : more.plates) {
    if (std::find(into->plates.begin(), into->plates.end(), i) == into->plates.end()) into->plates.push_back(i);
  }
  for (size_t c : more.channels) {
    if (std::find(into->channels.begin(), into->channels.end(), c) == into->channels.end()) into->channels.push_back(c);
  }
}

}  // namespace sixdof::analysis
