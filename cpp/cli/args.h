// What the CLI's commands share in reading their options.
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

namespace sixdof::cli {

// An option's number: "20", "0.5", "1e3" -> true and *out; empty, trailing text, negative, not
// finite ("inf", "nan") -> false.
inline bool non_negative_number(const std::string& s, double* out) {
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0' && std::isfinite(*out) && *out >= 0;
}

}  // namespace sixdof::cli
