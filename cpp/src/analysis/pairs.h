// Two doubles as one value (GCC/Clang vector types: SSE2 natively, wasm SIMD128 where built with
// -msimd128, else two scalars), for loops that do the same to two frames at once. Each lane gets
// the IEEE operations of the one-frame code in the same order, so the same bits.
#pragma once

#include <cstdint>
#include <cstring>

namespace sixdof::analysis {

typedef double F2 __attribute__((vector_size(16)));
using M2 = decltype(F2{} < F2{});  // lanes all ones (true) or zero

inline bool all(M2 m) { return m[0] && m[1]; }

inline F2 load2(const double* p) {
  F2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store2(double* p, F2 v) { std::memcpy(p, &v, sizeof v); }

// a in the lanes where m is true, else b (bit for bit).
inline F2 select2(M2 m, F2 a, F2 b) { return (F2)(((M2)a & m) | ((M2)b & ~m)); }

// finite_or_nan of each lane: v where v - v is 0, else the quiet NaN.
inline F2 finite_or_nan2(F2 v) {
  const M2 nan = M2{INT64_C(0x7ff8000000000000), INT64_C(0x7ff8000000000000)};
  return select2((v - v) == 0, v, (F2)nan);
}

}  // namespace sixdof::analysis
