// The gap-filling SPEC, filled:ITEM[:linear|cubic][:MAXGAP_S]: the item's position (and a body's
// rotation, by SLERP, as angles) with the gaps of at most MAXGAP_S seconds filled, and a 0/1
// column "<spec> filled" saying which frames were filled (analysis.h, fill_point/fill_rotations).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis_internal.h"
#include "sixdof/spec.h"
#include "spec_internal.h"

namespace sixdof::analysis::spec_detail {

namespace {

bool parse_method(const std::string& s, FillMethod* out) {
  if (s == "linear")
    *out = FillMethod::kLinear;
  else if (s == "cubic")
    *out = FillMethod::kCubic;
  else
    return false;
  return true;
}

SpecError bad_method(const ParsedSpec& p, const std::string& m) {
  const std::string why =
      m == "slerp" ? " (a body's rotation is always filled by SLERP; the method is for positions)" : "";
  return error("BAD_METHOD",
               "The SPEC '" + p.spec + "' gives '" + m + "' as the fill method: it must be 'linear' or 'cubic'" + why + ".",
               {{"value", m}});
}

// The item's name and options split off f[1..]: the whole as the item, else the last field as the
// method or the maximum gap, else the last two as method and maximum gap.
SpecError parse_args(const Names& n, const std::vector<std::string>& f, ParsedSpec* p) {
  const size_t end = f.size();
  SpecItem item{"item", "", false, 0};
  if (n.point(join(f, 1, end), &item)) {
    p->items = {item};
    return {};
  }
  if (end >= 3 && n.point(join(f, 1, end - 1), &item)) {
    p->items = {item};
    if (parse_method(f.back(), &p->method)) {
      p->method_text = f.back();
      return {};
    }
    if (!parse_hz(f.back(), &p->max_gap_s)) return bad_method(*p, f.back());
    p->max_gap_text = f.back();  // filled:ITEM:MAXGAP_S, linear
    return {};
  }
  if (end >= 4 && n.point(join(f, 1, end - 2), &item)) {
    p->items = {item};
    p->method_text = f[end - 2];
    if (!parse_method(f[end - 2], &p->method)) return bad_method(*p, f[end - 2]);
    p->max_gap_text = f.back();
    if (!parse_hz(f.back(), &p->max_gap_s)) {
      return error("BAD_MAX_GAP",
                   "The SPEC '" + p->spec + "' gives '" + f.back() +
                       "' as the longest gap to fill: it must be a number of seconds (0.5 when absent).",
                   {{"value", f.back()}});
    }
    return {};
  }
  return n.no_point(join(f, 1, end));
}

// The number of gaps left (between the first and last defined value of x, longer than the
// longest to fill) and the longest of them, in frames.
std::pair<size_t, size_t> gaps_left(const Array<double>& x, size_t frames) {
  size_t left = 0, longest = 0, first = 0, last = frames;
  while (first < frames && !std::isfinite(x[first])) ++first;
  while (last > first && !std::isfinite(x[last - 1])) --last;
  for (size_t k = first, run = 0; k < last; ++k) {
    run = std::isfinite(x[k]) ? 0 : run + 1;
    if (run == 1) ++left;
    longest = std::max(longest, run);
  }
  return {left, longest};
}

}  // namespace

SpecError parse_filled(const Names& n, const std::vector<std::string>& f, ParsedSpec* p) {
  if (SpecError e = parse_args(n, f, p)) return e;
  const SpecItem& item = p->items[0];
  if (item.body) {
    add_use(&p->uses.bodies, item.index, kUsePoint | kUseRotation | kUseAngles);  // angles in the file's convention
  } else {
    add_use(&p->uses.markers, item.index, kUsePoint);
  }
  p->uses.time = true;
  return {};
}

DeriveResult filled_result(const Run& run, const ParsedSpec& p) {
  const double* time = run.time;
  const SpecItem& item = p.items[0];
  const Body* body = item.body ? &run.c.bodies[item.index] : nullptr;
  // The file's FREQUENCY where it has one (Time is printed to 5 decimals); else from Time.
  const double nominal = run.c.metadata.frequency;
  const bool rate_from_time = !(std::isfinite(nominal) && nominal > 0);
  const double fs = rate_from_time ? sampling_rate(time, run.frames) : nominal;
  if (!(fs > 0) || !std::isfinite(fs)) {
    return failed(error("NO_RATE", "The SPEC '" + p.spec +
                                       "' needs the sampling rate to measure gaps in seconds, and this file has neither a "
                                       "FREQUENCY nor a usable Time column."));
  }
  // A gap of k missing frames lasts k frame periods (no gap is longer than the capture).
  const size_t frames = run.frames;
  const double periods = std::floor(p.max_gap_s * fs + 1e-6);
  const size_t max_gap = periods >= static_cast<double>(frames) ? frames : static_cast<size_t>(periods);
  const PointRef point = body ? point_of(*body) : point_of(run.c.markers[item.index]);
  FilledPoint fp = fill_point(point, time, frames, max_gap, p.method);
  Array<uint8_t> flags = std::move(fp.filled);
  Derived d = begin_result(p);
  // A limit shorter than the gaps leaves them: said, so that the file as it was is not taken as filled.
  const auto [left, longest] = gaps_left(fp.p.v[0], frames);
  if (left) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%zu gap%s longer than %s s %s left unfilled (the longest %zu frames, %.3g s).", left,
                  left == 1 ? "" : "s", p.max_gap_text.c_str(), left == 1 ? "is" : "are", longest,
                  static_cast<double>(longest) / fs);
    d.warnings.push_back(item.name + ": " + buf);
  }
  const char* xyz[3] = {"x", "y", "z"};
  add3(&d, std::move(fp.p), xyz, "position", "mm");
  std::string how = p.method_text, units = ", mm";
  if (body) {
    d.parts.back().title = "Position";
    const Convention conv = detect_convention(*body);
    d.sequence = conv.sequence.empty() ? "XYZ" : conv.sequence;
    d.sequence_source = conv.sequence.empty() ? "none found" : "file";
    Sequence seq;
    parse_sequence(d.sequence, &seq);
    const Rotations r = project_rotations(body->rotation.data(), body->tracked.data(), frames);
    const FilledRotations fr = fill_rotations(r, time, frames, max_gap);
    for (size_t k = 0; k < frames; ++k) flags[k] = static_cast<uint8_t>(flags[k] | fr.filled[k]);
    const std::string angles = d.sequence + (conv.sequence.empty() ? "" : " (the file's own)");
    add_angles(&d, fr.rotation, seq, body->name, "Angles " + angles);
    how += ", rotation by SLERP";
    units = ": position mm, angles " + angles + " deg";
  }
  Array<double> flag_column;
  flag_column.resize(frames);
  for (size_t k = 0; k < frames; ++k) flag_column[k] = flags[k] ? 1.0 : 0.0;
  add1(&d, std::move(flag_column), "filled", "filled", "");
  d.columns.back().name = p.spec + " filled";
  d.name = d.of = item.name + " gap-filled";
  d.heading = d.name + " (" + how + ", gaps up to " + p.max_gap_text + " s)";
  d.label = d.heading + units;
  DeriveResult out;
  out.derived = std::move(d);
  return out;
}

}  // namespace sixdof::analysis::spec_detail
