// `sixdof cycles FILE... --by NAME [--middle NAME] --series SPEC... [-o cycles.csv]`: each SPEC's
// columns over 0-100 % of every cycle (from one event named NAME to the next of its side) as a
// tidy CSV: trial,file,context,cycle,percent,series,value, 101 points a cycle, then the mean and
// the SD of the cycles of each side at each point (cycle "mean" and "sd"). The events are what
// `sixdof events` finds in the same files; the SPECs are derived on the first file with bodies or
// markers.
#include <fstream>
#include <iostream>

#include "events.h"
#include "read_file.h"
#include "report.h"
#include "sixdof/events.h"
#include "sixdof/spec.h"

namespace sixdof::cli {

namespace {

namespace an = sixdof::analysis;
constexpr size_t kPoints = 101;

int cycles_usage() {
  std::cerr << "usage: sixdof cycles FILE... --by NAME [--middle NAME] --series SPEC... [--force-threshold N]\n"
               "                     [--min-peak N] [--from plates|markers|auto] [--markers [LIST]] [-o cycles.csv]\n"
               "  NAME: an event of the files or a detected one ('Right Foot Strike'); SPEC: as sixdof derive's\n";
  return 1;
}

std::string stem(const std::string& file) {
  const size_t dot = file.find_last_of('.');
  return dot == std::string::npos ? file : file.substr(0, dot);
}

void write_rows(std::ostream& out, const std::string& lead, const std::string& cycle, const std::string& series,
                const std::vector<double>& values) {
  for (size_t p = 0; p < values.size(); ++p) {
    out << lead << ',' << cycle << ',' << p << ',' << csv_field(series) << ',' << format_double(values[p]) << '\n';
  }
}

}  // namespace

int cmd_cycles(const std::vector<std::string>& args) {
  std::vector<std::string> paths, specs;
  std::string out_path, by, middle;
  EventOptions options;
  bool in_series = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool value = i + 1 < args.size();
    if (a == "-o" && value) out_path = args[++i], in_series = false;
    else if (a == "--by" && value) by = args[++i], in_series = false;
    else if (a == "--middle" && value) middle = args[++i], in_series = false;
    else if (a == "--series") in_series = true;
    else if (a.rfind("--", 0) == 0 && event_option(args, &i, &options)) in_series = false;
    else if (!a.empty() && a[0] == '-' && a != "-") return cycles_usage();
    else (in_series ? specs : paths).push_back(a);
  }
  if (paths.empty() || by.empty() || specs.empty()) return cycles_usage();
  std::vector<std::string> names;
  std::vector<Capture> captures;
  if (int rc = read_files(paths, &names, &captures)) return rc;
  size_t source = 0;
  while (source < captures.size() && captures[source].bodies.empty() && captures[source].markers.empty()) ++source;
  if (source == captures.size()) {
    std::cerr << "sixdof cycles: none of the files has bodies or markers for the SPECs.\n";
    return 2;
  }
  std::vector<an::GaitEvent> events;
  for (EventRow& r : collect_events(names, captures, options)) events.push_back(std::move(r.event));
  const an::Cycles cycles = an::find_cycles(events, by, middle);
  if (!cycles.error.empty()) {
    std::cerr << "sixdof cycles: " << cycles.error << "\n";
    return 2;
  }
  const Capture& c = captures[source];
  std::vector<an::DeriveResult> results;
  for (const std::string& spec : specs) {
    results.push_back(an::derive(c, spec));
    if (!results.back()) {
      std::cerr << "sixdof cycles: " << results.back().error << "\n";
      return 2;
    }
  }
  std::ofstream file_out;
  std::ostream* to = output(out_path, &file_out);
  if (!to) return 1;
  std::ostream& out = *to;
  out << "trial,file,context,cycle,percent,series,value\n";
  const std::string file = base_name(names[source]);
  const std::string trial = csv_field(stem(file)) + ',' + csv_field(file) + ',';
  for (an::EventContext side : {an::EventContext::kLeft, an::EventContext::kRight, an::EventContext::kGeneral}) {
    const std::string lead = trial + an::context_name(side);
    for (const an::DeriveResult& r : results) {
      for (const an::Column& col : r.derived.columns) {
        std::vector<std::vector<double>> curves;
        for (const an::Cycle& cy : cycles.cycles) {
          if (cy.context != side) continue;
          std::vector<double> v(kPoints);
          an::normalise_cycle(col.values.data(), c.time.data(), c.frame_count(), cy.start, cy.end, kPoints, v.data());
          write_rows(out, lead, std::to_string(curves.size() + 1), col.name, v);
          curves.push_back(std::move(v));
        }
        if (curves.empty()) continue;
        const an::Ensemble e = an::ensemble(curves);
        write_rows(out, lead, "mean", col.name, e.mean);
        write_rows(out, lead, "sd", col.name, e.sd);
      }
    }
  }
  return out ? 0 : 1;
}

}  // namespace sixdof::cli
