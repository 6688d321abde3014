#!/usr/bin/env bash
# Installs what is missing and builds what is stale; does next to nothing when all is there.
# Called first by `npm start`, `npm test`, `npm run build` and `npm run bench`, so a fresh
# Debian 12 machine needs nothing but those commands (run as root, or with sudo).
#
#   scripts/bootstrap.sh          everything: the packages, npm install, native and wasm builds
#   scripts/bootstrap.sh --site   only what `vite build` needs: the site packages, npm install,
#                                 the wasm build (the hosted build, .github/workflows/pages.yml)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh
export NODE_PATH=/usr/share/nodejs  # Debian's emcc finds acorn only there

mode=all
case "${1:-}" in
  "") ;;
  --site) mode=site ;;
  *) echo "bootstrap: unknown option '$1' (the one option is --site)" >&2; exit 2 ;;
esac

# Debian packages, each as PURPOSE:PACKAGE. `site` marks what the wasm build and `vite build`
# need (the native build needs them too); --site installs only those. The one list of what the
# build needs: the hosted build's workflow installs through it (tests/web/bootstrap.test.js).
APT_PACKAGES=(
  site:cmake site:make                # both builds
  native:g++                          # the native reader, CLI and tests
  native:libgtest-dev native:nlohmann-json3-dev  # C++ tests
  site:libfast-float-dev              # number parsing (header-only)
  site:libeigen3-dev                  # the analysis (Eigen, header-only)
  site:emscripten                     # the WebAssembly build
  fuzz:clang fuzz:libclang-rt-14-dev  # libFuzzer and the sanitizers
  browser:chromium                    # browser tests and benchmarks
)
missing=()
for entry in "${APT_PACKAGES[@]}"; do
  purpose=${entry%%:*} p=${entry#*:}
  [[ $mode == all || $purpose == "$mode" ]] || continue
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "bootstrap: installing ${missing[*]}"
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

# npm packages, when node_modules is missing or older than the manifest.
stamp=node_modules/.package-lock.json
if [[ ! -f $stamp || package.json -nt $stamp || package-lock.json -nt $stamp ]]; then
  echo "bootstrap: npm install"
  npm install --no-audit --no-fund --loglevel=error
fi

# The native reader, CLI and tests (make does the staleness check).
if [[ $mode == all ]]; then
  if [[ ! -f build/native/CMakeCache.txt ]]; then
    cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  quiet_build build/native --parallel 2
  test -x build/native/sixdof
fi

# The WebAssembly reader, when older than its sources.
bash scripts/build-wasm.sh

# The demo capture the viewer opens on first visit (kept in git; remade if missing).
if [[ ! -f public/demo/gimbal-aircraft_6D.tsv ]]; then
  node scripts/make-demo.mjs
fi
