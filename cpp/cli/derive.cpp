// `sixdof derive`: evaluates each SPEC (cpp/include/sixdof/analysis.h) on a capture and writes
// CSV: frame, time, then each SPEC's columns in the order given, empty where undefined.
// `sixdof derive --bench [--frames N] [--bodies B] [--runs R]`: medians of the analysis.
#include "derive.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>

#include "read_file.h"
#include "report.h"
#include "sixdof/analysis.h"
#include "sixdof/marker_segments.h"
#include "sixdof/spec.h"

namespace sixdof::cli {

namespace {

namespace an = sixdof::analysis;

// The SPEC forms, from the table of kinds: "velocity:ITEM[:HZ]"; roles in upper case, options
// in brackets, named by their placeholder.
std::string spec_form(const an::SpecKind& k) {
  std::string s = k.name;
  for (const an::RoleDef& r : k.roles) {
    std::string role = r.name;
    for (char& ch : role) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    s += ":" + role;
  }
  for (const an::OptionDef& o : k.options) {
    std::string what;
    switch (o.type) {
      case an::OptionType::kSequence: what = "SEQ"; break;
      case an::OptionType::kCutoff: what = "HZ"; break;
      case an::OptionType::kSeconds: what = "MAXGAP_S"; break;
      case an::OptionType::kWrap: what = "unwrap"; break;
      case an::OptionType::kMass: what = "KG"; break;
      default:
        for (const auto& [value, text] : o.choices) what += (what.empty() ? "" : "|") + std::string(value);
    }
    if (o.type == an::OptionType::kNumber) what = "N";
    if (o.type == an::OptionType::kText) what = "TEXT";
    if (o.type == an::OptionType::kRange) {  // the numbers LO-HI, or a word of its choices
      what = "LO-HI";
      for (const auto& [value, text] : o.choices) {
        if (!std::isdigit(static_cast<unsigned char>(value[0]))) what += "|" + std::string(value);
      }
    }
    if (o.keyed) what = std::string(o.name) + "=" + what;
    s += "[:" + what + "]";
  }
  return s;
}

int derive_usage() {
  std::cerr << "usage: sixdof derive FILE SPEC... [--segments lower-body[:bell]] [--segment DEF]... [--static FILE] [-o OUT.csv]\n"
               "       sixdof derive --bench [--frames N] [--bodies B] [--runs R]\n"
               "SPEC:";
  size_t width = 5;
  for (const an::SpecKind& k : an::spec_kinds()) {
    const std::string form = spec_form(k);
    if (width + 1 + form.size() > 96) {
      std::cerr << "\n     ";
      width = 5;
    }
    std::cerr << ' ' << form;
    width += 1 + form.size();
  }
  std::cerr << "\n  --segment: a body from markers, e.g. RShank=RANK+RMED;y:RANK+RMED>RKNE+RKNM;z:RMED>RANK (origin, an\n"
               "          exact axis, a second made perpendicular; points are markers or their mean, A+B); or a\n"
               "          point fixed in a segment: RHJC=Pelvis@-31,-87,90 (mm in its frame); or a cluster fitted\n"
               "          by least squares, three markers or more: RThigh=fit:RHJC,RKNE,RKNM,RTHI;RHJC;y:RKNE+RKNM>RHJC;\n"
               "          z:RKNM>RKNE (its shape from the frames with all, or from --static FILE, a static trial)\n"
               "  --segments lower-body: pelvis, hip joint centres (Harrington 2007; lower-body:bell, Bell 1990),\n"
               "          thighs, shanks, feet\n"
               "          from the usual marker names (LASI, L_ASIS, LKNE, LKNM, LANK, LMED, LHEE, LTOE, ...)\n"
               "  joint: the distal body in the proximal (frames X forward, Y up, Z right): flexion, adduction,\n"
               "          internal rotation (ISB; knee flexion positive, the left side mirrored)\n"
               "  filled: gaps of at most MAXGAP_S seconds (0.5) filled; a body's rotation by SLERP (as angles);\n"
               "          a 0/1 column '<SPEC> filled' flags the filled frames\n";
  return 1;
}

void write_derived_csv(const Capture& c, const std::vector<an::Derived>& derived, std::ostream& out) {
  out << "frame,time";
  std::vector<const Array<double>*> cols;
  for (const an::Derived& d : derived) {
    for (const an::Column& col : d.columns) {
      out << ',' << csv_field(col.name);
      cols.push_back(&col.values);
    }
  }
  out << '\n';
  std::string line;
  for (size_t k = 0; k < c.frame_count(); ++k) {
    line = std::to_string(c.frame[k]);
    line += ',';
    line += format_double(c.time[k]);
    for (const Array<double>* col : cols) {
      line += ',';
      line += format_double((*col)[k]);
    }
    line += '\n';
    out << line;
  }
}

// A synthetic capture in memory: `bodies` bodies turning and moving smoothly, 300 Hz, a gap of
// 5 frames every 1000.
Capture synthetic(size_t frames, size_t bodies) {
  Capture c;
  c.kind = Kind::k6D;
  c.frame.resize(frames);
  c.time.resize(frames);
  for (size_t k = 0; k < frames; ++k) {
    c.frame[k] = static_cast<int32_t>(k + 1);
    c.time[k] = static_cast<double>(k) / 300.0;
  }
  for (size_t b = 0; b < bodies; ++b) {
    Body body;
    body.name = "body " + std::to_string(b);
    for (Array<double>* a : {&body.x, &body.y, &body.z}) a->resize(frames);  // angles, residual: not used
    body.rotation.resize(9 * frames);
    body.tracked.resize(frames);
    for (size_t k = 0; k < frames; ++k) {
      const double t = c.time[k] + 0.1 * static_cast<double>(b);
      const bool tracked = k % 1000 >= 5;
      body.tracked[k] = tracked;
      const double yaw = 0.7 * t, pitch = 0.3 * std::sin(t), nan = std::nan("");
      const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
      const double r[9] = {cy * cp, sy * cp, -sp, -sy, cy, 0, cy * sp, sy * sp, cp};  // Rz(yaw) Ry(pitch)
      for (int i = 0; i < 9; ++i) body.rotation[9 * k + i] = tracked ? r[i] : nan;
      body.x[k] = tracked ? 1000 * std::cos(t) : nan;
      body.y[k] = tracked ? 1000 * std::sin(t) : nan;
      body.z[k] = tracked ? 500 + 100 * t : nan;
    }
    c.bodies.push_back(std::move(body));
  }
  return c;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int derive_bench(const std::vector<std::string>& args) {
  size_t frames = 1000000, bodies = 10;
  int runs = 5;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--frames" && i + 1 < args.size()) frames = std::max<size_t>(3, std::strtoull(args[++i].c_str(), nullptr, 10));
    else if (args[i] == "--bodies" && i + 1 < args.size()) bodies = std::max<size_t>(1, std::strtoull(args[++i].c_str(), nullptr, 10));
    else if (args[i] == "--runs" && i + 1 < args.size()) runs = std::max(1, std::atoi(args[++i].c_str()));
    else return derive_usage();
  }
  const Capture c = synthetic(frames, bodies);
  // Outputs per task and body, kept across runs: run 0 writes fresh memory (as a first call
  // does), the later runs reuse it (as a viewer recomputing a series does).
  const char* what[] = {"velocity + acceleration, unfiltered", "velocity + acceleration, low-pass 10 Hz",
                        "angular velocity (global)", "all three (unfiltered)"};
  constexpr int kTasks = 4;
  std::vector<an::Kinematics> kin(kTasks * bodies);
  std::vector<an::Vector3Series> ang(kTasks * bodies);
  std::vector<double> first(kTasks), warm[kTasks], cpu[kTasks];
  double sink = 0;
  for (int r = 0; r <= runs; ++r) {
    for (int t = 0; t < kTasks; ++t) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      for (size_t b = 0; b < bodies; ++b) {
        const Body& body = c.bodies[b];
        if (t != 2) {
          an::KinematicsOptions o;
          o.cutoff = t == 1 ? 10 : 0;
          an::kinematics(an::point_of(body), c.time.data(), frames, o, true, &kin[t * bodies + b]);
          sink += kin[t * bodies + b].acceleration.v[0][frames / 2 + 7];
        }
        if (t >= 2) {
          an::Vector3Series& w = ang[t * bodies + b];
          an::angular_velocity(body.rotation.data(), body.tracked.data(), c.time.data(), frames, false, an::kMaxDeviation, &w);
          sink += w.v[2][frames / 2 + 7];
        }
      }
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (r == 0) first[t] = secs;
      else warm[t].push_back(secs);
      if (r > 0) cpu[t].push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    }
  }
  std::printf("analysis bench: %zu bodies x %zu frames; median of %d runs into reused outputs, and the first run\n",
              bodies, frames, runs);
  for (int t = 0; t < kTasks; ++t) {
    std::printf("  %-40s %7.3f s  (CPU time %.3f s; first run, fresh outputs: %.3f s)\n", what[t], median_of(warm[t]),
                median_of(cpu[t]), first[t]);
  }
  std::printf("  (checksum %.6g)\n", sink);
  return 0;
}

// Segments from markers and points on them, in order, after the skeleton's: a missing marker
// or segment stops (2), collinear frames warn.
int add_segments(Capture* c, const std::vector<an::SegmentDef>& defs, const Capture* reference) {
  for (const an::SegmentDef& def : defs) {
    std::string error;
    if (def.is_point()) {
      Marker m = an::segment_point(*c, def, &error);
      if (error.empty()) c->markers.push_back(std::move(m));
    } else {
      an::MarkerSegment m = an::marker_segment(*c, def, reference);
      error = m.error;
      if (error.empty() && m.collinear) std::cerr << "sixdof derive: warning: " << an::collinear_sentence(def, m) << "\n";
      if (error.empty()) c->bodies.push_back(std::move(m.body));
    }
    if (!error.empty()) {
      std::cerr << "sixdof derive: " << error << "\n";
      return 2;
    }
  }
  return 0;
}

}  // namespace

