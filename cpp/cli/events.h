// `sixdof events FILE... [--force-threshold N] [--min-peak N] [-o events.csv]`: the events of a
// measurement's files, as CSV.
#pragma once

#include <string>
#include <vector>

namespace sixdof::cli {

// Exit codes: 0 ok, 1 usage or I/O, 2 a file cannot be read.
int cmd_events(const std::vector<std::string>& args);

}  // namespace sixdof::cli
