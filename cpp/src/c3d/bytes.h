// The numbers of a C3D file as its processor type writes them: Intel (little-endian IEEE), DEC
// (little-endian integers, VAX F floats) and MIPS (big-endian IEEE). Every read is of bytes the
// caller has checked are inside the file (fits()).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace sixdof::c3d {

enum class Processor : uint8_t { kIntel, kDec, kMips };

// "Intel", "DEC", "MIPS".
inline const char* processor_name(Processor p) {
  return p == Processor::kIntel ? "Intel" : p == Processor::kDec ? "DEC" : "MIPS";
}

// One value of a data section, for the loops that read millions: the processor and the storage as
// template arguments, so each loop is a plain conversion with no branch on them.
template <Processor P>
inline uint32_t bits32(const uint8_t* p) {
  if (P == Processor::kMips) return uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | p[3];
  // Intel and DEC: little-endian (DEC's two 16-bit words each little-endian); one load on x86 and wasm.
  return p[0] | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}

template <Processor P>
inline double float_at(const uint8_t* p) {
  const uint32_t bits = bits32<P>(p);
  if (P == Processor::kDec) {
    // VAX F (see Bytes::vax): the words swapped, then (1.m) x 2^(e-129).
    const uint32_t v = bits << 16 | bits >> 16;
    const int exponent = static_cast<int>((v >> 23) & 0xFF);
    if (exponent == 0) return v >> 31 ? std::nan("") : 0.0;
    const double m = std::ldexp(1.0 + static_cast<double>(v & 0x7FFFFF) / 8388608.0, exponent - 129);
    return v >> 31 ? -m : m;
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

template <Processor P>
inline int16_t int16_at(const uint8_t* p) {
  return static_cast<int16_t>(P == Processor::kMips ? (p[0] << 8) | p[1] : p[0] | (p[1] << 8));
}

struct Bytes {
  const uint8_t* data = nullptr;
  size_t size = 0;
  Processor processor = Processor::kIntel;

  // Whether [at, at + n) lies inside the file, without overflow.
  bool fits(uint64_t at, uint64_t n) const { return at <= size && n <= size - at; }

  uint8_t u8(size_t at) const { return data[at]; }
  int8_t i8(size_t at) const { return static_cast<int8_t>(data[at]); }

  uint16_t u16(size_t at) const {
    const unsigned a = data[at], b = data[at + 1];
    return static_cast<uint16_t>(processor == Processor::kMips ? (a << 8) | b : a | (b << 8));
  }
  int16_t i16(size_t at) const { return static_cast<int16_t>(u16(at)); }

  double f32(size_t at) const {
    if (processor == Processor::kDec) return vax(at);
    uint32_t bits = 0;
    if (processor == Processor::kMips) {
      bits = uint32_t{data[at]} << 24 | uint32_t{data[at + 1]} << 16 | uint32_t{data[at + 2]} << 8 | data[at + 3];
    } else {
      bits = data[at] | uint32_t{data[at + 1]} << 8 | uint32_t{data[at + 2]} << 16 | uint32_t{data[at + 3]} << 24;
    }
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }

 private:
  // VAX F: two little-endian 16-bit words, the first holding sign, 8-bit exponent (bias 128) and
  // the high mantissa bits; the value is 0.1m (binary) x 2^(e-128), so (1.m) x 2^(e-129).
  // Exponent 0 is zero (with the sign set, VAX's reserved operand: NaN here).
  double vax(size_t at) const {
    const uint32_t hi = data[at] | uint32_t{data[at + 1]} << 8;
    const uint32_t lo = data[at + 2] | uint32_t{data[at + 3]} << 8;
    const uint32_t bits = hi << 16 | lo;
    const int exponent = static_cast<int>((bits >> 23) & 0xFF);
    const bool negative = bits >> 31;
    if (exponent == 0) return negative ? std::nan("") : 0.0;
    const double m = 1.0 + static_cast<double>(bits & 0x7FFFFF) / 8388608.0;
    const double v = std::ldexp(m, exponent - 129);
    return negative ? -v : v;
  }
};

}  // namespace sixdof::c3d
