// `sixdof events FILE... [--force-threshold N] [--min-peak N] [--from plates|markers|auto]
// [--markers [LIST]] [-o events.csv]`: the events of a measurement's files, as CSV.
#pragma once

#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "sixdof/capture.h"
#include "sixdof/events.h"

namespace sixdof::cli {

struct EventRow {
  analysis::GaitEvent event;
  std::string file;  // the base name of the file it came from
};
// Where contacts come from: force plates, markers (Zeni et al. 2008), or the plates where they
// give a contact and else the markers (detectEvents' `from`).
enum class EventFrom { kPlates, kMarkers, kAuto };
struct EventOptions {
  analysis::ContactOptions contact;
  EventFrom from = EventFrom::kPlates;
  bool from_given = false;           // --from given: --markers does not change it
  analysis::GaitMarkerNames markers;  // --markers LHEE,RHEE,LTOE,RTOE[,PELVIS...]; empty: guessed
};
// The captures' own EVENT lines and the contacts options.from finds (plates: sides from the
// first capture with markers), in time order; what each plate or capture lacks, and the direction
// of progression markers give, on stderr.
std::vector<EventRow> collect_events(const std::vector<std::string>& paths, const std::vector<Capture>& captures,
                                     const EventOptions& options);
// --force-threshold N, --min-peak N, --from plates|markers|auto or --markers [LIST] at args[*i]
// into `options` (then *i at the value); else false.
bool event_option(const std::vector<std::string>& args, size_t* i, EventOptions* options);
std::string base_name(const std::string& path);
// Where a command writes: `path` opened into `file`, or stdout for "" (-o not given); null after
// saying on stderr that it cannot be written.
std::ostream* output(const std::string& path, std::ofstream* file);

// Exit codes: 0 ok, 1 usage or I/O, 2 a file cannot be read.
int cmd_events(const std::vector<std::string>& args);
// `sixdof contacts FILE... [--force-threshold N] [--min-peak N] [--baseline FROM,TO] [--mass KG |
// --standing FROM,TO] [-o contacts.csv]` (contacts.cpp): the per-contact figures of the plates.
int cmd_contacts(const std::vector<std::string>& args);
// `sixdof cycles FILE... --by NAME [--middle NAME] --series SPEC... [-o cycles.csv]`
int cmd_cycles(const std::vector<std::string>& args);

}  // namespace sixdof::cli
