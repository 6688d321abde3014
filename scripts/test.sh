#!/usr/bin/env bash
# Every test: the C++ suite (natively, then under AddressSanitizer and UBSan), a bounded
# libFuzzer run, the JS API against the real wasm (Vitest), and the viewer in headless Chromium.
# scripts/bootstrap.sh has run first (npm test does that).
#
#   bash scripts/test.sh           everything (npm test)
#   bash scripts/test.sh --quick   the native C++ tests and Vitest only (npm run test:quick)
#
# The fuzzer runs on one core for a fixed time, so it runs beside the ASan tests, Vitest and the
# browser tests (which leave a core idle much of the time: one long test, waits on workers,
# servers and the browser); its output is printed at the end and its failure fails the run.
# Every step's wall and CPU seconds are printed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh
export NODE_PATH=/usr/share/nodejs

quick=0
[[ ${1:-} == --quick ]] && quick=1

step() { printf '\n=== %s\n' "$*"; }

# timed NAME CMD...: runs CMD, adds "NAME  wall s  cpu s" to the summary; CPU is the user+system
# time of CMD and the children it waited for (the summary's CPU column is what a busy machine
# changes least).
summary=()
times_file=$(mktemp)
timed() {
  local name=$1 t0 c0 status=0
  shift
  t0=$(date +%s.%N)
  cpu_now
  c0=$cpu
  "$@" || status=$?
  add_time "$name" "$t0" "$c0"
  return "$status"
}
# add_time NAME START CPU_AT_START [NOTE]: the summary line of a step that started then.
add_time() {
  cpu_now
  summary+=("$(awk -v n="$1" -v t0="$2" -v t1="$(date +%s.%N)" -v c0="$3" -v c1="$cpu" -v note="${4:-}" \
    'BEGIN { printf "  %-36s %7.1f s wall %7.1f s cpu %s", n, t1 - t0, c1 - c0, note }')")
}
# cpu: the user+system seconds of this shell's children so far (bash's `times`, second line).
# `times` runs in this shell: in a $(...) subshell it would count that subshell's children only.
cpu_now() {
  times >"$times_file"
  cpu=$(awk 'NR == 2 { for (i = 1; i <= 2; i++) { split($i, p, /[ms]/); s += p[1] * 60 + p[2] } print s }' "$times_file")
}
started=$(date +%s.%N)
load_before=$(uptime | sed 's/.*load/load/')
finish() {
  local status=$?
  printf '\n=== Times (before: %s; after: %s)\n' "$load_before" "$(uptime | sed 's/.*load/load/')"
  printf '%s\n' "${summary[@]}"
  awk -v t0="$started" -v t1="$(date +%s.%N)" 'BEGIN { printf "  %-36s %7.1f s wall\n", "all (after the bootstrap)", t1 - t0 }'
  rm -f "$times_file"
  return "$status"
}
trap finish EXIT

step "C++ tests (GoogleTest)"
timed "C++ tests" ctest --test-dir build/native --output-on-failure --parallel 2

if ((quick)); then
  step "JS API against the real wasm (Vitest)"
  timed "Vitest" npx vitest run
  exit 0
fi

# -O1 -g1: what AddressSanitizer recommends (reports keep their file:line stacks); the checks
# are the same as at -O2 -g, and the build takes well under half the CPU time. clang (installed
# for the fuzzer) compiles this build in about 60 % of g++'s CPU time (a test file: 9.2 s against
# 14.9 s), with the same sanitizer runtimes; a build/asan configured with another compiler is
# made again, since CMake keeps the compiler a build directory was first given.
asan_build() {
  if [[ -f build/asan/CMakeCache.txt ]] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++' build/asan/CMakeCache.txt; then
    rm -rf build/asan
  fi
  CC=clang CXX=clang++ cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DSIXDOF_SANITIZE=ON >/dev/null
  quiet_build build/asan --parallel 2 --target sixdof_tests sixdof
}
step "C++ tests under AddressSanitizer + UBSan"
timed "ASan+UBSan build" asan_build

# The fuzzer starts here and runs beside the ASan tests, Vitest and the browser tests: it needs one
# core for a fixed time, and the browser tests leave one idle at times (waits on the browser, the
# server, a worker).
step "Fuzzing the reader (${SIXDOF_FUZZ_SECONDS:-60} s, beside the ASan tests, Vitest and the browser tests; its output comes last)"
fuzz_log=$(mktemp)
fuzz_started=$(date +%s.%N)
bash scripts/fuzz.sh "${SIXDOF_FUZZ_SECONDS:-60}" >"$fuzz_log" 2>&1 &
fuzz_pid=$!
# The fuzzer is stopped if this script ends before it (a failure, Ctrl-C).
trap 'kill "$fuzz_pid" 2>/dev/null || true; finish' EXIT

ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  timed "ASan+UBSan tests" ctest --test-dir build/asan --output-on-failure --parallel 2

step "JS API against the real wasm (Vitest)"
vitest_status=0
timed "Vitest" npx vitest run || vitest_status=$?

step "The viewer in headless Chromium"
e2e_status=0
timed "browser (e2e: site build + tests)" node tests/e2e/run.mjs || e2e_status=$?

fuzz_status=0
cpu_now
fuzz_cpu=$cpu
wait "$fuzz_pid" || fuzz_status=$?
trap finish EXIT
add_time "fuzz build + run" "$fuzz_started" "$fuzz_cpu" "(beside the three above; wall from their start)"
step "Fuzzing: the fuzzer's output"
cat "$fuzz_log"
rm -f "$fuzz_log"
((vitest_status)) && echo "Vitest failed (exit $vitest_status)"
((e2e_status)) && echo "the browser tests failed (exit $e2e_status)"
((fuzz_status)) && echo "fuzzing failed (exit $fuzz_status)"
exit $((vitest_status || e2e_status || fuzz_status))