int cmd_derive(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "--bench") return derive_bench({args.begin() + 1, args.end()});
  std::string path, out_path, static_path;
  std::vector<std::string> specs;
  std::vector<an::SegmentDef> segments;
  bool lower_body = false;
  an::HipCentre hip = an::HipCentre::kHarrington2007;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" && i + 1 < args.size()) {
      out_path = args[++i];
    } else if (args[i] == "--segments" && i + 1 < args.size()) {
      const std::string name = args[++i];
      if (name != "lower-body" && name != "lower-body:bell" && name != "lower-body:harrington") {
        std::cerr << "sixdof derive: --segments takes a template's name: lower-body (hip joint centres by Harrington 2007), or "
                     "lower-body:bell (Bell 1990).\n";
        return 2;
      }
      lower_body = true;
      if (name == "lower-body:bell") hip = an::HipCentre::kBell1990;
    } else if (args[i] == "--static" && i + 1 < args.size()) {
      static_path = args[++i];
    } else if (args[i] == "--segment" && i + 1 < args.size()) {
      an::SegmentDef def;
      if (const std::string e = an::parse_segment_def(args[++i], &def); !e.empty()) {
        std::cerr << "sixdof derive: " << e << "\n";
        return 2;
      }
      segments.push_back(std::move(def));
    } else if (path.empty()) {
      path = args[i];
    } else {
      specs.push_back(args[i]);
    }
  }
  if (path.empty() || specs.empty()) return derive_usage();
  Capture c;
  if (int rc = read_capture(path, &c)) return rc;
  an::append_segment_bodies(&c);  // a skeleton export's segments derive as bodies
  // The template's definitions first (what it could not define said), then those given.
  if (lower_body) {
    const an::LowerBody t = an::lower_body_template(c, hip);
    for (const std::string& m : t.missing) std::cerr << "sixdof derive: lower-body: not defined: " << m << "\n";
    std::vector<an::SegmentDef> defs(t.definitions.size());
    for (size_t i = 0; i < defs.size(); ++i) an::parse_segment_def(t.definitions[i], &defs[i]);
    segments.insert(segments.begin(), defs.begin(), defs.end());
  }
  Capture still;
  if (!static_path.empty()) {
    if (int rc = read_capture(static_path, &still)) return rc;
  }
  if (int rc = add_segments(&c, segments, static_path.empty() ? nullptr : &still)) return rc;
  // Each SPEC parsed once; the context told of them all before the first is derived.
  std::vector<an::ParsedSpec> parsed(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    if (an::SpecError e = an::parse_spec(c, specs[i], &parsed[i])) {
      std::cerr << "sixdof derive: " << e.message << "\n";
      return 2;
    }
  }
  std::vector<an::Derived> derived;
  an::DeriveContext context;  // the time base's grid once; a point's differences once
  for (const an::ParsedSpec& p : parsed) context.expect(p);
  for (const an::ParsedSpec& p : parsed) {
    an::DeriveResult r = an::derive(c, p, c.frame_count(), &context);
    if (!r) {
      std::cerr << "sixdof derive: " << r.error << "\n";
      return 2;
    }
    for (const std::string& w : r.derived.warnings) std::cerr << "sixdof derive: warning: " << w << "\n";
    derived.push_back(std::move(r.derived));
  }
  if (out_path.empty()) {
    write_derived_csv(c, derived, std::cout);
    std::cout.flush();
    return std::cout ? 0 : 1;
  }
  std::ofstream out(out_path, std::ios::binary);
  if (out) write_derived_csv(c, derived, out);
  out.close();
  if (!out) {
    std::cerr << "sixdof: cannot write '" << out_path << "'\n";
    return 1;
  }
  return 0;
}

}  // namespace sixdof::cli
