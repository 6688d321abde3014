// `sixdof events`: every file's own EVENT lines, and foot contacts detected in each force file's
// plates (sides from the foot markers of the 3D file given with them), in time order as CSV:
// name,context,time,frame,source,file. What each plate lacks is said on stderr.
#include "events.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "read_file.h"
#include "report.h"
#include "sixdof/events.h"

namespace sixdof::cli {

namespace {

namespace an = sixdof::analysis;

int events_usage() {
  std::cerr << "usage: sixdof events FILE... [--force-threshold N] [--min-peak N] [-o events.csv]\n"
               "  FILE: a measurement's exports (3D, 6D, force _f_N); contacts come from the force files'\n"
               "  plates, rising N newtons (default 20) above the unloaded level and peaking at --min-peak\n"
               "  (default 100); the side from the 3D file's foot markers over the centre of pressure.\n";
  return 1;
}

bool number(const std::string& s, double* out) {
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0' && *out >= 0;
}

}  // namespace

// Every capture's own events and its plates' contacts (sides from the first capture with
// markers), in time order; each plate's warning on stderr.
std::vector<EventRow> collect_events(const std::vector<std::string>& paths, const std::vector<Capture>& captures,
                                     const an::ContactOptions& options) {
  const Capture* markers = nullptr;
  for (const Capture& c : captures) {
    if (!markers && !c.markers.empty()) markers = &c;
  }
  std::vector<EventRow> rows;
  for (size_t i = 0; i < captures.size(); ++i) {
    const std::string file = base_name(paths[i]);
    for (an::GaitEvent& e : an::file_events(captures[i])) rows.push_back({std::move(e), file});
    if (captures[i].force_plates.empty()) continue;
    std::vector<std::string> warnings;
    for (an::GaitEvent& e : an::plate_events(captures[i], markers, options, &warnings)) rows.push_back({std::move(e), file});
    for (const std::string& w : warnings) std::cerr << file << ": " << w << "\n";
  }
  std::stable_sort(rows.begin(), rows.end(), [](const EventRow& a, const EventRow& b) { return a.event.time < b.event.time; });
  return rows;
}

bool contact_option(const std::vector<std::string>& args, size_t* i, an::ContactOptions* options) {
  const std::string& a = args[*i];
  if (*i + 1 >= args.size()) return false;
  double* target = a == "--force-threshold" ? &options->threshold : a == "--min-peak" ? &options->min_peak : nullptr;
  if (!target || !number(args[*i + 1], target)) return false;
  ++*i;
  return true;
}

std::string base_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::ostream* output(const std::string& path, std::ofstream* file) {
  if (path.empty()) return &std::cout;
  file->open(path);
  if (*file) return file;
  std::cerr << "sixdof: cannot write '" << path << "'\n";
  return nullptr;
}

int cmd_events(const std::vector<std::string>& args) {
  std::vector<std::string> paths;
  std::string out_path;
  an::ContactOptions options;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" && i + 1 < args.size()) out_path = args[++i];
    else if (a.rfind("--", 0) == 0 && contact_option(args, &i, &options)) continue;
    else if (!a.empty() && a[0] == '-' && a != "-") return events_usage();
    else paths.push_back(a);
  }
  if (paths.empty()) return events_usage();
  std::vector<Capture> captures(paths.size());
  for (size_t i = 0; i < paths.size(); ++i) {
    if (int rc = read_capture(paths[i], &captures[i])) return rc;
  }
  const std::vector<EventRow> rows = collect_events(paths, captures, options);
  std::ofstream file_out;
  std::ostream* to = output(out_path, &file_out);
  if (!to) return 1;
  std::ostream& out = *to;
  out << "name,context,time,frame,source,file\n";
  for (const EventRow& r : rows) {
    out << csv_field(r.event.name) << ',' << an::context_name(r.event.context) << ',' << format_double(r.event.time) << ','
        << r.event.frame << ',' << an::source_name(r.event.source) << ',' << csv_field(r.file) << '\n';
  }
  return out ? 0 : 1;
}

}  // namespace sixdof::cli
