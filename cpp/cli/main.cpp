// sixdof: inspect, convert and benchmark QTM TSV exports (and C3D files) from the command line.
//
//   sixdof inspect FILE [--json]
//   sixdof convert FILE -o OUT.csv     a C3D: OUT.csv its markers, OUT_a.csv, OUT_f_1.csv, ... the rest
//   sixdof bench FILE [--runs N]
//   sixdof synth -o FILE [--bodies N] [--mb M]
//   sixdof derive FILE SPEC... [-o OUT.csv]
//   sixdof events FILE... [--force-threshold N] [--min-peak N] [-o events.csv]
//   sixdof cycles FILE... --by NAME [--middle NAME] --series SPEC... [-o cycles.csv]
//   sixdof contacts FILE... [--mass KG | --standing FROM,TO] [-o contacts.csv]
//
// Exit codes: 0 ok, 1 usage or I/O, 2 the file is not a readable QTM TSV export or C3D.

#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "bench.h"
#include "derive.h"
#include "events.h"
#include "read_file.h"
#include "report.h"
#include "synth.h"

namespace {

using sixdof::Capture;
using sixdof::cli::Part;
using sixdof::cli::read_capture;
using sixdof::cli::read_parts;

int usage() {
  std::cerr << "usage:\n"
               "  sixdof inspect FILE [--json]     what the file holds\n"
               "  sixdof convert FILE -o OUT.csv   tidy long CSV (one row per frame and body/marker);\n"
               "                                   a C3D's analog, plates, rotations to OUT_a.csv, OUT_f_1.csv, OUT_6D.csv\n"
               "  sixdof bench FILE [--runs N]     parse throughput and peak memory\n"
               "  sixdof synth -o FILE [--bodies N] [--mb M]   a synthetic 6D export\n"
               "  sixdof derive FILE SPEC... [-o OUT.csv]   derived series (angles:BODY, velocity:ITEM, ...) as CSV\n"
               "  sixdof events FILE... [-o events.csv]      the files' events and foot contacts from force plates\n"
               "  sixdof cycles FILE... --by NAME --series SPEC... [-o cycles.csv]   SPECs over 0-100 % of each cycle\n"
               "  sixdof contacts FILE... [--mass KG] [-o contacts.csv]   per-contact force-plate figures\n";
  return 1;
}

int cmd_inspect(const std::vector<std::string>& args) {
  std::string path;
  bool json = false;
  for (const std::string& a : args) {
    if (a == "--json") json = true;
    else if (path.empty()) path = a;
    else return usage();
  }
  if (path.empty()) return usage();
  std::vector<Part> parts;
  bool c3d = false;
  if (int rc = read_parts(path, &parts, &c3d)) return rc;
  // A TSV export: its summary. A C3D: each part's, under its kind and suffix.
  if (!c3d) {
    if (json) sixdof::cli::write_summary_json(parts[0].capture, std::cout);
    else sixdof::cli::write_summary_text(parts[0].capture, std::cout);
    return 0;
  }
  if (json) std::cout << "{\"format\": \"c3d\", \"parts\": [\n";
  for (size_t i = 0; i < parts.size(); ++i) {
    if (json) {
      std::cout << (i ? ",\n" : "") << "{\"suffix\": " << sixdof::cli::json_string(parts[i].suffix) << ", \"capture\":\n";
      sixdof::cli::write_summary_json(parts[i].capture, std::cout);
      std::cout << "}";
    } else {
      std::cout << (i ? "\n" : "") << "== " << to_string(parts[i].capture.kind)
                << (parts[i].suffix.empty() ? "" : " (" + parts[i].suffix + ")") << "\n";
      sixdof::cli::write_summary_text(parts[i].capture, std::cout);
    }
  }
  if (json) std::cout << "\n]}\n";
  return 0;
}

int cmd_convert(const std::vector<std::string>& args) {
  std::string path, out_path;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" && i + 1 < args.size()) out_path = args[++i];
    else if (path.empty()) path = args[i];
    else return usage();
  }
  if (path.empty() || out_path.empty()) return usage();
  std::vector<Part> parts;
  if (int rc = read_parts(path, &parts)) return rc;
  // The first part to OUT.csv, the others (a C3D's) beside it with their suffix: OUT_a.csv, ...
  const size_t dot = out_path.rfind('.');
  const bool has_ext = dot != std::string::npos && out_path.find('/', dot) == std::string::npos;
  for (const Part& part : parts) {
    const std::string name = part.suffix.empty() ? out_path
                             : has_ext ? out_path.substr(0, dot) + part.suffix + out_path.substr(dot)
                                       : out_path + part.suffix;
    std::ofstream out(name, std::ios::binary);
    if (out) sixdof::cli::write_csv(part.capture, out);
    out.close();
    if (!out) {
      std::cerr << "sixdof: cannot write '" << name << "'\n";
      return 1;
    }
  }
  return 0;
}

int cmd_synth(const std::vector<std::string>& args) {
  sixdof::cli::SynthOptions o;
  std::string out_path;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" && i + 1 < args.size()) out_path = args[++i];
    else if (args[i] == "--bodies" && i + 1 < args.size()) o.bodies = std::max(1, std::atoi(args[++i].c_str()));
    else if (args[i] == "--mb" && i + 1 < args.size()) o.target_bytes = static_cast<uint64_t>(std::atof(args[++i].c_str()) * 1e6);
    else return usage();
  }
  if (out_path.empty()) return usage();
  std::FILE* f = std::fopen(out_path.c_str(), "wb");
  if (!f) {
    std::cerr << "sixdof: cannot write '" << out_path << "'\n";
    return 1;
  }
  sixdof::cli::synth_6d(o, [&](const char* d, size_t n) { std::fwrite(d, 1, n, f); });
  return std::fclose(f) == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  // A fixed mmap threshold keeps large arrays in their own mappings, where realloc grows them
  // with mremap instead of copying (glibc otherwise raises the threshold after the first free).
  mallopt(M_MMAP_THRESHOLD, 64 << 10);
  const std::string cmd = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (cmd == "inspect") return cmd_inspect(args);
  if (cmd == "convert") return cmd_convert(args);
  if (cmd == "bench") {
    const int rc = sixdof::cli::cmd_bench(args);
    return rc < 0 ? usage() : rc;
  }
  if (cmd == "synth") return cmd_synth(args);
  if (cmd == "derive") return sixdof::cli::cmd_derive(args);
  if (cmd == "events") return sixdof::cli::cmd_events(args);
  if (cmd == "cycles") return sixdof::cli::cmd_cycles(args);
  if (cmd == "contacts") return sixdof::cli::cmd_contacts(args);
  return usage();
}
