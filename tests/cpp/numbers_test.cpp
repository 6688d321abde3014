// Number parsing: every value equals what strtod returns for the same text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "numbers.h"

namespace sixdof::detail {
namespace {

double strtod_of(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

bool parse(const std::string& s, double* v) { return parse_double(s.data(), s.data() + s.size(), v); }

void expect_exact(const std::string& s) {
  double v = 12345;
  ASSERT_TRUE(parse(s, &v)) << s;
  const double want = strtod_of(s);
  EXPECT_EQ(std::memcmp(&v, &want, sizeof v), 0) << s << ": " << v << " vs strtod " << want;
}

TEST(Numbers, QtmShapesEqualStrtod) {
  for (const char* s : {"0", "0.00000", "-0.00000", "1.00000", "-0.99619", "0.08716", "1440.857",
                        "-1005.041", "0.000", "300", "0.00333", "0.03333", "521236.73058640",
                        "912.56663253", "1e5", "1.5E-3", "-2.5e+10", ".5", "5.", "-.25", "+1.5",
                        "123456789012345678901234567890", "0.1234567890123456789012345",
                        "9007199254740993", "4.9406564584124654e-324", "1.7976931348623157e308"}) {
    expect_exact(s);
  }
}

TEST(Numbers, NegativeZeroKeepsItsSign) {
  double v;
  ASSERT_TRUE(parse("-0.00000", &v));
  EXPECT_TRUE(std::signbit(v));
}

TEST(Numbers, RandomShortDecimalsEqualStrtod) {
  std::mt19937_64 rng(42);
  char buf[64];
  for (int i = 0; i < 200000; ++i) {
    const int decimals = static_cast<int>(rng() % 9);
    const double magnitude = std::pow(10.0, static_cast<int>(rng() % 8));
    const double x = (static_cast<double>(rng() % 2000001) / 1000000.0 - 1.0) * magnitude;
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    expect_exact(buf);
    if (HasFailure()) return;
  }
}

TEST(Numbers, RandomLongMantissasEqualStrtod) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    std::string s = rng() % 2 ? "-" : "";
    const int digits = 1 + static_cast<int>(rng() % 30);
    const int point = static_cast<int>(rng() % (digits + 1));
    for (int d = 0; d < digits; ++d) {
      if (d == point && d > 0) s += '.';
      s += static_cast<char>('0' + rng() % 10);
    }
    expect_exact(s);
    if (HasFailure()) return;
  }
}

TEST(Numbers, NonNumbersAreRefused) {
  double v;
  for (const char* s : {"", "-", ".", "abc", "12,5", "1.2.3", "1e", "--1", "0x10", " 1", "1 ", "1\t"}) {
    EXPECT_FALSE(parse(s, &v)) << "'" << s << "'";
  }
}

TEST(Numbers, Int64) {
  int64_t v;
  const std::string max = "9223372036854775807", over = "9223372036854775808";
  EXPECT_TRUE(parse_int64(max.data(), max.data() + max.size(), &v));
  EXPECT_EQ(v, INT64_MAX);
  EXPECT_FALSE(parse_int64(over.data(), over.data() + over.size(), &v));
  const std::string neg = "-5";
  EXPECT_TRUE(parse_int64(neg.data(), neg.data() + neg.size(), &v));
  EXPECT_EQ(v, -5);
  const std::string frac = "5.0";
  EXPECT_FALSE(parse_int64(frac.data(), frac.data() + frac.size(), &v));
}

#ifdef SIXDOF_SSE2_FIELDS
// The fields parse_field_sse2 must take: '-'?, 0..7 digits, then '.' and 0..8 digits or
// nothing, one digit at least, at most 15 bytes.
bool fast_shape(const std::string& s) {
  size_t k = s.size() && s[0] == '-';
  const size_t lead = k;
  size_t whole = 0, fraction = 0;
  while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k, ++whole;
  if (k < s.size() && s[k] == '.') {
    ++k;
    while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k, ++fraction;
  }
  return k == s.size() && s.size() <= 15 && whole <= 7 && fraction <= 8 && whole + fraction >= 1 &&
         s.size() > lead;
}

// The field between bytes that must not change the result: digits before it (the previous
// field), a tab after it, then more digits.
void expect_field(const std::string& s, std::mt19937_64& rng) {
  std::string buf;
  for (int k = 0; k < 8; ++k) buf += static_cast<char>(rng() % 3 ? '0' + rng() % 10 : '\t');
  const size_t at = buf.size();
  buf += s;
  buf += '\t';
  for (int k = 0; k < 24; ++k) buf += static_cast<char>('0' + rng() % 10);
  double v = 12345;
  const char* p = buf.data() + at;
  const char* end = parse_field_sse2(p, &v);
  if (!fast_shape(s)) {
    EXPECT_EQ(end, nullptr) << "'" << s << "'";
    EXPECT_EQ(v, 12345) << "'" << s << "'";
    return;
  }
  ASSERT_EQ(end, p + s.size()) << "'" << s << "'";
  const double want = strtod_of(s);
  EXPECT_EQ(std::memcmp(&v, &want, sizeof v), 0) << s << ": " << v << " vs strtod " << want;
}

TEST(Numbers, Sse2FieldsEqualStrtod) {
  std::mt19937_64 rng(3);
  for (const char* s : {"0", "-0", "-0.00000", "0.000", "1440.857", "-0.99619", ".5", "5.", "-.5", "-5.",
                        "1234567", "1234567.1234567", "-123456.12345678", "9999999.9999999",
                        "0.00000001", "0000000.0000000", "-000001.00000000", "-999999.99999999"}) {
    expect_field(s, rng);
  }
  for (const char* s : {"", "-", ".", "-.", "+1", "1.2.3", "1e5", "1,5", "nan", "--1", "1-", "123456789",
                        "0.123456789", "123456789.5", "12345678", "-12345678.1", "12345678.12345678", "1234567.12345678", "-1234567.1234567", " 1", "1 ",
                        "0x10", "\xff"}) {
    expect_field(s, rng);
  }
  double v;
  std::string negative_zero = "\t\t\t\t\t\t\t\t-0.000\t0000000000000000";
  ASSERT_NE(parse_field_sse2(negative_zero.data() + 8, &v), nullptr);
  EXPECT_TRUE(std::signbit(v));
  // Random shapes: any mix of digits, '.', '-' and other bytes, up to 18 bytes.
  const char alphabet[] = "0123456789012345678901234567890123456789..-e+ a";
  for (int n = 0; n < 300000; ++n) {
    std::string s;
    const size_t len = rng() % 19;
    for (size_t k = 0; k < len; ++k) s += alphabet[rng() % (sizeof alphabet - 1)];
    expect_field(s, rng);
    if (HasFailure()) return;
  }
}
#endif

}  // namespace
}  // namespace sixdof::detail
