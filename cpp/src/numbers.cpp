#include "numbers.h"

#include <fast_float/fast_float.h>

#include <limits>
#include <system_error>

namespace sixdof::detail {

const double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                           1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

#ifdef SIXDOF_SSE2_FIELDS
const FieldTables kFieldTables = {
    {0, 0xFF00000000000000, 0xFFFF000000000000, 0xFFFFFF0000000000, 0xFFFFFFFF00000000,
     0xFFFFFFFFFF000000, 0xFFFFFFFFFFFF0000, 0xFFFFFFFFFFFFFF00, 0xFFFFFFFFFFFFFFFF},
    {0, 0xFF, 0xFFFF, 0xFFFFFF, 0xFFFFFFFF, 0xFFFFFFFFFF, 0xFFFFFFFFFFFF, 0xFFFFFFFFFFFFFF,
     0xFFFFFFFFFFFFFFFF},
    {1e8, -1e8},
    {0x1FE, 0x1FF, 0x1FF, 0x1FF, 0x1FF, 0x1FF, 0x1FF, 0x1FF, 0, 0, 0, 0, 0, 0, 0, 0, 0},
};
#endif

bool parse_double_slow(const char* first, const char* last, double* out) {
  // strtod accepts a leading '+'; fast_float 3.9 does not.
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-' && first[1] != '+') {
    ++first;
  }
  if (first == last) return false;
  double value = 0;
  const fast_float::from_chars_result r = fast_float::from_chars(first, last, value);
  if (r.ec != std::errc() || r.ptr != last) return false;
  *out = value;
  return true;
}

bool parse_int64(const char* first, const char* last, int64_t* out) {
  const char* p = first;
  const bool negative = p != last && *p == '-';
  p += negative;
  if (p == last) return false;
  uint64_t w = 0;
  const uint64_t limit = negative ? uint64_t{1} << 63 : (uint64_t{1} << 63) - 1;
  for (; p != last; ++p) {
    const unsigned d = static_cast<unsigned char>(*p - '0');
    if (d >= 10) return false;
    if (w > (limit - d) / 10) return false;
    w = w * 10 + d;
  }
  *out = negative ? static_cast<int64_t>(0 - w) : static_cast<int64_t>(w);
  return true;
}

}  // namespace sixdof::detail
