// Number parsing for the reader: exact (every value equals what strtod returns for the same
// text), and fast for the short decimals QTM writes ("-0.99619", "1440.857").
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <emmintrin.h>
#define SIXDOF_SSE2_FIELDS 1
#endif

namespace sixdof::detail {

// 10^0 .. 10^22: every one is exactly representable as a double.
extern const double kPow10[23];

// Slow path: fast_float for exponents, long mantissas, "nan", "inf", a leading '+'.
bool parse_double_slow(const char* first, const char* last, double* out);

// Parses the whole of [first, last) as a decimal number. Returns false if any of it is not.
//
// Fast path (Clinger): a mantissa w <= 2^53 with at most 22 fraction digits is w / 10^k with
// both operands exact, so the one IEEE division is correctly rounded, which is what strtod
// returns. Anything else goes to fast_float, which is also correctly rounded.
inline bool parse_double(const char* first, const char* last, double* out) {
  const char* p = first;
  const bool negative = p != last && *p == '-';
  p += negative;
  uint64_t w = 0;
  const char* digits = p;
  while (p != last && static_cast<unsigned char>(*p - '0') < 10) {
    w = w * 10 + static_cast<unsigned>(*p - '0');
    ++p;
  }
  size_t count = static_cast<size_t>(p - digits);
  size_t fraction = 0;
  if (p != last && *p == '.') {
    ++p;
    const char* start = p;
    while (p != last && static_cast<unsigned char>(*p - '0') < 10) {
      w = w * 10 + static_cast<unsigned>(*p - '0');
      ++p;
    }
    fraction = static_cast<size_t>(p - start);
    count += fraction;
  }
  if (p == last && count != 0 && count <= 19 && w <= (uint64_t{1} << 53) && fraction <= 22) {
    const double value = static_cast<double>(w) / kPow10[fraction];
    *out = negative ? -value : value;
    return true;
  }
  return parse_double_slow(first, last, out);
}

#ifdef SIXDOF_SSE2_FIELDS
// The tables of parse_field_sse2, in one block so that one register addresses them all.
struct FieldTables {
  uint64_t tail[9];        // tail[n] keeps the last n of 8 bytes (little-endian: the high ones)
  uint64_t pow10[9];       // 10^n
  double divisor[2][9];    // 10^n, then -10^n: w / -10^n is -(w / 10^n), and 0 / -10^n is -0.0
};
extern const FieldTables kFieldTables;

// One number field of a data row, the fast way: an optional '-', at most 8 digits, optionally
// a '.' and at most 8 more digits (at least one digit in all), then a tab, 15 bytes at most
// before the tab. Returns the tab and sets *out, or returns nullptr for any other field
// (nothing is written then).
//
// The tab is found on its own (compare, mask, count), so that the next field's start does not
// wait for this field's digits. The integer and fraction digits, each right-aligned in 8
// bytes, are summed in SSE2 lanes; the value is w / 10^k with w < 10^15 and k <= 8, both
// exact, as in parse_double.
//
// Reads p[-8] .. p[15]: the caller checks that these bytes are readable.
inline const char* parse_field_sse2(const char* p, double* out) {
  const FieldTables& t = kFieldTables;
  const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  const unsigned tabs = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(bytes, _mm_set1_epi8('\t'))));
  const size_t length = static_cast<size_t>(__builtin_ctz(tabs | 0x10000));  // 16: no tab here
  const size_t negative = *p == '-';
  const char* q = p + negative;
  // Bit n of `stops` is set where q[n] is not a digit: less '0', the digits are 0..9, which plus
  // 118 (saturating) stay below 128; other bytes do not.
  const __m128i high = _mm_adds_epu8(_mm_sub_epi8(bytes, _mm_set1_epi8('0')), _mm_set1_epi8(118));
  const uint64_t stops = (static_cast<uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(high))) | 0x10000) >> negative;
  const size_t i = static_cast<size_t>(__builtin_ctzll(stops));  // integer digits
  if (i > 8) return nullptr;
  const size_t dot = q[i] == '.';
  const size_t j = dot ? static_cast<size_t>(__builtin_ctzll(stops & (stops - 1))) : i;
  const size_t fraction = j - i - dot;
  // The digits (and the '.') run up to the tab; 1..8 and 0..8 digits.
  if (j + negative != length || length > 15 || fraction > 8 || (i | fraction) == 0) return nullptr;
  uint64_t whole, part;
  std::memcpy(&whole, q + i - 8, 8);
  std::memcpy(&part, q + j - 8, 8);
  whole &= t.tail[i];
  part &= t.tail[fraction];
  // Digits -> pairs (0..99) -> fours (0..9999) -> eights: the integer in lane 0, the fraction
  // digits in lane 1. Bytes outside the number are 0 and stay 0.
  const __m128i d = _mm_subs_epu8(_mm_unpacklo_epi64(_mm_cvtsi64_si128(static_cast<int64_t>(whole)),
                                                     _mm_cvtsi64_si128(static_cast<int64_t>(part))),
                                  _mm_set1_epi8('0'));
  // Per 16-bit lane (a, b): (a + 256 b) * (1 + 2560) = a + 256 (10 a + b) mod 2^16. The empty
  // asm keeps the one multiply, which compilers would otherwise split into shifts and adds.
  __m128i ten_and_one = _mm_set1_epi16(0x0A01);
  __asm__("" : "+x"(ten_and_one));
  const __m128i pairs = _mm_srli_epi16(_mm_mullo_epi16(d, ten_and_one), 8);
  const __m128i fours = _mm_madd_epi16(pairs, _mm_set1_epi32((1 << 16) | 100));
  const __m128i eights = _mm_madd_epi16(_mm_packs_epi32(fours, fours), _mm_set1_epi32((1 << 16) | 10000));
  const uint64_t both = static_cast<uint64_t>(_mm_cvtsi128_si64(eights));
  const uint64_t w = (both & 0xFFFFFFFF) * t.pow10[fraction] + (both >> 32);
  *out = static_cast<double>(static_cast<int64_t>(w)) / t.divisor[negative][fraction];
  return p + length;
}

// Consecutive number fields from *p on, one value to each of out[0] .. out[n - 1], while
// parse_field_sse2 takes them and they start at or before `last`. Returns how many were read;
// *p is then the start of the next field. The caller checks that (*p)[-8] .. last[15] are
// readable.
__attribute__((noinline)) inline size_t parse_fields_sse2(const char** p, const char* last, double* const* out, size_t n) {
  const char* at = *p;
  size_t k = 0;
  for (; k < n && at <= last; ++k) {
    const char* tab = parse_field_sse2(at, out[k]);
    if (!tab) break;
    at = tab + 1;
  }
  *p = at;
  return k;
}
#endif

// A whole decimal integer, optionally negative, that fits in int64.
bool parse_int64(const char* first, const char* last, int64_t* out);

}  // namespace sixdof::detail
