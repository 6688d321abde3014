// The gap-filling SPEC, filled:ITEM[:linear|cubic][:MAXGAP_S]: the item's position (and a body's
// rotation, by SLERP, as angles) with the gaps of at most MAXGAP_S seconds filled, and a 0/1
// column "<spec> filled" saying which frames were filled (analysis.h, fill_point/fill_rotations).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis_internal.h"
#include "sixdof/analysis.h"
#include "spec_internal.h"

namespace sixdof::analysis::spec_detail {

namespace {

constexpr double kDefaultMaxGapSeconds = 0.5;

bool parse_method(const std::string& s, FillMethod* out) {
  if (s == "linear")
    *out = FillMethod::kLinear;
  else if (s == "cubic")
    *out = FillMethod::kCubic;
  else
    return false;
  return true;
}

std::string bad_method(const Derived& d, const std::string& m) {
  const std::string why =
      m == "slerp" ? " (a body's rotation is always filled by SLERP; the method is for positions)"
                   : "";
  return "The SPEC '" + d.spec + "' gives '" + m +
         "' as the fill method: it must be 'linear' or 'cubic'" + why + ".";
}

// The item's name and options split off f[1..]: the whole as the item, else the last field as the
// method or the maximum gap, else the last two as method and maximum gap. "" on success, else
// the sentence.
struct FillArgs {
  PointRef p;
  Item item;
  std::string name;
  FillMethod method = FillMethod::kLinear;
  std::string method_text = "linear";
  double max_gap_s = kDefaultMaxGapSeconds;
  std::string max_gap_text = "0.5";
};

std::string parse_args(const Resolver& rs, const std::vector<std::string>& f, const Derived& d,
                       FillArgs* a) {
  const size_t n = f.size();
  a->name = join(f, 1, n);
  if (rs.point(a->name, &a->p, &a->item)) return "";
  if (n >= 3 && rs.point(join(f, 1, n - 1), &a->p, &a->item)) {
    a->name = join(f, 1, n - 1);
    if (parse_method(f.back(), &a->method)) {
      a->method_text = f.back();
      return "";
    }
    if (!parse_hz(f.back(), &a->max_gap_s)) return bad_method(d, f.back());
    a->max_gap_text = f.back();  // filled:ITEM:MAXGAP_S, linear
    return "";
  }
  if (n >= 4 && rs.point(join(f, 1, n - 2), &a->p, &a->item)) {
    a->name = join(f, 1, n - 2);
    a->method_text = f[n - 2];
    if (!parse_method(f[n - 2], &a->method)) return bad_method(d, f[n - 2]);
    a->max_gap_text = f.back();
    if (!parse_hz(f.back(), &a->max_gap_s)) {
      return "The SPEC '" + d.spec + "' gives '" + f.back() +
             "' as the longest gap to fill: it must be a number of seconds (0.5 when absent).";
    }
    return "";
  }
  return rs.no_point(join(f, 1, n));
}

}  // namespace

DeriveResult filled_spec(const Resolver& rs, const std::vector<std::string>& f, Derived d) {
  const double* time = rs.time;
  FillArgs a;
  std::string error = parse_args(rs, f, d, &a);
  if (!error.empty()) return fail(std::move(error));
  const Body* body = a.item.body ? &rs.c.bodies[a.item.index] : nullptr;
  rs.use(a.item);
  if (body)
    rs.use(body, kUseRotation | kUseTracked | kUseAngles);  // angles in the file's convention
  rs.use_time();
  // The file's FREQUENCY where it has one (Time is printed to 5 decimals); else from Time.
  const double nominal = rs.c.metadata.frequency;
  const bool rate_from_time = !(std::isfinite(nominal) && nominal > 0);
  if (rs.uses && rate_from_time) return {};
  const double fs = rate_from_time ? sampling_rate(time, rs.frames) : nominal;
  if (!(fs > 0) || !std::isfinite(fs)) {
    return fail("The SPEC '" + d.spec +
                "' needs the sampling rate to measure gaps in seconds, and this file has neither a "
                "FREQUENCY nor a usable Time column.");
  }
  if (rs.uses) return {};
  // A gap of k missing frames lasts k frame periods (no gap is longer than the capture).
  const size_t frames = rs.frames;
  const double periods = std::floor(a.max_gap_s * fs + 1e-6);
  const size_t max_gap =
      periods >= static_cast<double>(frames) ? frames : static_cast<size_t>(periods);
  FilledPoint fp = fill_point(a.p, time, frames, max_gap, a.method);
  Array<uint8_t> flags = std::move(fp.filled);
  // The gaps left (between the first and last defined position, longer than the longest to fill):
  // filled:ITEM:0.1 on a file whose one gap is 0.3 s looked filled and was the raw file.
  size_t left = 0, longest = 0;
  {
    size_t first = 0, last = frames;
    while (first < frames && !std::isfinite(fp.p.v[0][first])) ++first;
    while (last > first && !std::isfinite(fp.p.v[0][last - 1])) --last;
    for (size_t k = first, run = 0; k < last; ++k) {
      run = std::isfinite(fp.p.v[0][k]) ? 0 : run + 1;
      if (run == 1) ++left;
      longest = std::max(longest, run);
    }
  }
  if (left) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%zu gap%s longer than %s s %s left unfilled (the longest %zu frames, %.3g s).", left,
                  left == 1 ? "" : "s", a.max_gap_text.c_str(), left == 1 ? "is" : "are", longest,
                  static_cast<double>(longest) / fs);
    d.warnings.push_back(a.name + ": " + buf);
  }
  const char* xyz[3] = {"x", "y", "z"};
  add3(&d, std::move(fp.p), xyz);
  std::string how = a.method_text;
  if (body) {
    const Convention conv = detect_convention(*body);
    const std::string seq_name = conv.sequence.empty() ? "XYZ" : conv.sequence;
    Sequence seq;
    parse_sequence(seq_name, &seq);
    const Rotations r = project_rotations(body->rotation.data(), body->tracked.data(), frames);
    const FilledRotations fr = fill_rotations(r, time, frames, max_gap);
    for (size_t k = 0; k < frames; ++k) flags[k] = static_cast<uint8_t>(flags[k] | fr.filled[k]);
    add_angles(&d, fr.rotation, seq, body->name);
    how += ", rotation by SLERP";
    d.label = a.name + " gap-filled (" + how + ", gaps up to " + a.max_gap_text +
              " s): position mm, angles " + seq_name +
              (conv.sequence.empty() ? "" : " (the file's own)") + " deg";
  } else {
    d.label = a.name + " gap-filled (" + how + ", gaps up to " + a.max_gap_text + " s), mm";
  }
  Array<double> flag_column;
  flag_column.resize(frames);
  for (size_t k = 0; k < frames; ++k) flag_column[k] = flags[k] ? 1.0 : 0.0;
  d.columns.push_back({d.spec + " filled", std::move(flag_column)});
  DeriveResult out;
  out.derived = std::move(d);
  return out;
}

}  // namespace sixdof::analysis::spec_detail
