// Reading a file (or "-" for stdin) through the reader, for the CLI's commands: a QTM TSV export,
// or a C3D (found by its content), which holds the captures of several exports.
#pragma once

#include <string>
#include <vector>

#include "sixdof/capture.h"

namespace sixdof::cli {

// A capture of a file, named by the suffix QTM gives that export ("" for a TSV file itself and
// a C3D's markers; "_6D", "_a", "_f_1", ... for the rest of a C3D: sixdof/c3d.h).
struct Part {
  std::string suffix;
  Capture capture;
};

// Streams a TSV export through the reader in 1 MiB chunks (one part), or reads a C3D whole (its
// parts; *c3d then true). Returns 0, or 1 (I/O) or 2 (not a readable export) after printing why
// on stderr.
int read_parts(const std::string& path, std::vector<Part>* out, bool* c3d = nullptr);

// Every part of every file, each named by its path, a C3D's parts with their suffix after a ':'
// ("trial.c3d:_f_1"), for the commands that take a measurement's files (events, cycles).
int read_files(const std::vector<std::string>& paths, std::vector<std::string>* names, std::vector<Capture>* captures);

// The first part: a TSV export's capture, a C3D's markers.
int read_capture(const std::string& path, Capture* out);

}  // namespace sixdof::cli
