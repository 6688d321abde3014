// `sixdof contacts`: the per-contact figures (plates.h) of every force file's plate, as CSV:
// file,plate,contact,start_s,end_s,duration_s,peak_N,peak_BW,time_to_peak_s,impulse_Ns,
// first_peak_N,first_peak_time_s,loading_rate_N_s,loading_rate_max_N_s,loading_rate_BW_s,
// loading_rate_max_BW_s (BW columns empty without a body weight). Each plate's baseline, the body
// weight, and what a plate lacks are said on stderr.
#include <cmath>
#include <fstream>
#include <iostream>

#include "args.h"
#include "events.h"
#include "read_file.h"
#include "report.h"
#include "sixdof/plates.h"

namespace sixdof::cli {

namespace {

namespace an = sixdof::analysis;

int contacts_usage() {
  std::cerr << "usage: sixdof contacts FILE... [--force-threshold N] [--min-peak N] [--baseline FROM,TO]\n"
               "                       [--mass KG | --standing FROM,TO] [-o contacts.csv]\n"
               "  FILE: force exports (_f_N); a contact is a stretch of vertical load N newtons (default 20)\n"
               "  above the plate's baseline for 0.05 s or more, peaking at --min-peak N (default 100).\n"
               "  --baseline: the quiet window (s) whose mean zeroes each channel (default: found).\n"
               "  --mass or --standing (a quiet-standing range, s, over all the plates): figures in body weights too.\n";
  return 1;
}

// "0.5,1.5" -> from, to (from < to).
bool range(const std::string& s, double* from, double* to) {
  const size_t comma = s.find(',');
  return comma != std::string::npos && non_negative_number(s.substr(0, comma), from) && non_negative_number(s.substr(comma + 1), to) && *from < *to;
}

// "" for NaN (a figure that is not defined), else the shortest round trip.
std::string cell(double v) { return std::isfinite(v) ? format_double(v) : ""; }

}  // namespace

int cmd_contacts(const std::vector<std::string>& args) {
  std::vector<std::string> paths;
  std::string out_path;
  an::PlateOptions o;
  double mass = NAN, standing_from = NAN, standing_to = NAN;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool value = i + 1 < args.size();
    if (a == "-o" && value) out_path = args[++i];
    else if (a == "--force-threshold" && value && non_negative_number(args[i + 1], &o.threshold)) ++i;
    else if (a == "--min-peak" && value && non_negative_number(args[i + 1], &o.min_peak)) ++i;
    else if (a == "--mass" && value && non_negative_number(args[i + 1], &mass) && mass > 0) ++i;
    else if (a == "--baseline" && value && range(args[i + 1], &o.baseline_from, &o.baseline_to)) ++i;
    else if (a == "--standing" && value && range(args[i + 1], &standing_from, &standing_to)) ++i;
    else if (!a.empty() && a[0] == '-' && a != "-") return contacts_usage();
    else paths.push_back(a);
  }
  if (paths.empty() || (std::isfinite(mass) && std::isfinite(standing_from))) return contacts_usage();
  std::vector<Capture> captures(paths.size());
  for (size_t i = 0; i < paths.size(); ++i) {
    if (int rc = read_capture(paths[i], &captures[i])) return rc;
  }
  std::vector<an::PlateColumns> plates;
  std::vector<std::string> files;
  for (size_t i = 0; i < captures.size(); ++i) {
    if (captures[i].force_plates.empty()) std::cerr << base_name(paths[i]) << ": not a force export: no plate.\n";
    for (size_t p = 0; p < captures[i].force_plates.size(); ++p) {
      plates.push_back(an::plate_columns(captures[i], p));
      files.push_back(base_name(paths[i]));
    }
  }
  std::vector<an::PlateAnalysis> analyses;
  for (const an::PlateColumns& p : plates) analyses.push_back(an::analyse_plate(p, o));
  if (std::isfinite(mass)) o.weight = mass * an::kGravity;
  if (std::isfinite(standing_from)) {
    std::string error;
    o.weight = an::standing_weight(plates, analyses, standing_from, standing_to, &error);
    if (!error.empty()) {
      std::cerr << "sixdof: " << error << "\n";
      return 1;
    }
  }
  if (o.weight > 0) {
    std::cerr << "body weight " << format_double(std::round(o.weight * 10) / 10) << " N ("
              << format_double(std::round(o.weight / an::kGravity * 10) / 10) << " kg)\n";
    for (size_t i = 0; i < plates.size(); ++i) analyses[i] = an::analyse_plate(plates[i], o);
  }
  std::ofstream file_out;
  std::ostream* to = output(out_path, &file_out);
  if (!to) return 1;
  std::ostream& out = *to;
  out << "file,plate,contact,start_s,end_s,duration_s,peak_N,peak_BW,time_to_peak_s,impulse_Ns,first_peak_N,first_peak_time_s,"
         "loading_rate_N_s,loading_rate_max_N_s,loading_rate_BW_s,loading_rate_max_BW_s\n";
  for (size_t i = 0; i < plates.size(); ++i) {
    const an::PlateAnalysis& a = analyses[i];
    if (a.baseline.last > a.baseline.first) {
      std::cerr << files[i] << ": the plate '" << a.name << "': baseline Force_Z " << format_double(std::round(a.baseline.force[2] * 100) / 100)
                << " N, the mean over " << format_double(a.baseline.from) << " to " << format_double(a.baseline.to) << " s"
                << (a.baseline.found ? " (found)" : "") << "; " << a.contacts.size() << " contact" << (a.contacts.size() == 1 ? "" : "s")
                << "\n";
    }
    for (const std::string& w : a.warnings) std::cerr << files[i] << ": " << w << "\n";
    if (!a.error.empty()) std::cerr << files[i] << ": " << a.error << "\n";
    for (size_t k = 0; k < a.contacts.size(); ++k) {
      const an::ContactFigures& c = a.contacts[k];
      out << csv_field(files[i]) << ',' << csv_field(a.name) << ',' << k + 1;
      for (double v : {c.start, c.end, c.duration, c.peak, c.peak_bw, c.time_to_peak, c.impulse, c.first_peak, c.first_peak_time,
                       c.loading_rate, c.loading_rate_max, c.loading_rate_bw, c.loading_rate_max_bw}) {
        out << ',' << cell(v);
      }
      out << '\n';
    }
  }
  return out ? 0 : 1;
}

}  // namespace sixdof::cli
