// `sixdof events`: every file's own EVENT lines, and foot contacts detected in each force file's
// plates (sides from the foot markers of the 3D file given with them) or in the 3D files' heel,
// toe and pelvis markers, and --emg SPEC's onsets and offsets (emg.h), in time order as CSV:
// name,context,time,frame,source,file. What each plate or capture lacks, and the direction of
// progression, are said on stderr.
#include "events.h"

#include <algorithm>
#include <fstream>
#include <iostream>

#include "args.h"
#include "read_file.h"
#include "report.h"
#include "sixdof/emg.h"
#include "sixdof/events.h"
#include "sixdof/spec.h"

namespace sixdof::cli {

namespace {

namespace an = sixdof::analysis;

int events_usage() {
  std::cerr << "usage: sixdof events FILE... [--force-threshold N] [--min-peak N] [--from plates|markers|auto]\n"
               "                     [--markers [LHEE,RHEE,LTOE,RTOE[,PELVIS...]]] [-o events.csv]\n"
               "  FILE: a measurement's exports (3D, 6D, force _f_N); contacts come from the force files'\n"
               "  plates, rising N newtons (default 20) above the unloaded level and peaking at --min-peak\n"
               "  (default 100); the side from the 3D file's foot markers over the centre of pressure.\n"
               "  --markers: from the 3D files' heel, toe and pelvis markers instead (Zeni et al. 2008), named\n"
               "  left heel, right heel, left toe, right toe, then the pelvis's (any left empty: guessed).\n"
               "  --from auto: the plates where they give a contact, else the markers.\n"
               "  --emg SPEC (repeatable): onsets and offsets of an emg:CHANNEL envelope (or :rms), where it\n"
               "  rises above its quietest 0.5 s's mean + 3 SD for 25 ms, in the file that has the channel.\n";
  return 1;
}

// "LHEE,RHEE,LTOE,RTOE,SACR": left heel, right heel, left toe, right toe, then pelvis markers.
an::GaitMarkerNames marker_list(const std::string& list) {
  std::vector<std::string> items;
  for (size_t from = 0;;) {
    const size_t comma = list.find(',', from);
    items.push_back(list.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  an::GaitMarkerNames names;
  std::string* slots[] = {&names.heel[0], &names.heel[1], &names.toe[0], &names.toe[1]};
  for (size_t i = 0; i < items.size(); ++i) {
    if (i < 4) *slots[i] = items[i];
    else if (!items[i].empty()) names.pelvis.push_back(items[i]);
  }
  return names;
}

// The markers' contacts of every capture with markers; their sentences and direction on stderr.
void marker_rows(const std::vector<std::string>& paths, const std::vector<Capture>& captures, const EventOptions& options,
                 std::vector<EventRow>* rows) {
  for (size_t i = 0; i < captures.size(); ++i) {
    if (captures[i].markers.empty()) continue;
    const std::string file = base_name(paths[i]);
    an::MarkerEvents m = an::marker_events(captures[i], options.markers, options.contact);
    for (an::GaitEvent& e : m.events) rows->push_back({std::move(e), file});
    for (const std::string& w : m.warnings) std::cerr << file << ": " << w << "\n";
    if (!m.error.empty()) std::cerr << file << ": " << m.error << "\n";
    if (!m.progression.name.empty()) {
      std::cerr << file << ": progression " << m.progression.name << (m.progression.treadmill ? " (treadmill)" : "") << "\n";
    }
  }
}

// The onsets and offsets of each emg SPEC's result, on the first file that has its channel;
// 2 (after the sentence) where none has it or it cannot be derived.
int emg_rows(const std::vector<std::string>& paths, const std::vector<Capture>& captures, const std::vector<std::string>& specs,
             std::vector<EventRow>* rows) {
  for (const std::string& spec : specs) {
    an::SpecError e;
    size_t k = 0;
    an::ParsedSpec p;
    for (; k < captures.size(); ++k) {
      e = an::parse_spec(captures[k], spec, &p, base_name(paths[k]));
      if (!e && std::string_view(p.kind->name) == "emg") break;
      if (!e) e = {"BAD_FORM", "--emg takes an emg SPEC (emg:CHANNEL...), not '" + spec + "'.", {}};
    }
    if (k == captures.size()) {
      std::cerr << "sixdof events: " << e.message << "\n";
      return 2;
    }
    const Capture& c = captures[k];
    const an::DeriveResult r = an::derive(c, p, c.frame_count());
    if (!r) {
      std::cerr << "sixdof events: " << r.error << "\n";
      return 2;
    }
    const std::string file = base_name(paths[k]);
    for (const std::string& w : r.derived.warnings) std::cerr << file << ": " << w << "\n";
    const an::Onsets on = an::emg_onsets(r.derived.columns[0].values.data(), c.time.data(), c.frame.data(), c.frame_count(),
                                         p.items[0].name);
    if (!on.error.empty()) std::cerr << file << ": " << p.items[0].name << ": " << on.error << "\n";
    for (const an::GaitEvent& ev : on.events) rows->push_back({ev, file});
  }
  return 0;
}

}  // namespace

// Every capture's own events and the contacts options.from finds, in time order.
std::vector<EventRow> collect_events(const std::vector<std::string>& paths, const std::vector<Capture>& captures,
                                     const EventOptions& options) {
  const Capture* markers = nullptr;
  for (const Capture& c : captures) {
    if (!markers && !c.markers.empty()) markers = &c;
  }
  std::vector<EventRow> rows;
  size_t contacts = 0;
  for (size_t i = 0; i < captures.size(); ++i) {
    const std::string file = base_name(paths[i]);
    for (an::GaitEvent& e : an::file_events(captures[i])) rows.push_back({std::move(e), file});
    if (captures[i].force_plates.empty() || options.from == EventFrom::kMarkers) continue;
    std::vector<std::string> warnings;
    for (an::GaitEvent& e : an::plate_events(captures[i], markers, options.contact, &warnings)) {
      rows.push_back({std::move(e), file});
      ++contacts;
    }
    for (const std::string& w : warnings) std::cerr << file << ": " << w << "\n";
  }
  if (options.from == EventFrom::kMarkers || (options.from == EventFrom::kAuto && !contacts)) {
    marker_rows(paths, captures, options, &rows);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const EventRow& a, const EventRow& b) { return a.event.time < b.event.time; });
  return rows;
}

bool event_option(const std::vector<std::string>& args, size_t* i, EventOptions* options) {
  const std::string& a = args[*i];
  const bool value = *i + 1 < args.size();
  if (a == "--markers") {
    // The list is optional: the next argument is one where it has a comma.
    if (value && args[*i + 1].find(',') != std::string::npos) options->markers = marker_list(args[++*i]);
    if (!options->from_given) options->from = EventFrom::kMarkers;
    return true;
  }
  if (a == "--from" && value) {
    const std::string& f = args[*i + 1];
    if (f != "plates" && f != "markers" && f != "auto") return false;
    options->from = f == "plates" ? EventFrom::kPlates : f == "markers" ? EventFrom::kMarkers : EventFrom::kAuto;
    options->from_given = true;
    ++*i;
    return true;
  }
  double* target = a == "--force-threshold" ? &options->contact.threshold : a == "--min-peak" ? &options->contact.min_peak : nullptr;
  if (!value || !target || !non_negative_number(args[*i + 1], target)) return false;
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
  std::vector<std::string> emg;
  EventOptions options;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" && i + 1 < args.size()) out_path = args[++i];
    else if (a == "--emg" && i + 1 < args.size()) emg.push_back(args[++i]);
    else if (a.rfind("--", 0) == 0 && event_option(args, &i, &options)) continue;
    else if (!a.empty() && a[0] == '-' && a != "-") return events_usage();
    else paths.push_back(a);
  }
  if (paths.empty()) return events_usage();
  std::vector<std::string> names;
  std::vector<Capture> captures;
  if (int rc = read_files(paths, &names, &captures)) return rc;
  std::vector<EventRow> rows = collect_events(names, captures, options);
  if (!emg.empty()) {
    if (int rc = emg_rows(names, captures, emg, &rows)) return rc;
    std::stable_sort(rows.begin(), rows.end(), [](const EventRow& a, const EventRow& b) { return a.event.time < b.event.time; });
  }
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
