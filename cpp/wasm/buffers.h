// Buffers in the wasm heap for JS to fill (js_analysis.cpp, js_events.cpp): allocated unzeroed,
// seen from JS as typed-array views, sized by counts JS passes as numbers.
#pragma once

#include <emscripten/val.h>

#include <cstddef>
#include <new>

#include "sixdof/array.h"

namespace sixdof::wasm {

// Buffers of n elements, not zeroed: JS overwrites every element.
template <typename T>
void allocate(Array<T>* a, size_t n) {
  *a = Array<T>();
  if (!a->try_reserve(n)) throw std::bad_alloc();
  a->set_size(n);
}

template <typename T>
emscripten::val view(const Array<T>& a) {
  return emscripten::val(emscripten::typed_memory_view(a.size(), a.data()));
}

// A count from JS: 0 for NaN or negative, at most `limit`.
inline size_t count_of(double v, size_t limit) {
  if (!(v > 0)) return 0;
  if (v >= static_cast<double>(limit)) return limit;
  return static_cast<size_t>(v);
}

}  // namespace sixdof::wasm
