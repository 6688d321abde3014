#!/usr/bin/env bash
# Builds the WebAssembly reader, web/lib/wasm/sixdof.{mjs,wasm}, when it is older than its
# sources (cpp/**, CMakeLists.txt) or missing. --force rebuilds anyway.
set -euo pipefail
cd "$(dirname "$0")/.."

# Debian's emcc runs its JS optimizer with the system Node and finds acorn only here
# (otherwise: "Cannot find module 'acorn'").
export NODE_PATH=/usr/share/nodejs

# With SIMD128 and without (for browsers before wasm SIMD); web/lib/loader.js picks one.
outputs=(web/lib/wasm/sixdof.wasm web/lib/wasm/sixdof.mjs web/lib/wasm/sixdof-scalar.wasm web/lib/wasm/sixdof-scalar.mjs)

if [[ "${1:-}" != "--force" ]]; then
  stale=""
  for out in "${outputs[@]}"; do
    if [[ ! -f $out ]]; then
      stale="$out (missing)"
      break
    fi
    stale=$(find cpp CMakeLists.txt -newer "$out" -type f -print -quit)
    [[ -n $stale ]] && break
  done
  if [[ -z $stale ]]; then
    echo "build-wasm: web/lib/wasm/ is up to date"
    exit 0
  fi
  echo "build-wasm: $stale changed, rebuilding"
fi

# fast_float is header-only in /usr/include, which the Emscripten toolchain does not search (its
# find root is the Emscripten sysroot), and -I/usr/include would put glibc's headers before the
# sysroot's. Give CMake a directory that holds fast_float and nothing else.
deps=build/wasm/include
mkdir -p "$deps"
ln -sfn /usr/include/fast_float "$deps/fast_float"
# Eigen (header-only, Debian: libeigen3-dev) for the analysis library, the same way.
ln -sfn /usr/include/eigen3/Eigen "$deps/Eigen"

emcmake cmake -S . -B build/wasm -DCMAKE_BUILD_TYPE=Release \
  -DFAST_FLOAT_INCLUDE_DIR="$PWD/$deps" -DSIXDOF_EIGEN_INCLUDE_DIR="$PWD/$deps" -DSIXDOF_TESTS=OFF
# As many compilers as cores: a bare --parallel starts one per source file (15 on 2 cores).
cmake --build build/wasm --parallel "$(nproc)"
touch "${outputs[@]}" # cmake may find nothing to relink; the outputs are now as new as the sources
ls -l "${outputs[@]}"
