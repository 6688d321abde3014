#!/usr/bin/env bash
# Runs the libFuzzer targets for N seconds in all (default 60): the TSV reader for half, seeded
# with every fixture, then the C3D reader (tests/fuzz/c3d_fuzz.cpp, with tests/fuzz/c3d.dict,
# seeded with tests/data/c3d) and the analysis (tests/fuzz/analysis_fuzz.cpp) for a quarter each.
# --only=reader|c3d|analysis gives all the time to one of them.
# `npm run fuzz` runs them for 10 minutes with --grow. New crashes are written to
# tests/fuzz/crashes/; turn each into a fixture in tests/data/malformed and a regression test.
#
# The corpus: each target starts from its kept corpus, tests/fuzz/corpus/<target>/ (in git), and
# fuzzes in a scratch copy, build/fuzz/work/<target>/, so a run leaves the tree clean and later
# local runs start from what earlier ones found. --grow then merges (-merge=1) what the run found
# into the kept corpus: `git status` shows the inputs that reach new code, to commit.
#
#   scripts/fuzz.sh [SECONDS] [--grow] [--only=TARGET]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh
seconds=60
grow=0
only=
for arg in "$@"; do
  case $arg in
    --grow) grow=1 ;;
    --only=reader | --only=c3d | --only=analysis) only=${arg#--only=} ;;
    *[!0-9]* | "") echo "fuzz: unknown argument '$arg' (scripts/fuzz.sh [SECONDS] [--grow] [--only=reader|c3d|analysis])" >&2; exit 2 ;;
    *) seconds=$arg ;;
  esac
done
quarter=$(( seconds / 4 > 0 ? seconds / 4 : 1 ))
analysis_seconds=$quarter
c3d_seconds=$quarter
reader_seconds=$(( seconds - 2 * quarter > 0 ? seconds - 2 * quarter : 1 ))
case $only in
  reader) analysis_seconds=0 c3d_seconds=0 reader_seconds=$seconds ;;
  c3d) analysis_seconds=0 reader_seconds=0 c3d_seconds=$seconds ;;
  analysis) reader_seconds=0 c3d_seconds=0 analysis_seconds=$seconds ;;
esac
# -O1 -g1, as the ASan tests' build (scripts/test.sh): file:line stacks in a crash's report, and
# the build (which runs beside the ASan tests in npm test) in less CPU than -O2 -g.
if [[ ! -f build/fuzz/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DSIXDOF_FUZZ=ON -DSIXDOF_TESTS=OFF >/dev/null
fi
targets=()
if ((reader_seconds > 0)); then targets+=(sixdof_fuzz); fi
if ((c3d_seconds > 0)); then targets+=(sixdof_c3d_fuzz); fi
if ((analysis_seconds > 0)); then targets+=(sixdof_analysis_fuzz); fi
quiet_build build/fuzz --parallel "${FUZZ_JOBS:-2}" --target "${targets[@]}"

# The reader's seeds: every fixture, prefixed with two chunk-size seed bytes.
seeds=build/fuzz/seeds/reader
mkdir -p "$seeds" tests/fuzz/crashes
for f in tests/data/fixtures/*.tsv tests/data/malformed/* tests/data/samples/*.tsv tests/data/measurement/*.tsv; do
  [[ -f $f ]] || continue
  case $f in *.md|*.json) continue ;; esac
  out="$seeds/seed-$(basename "$f")"
  [[ -f $out ]] || { printf '\x07\x00'; head -c 65536 "$f"; } > "$out"
done
# The C3D reader's seeds: every C3D of the tests, its first 64 KiB (the header, the parameters
# and the first frames).
c3d_seeds=build/fuzz/seeds/c3d
mkdir -p "$c3d_seeds"
for f in tests/data/c3d/*/*.c3d tests/data/c3d/*/*.C3D; do
  [[ -f $f ]] || continue
  out="$c3d_seeds/seed-$(basename "$(dirname "$f")")-$(basename "$f")"
  [[ -f $out ]] || head -c 65536 "$f" > "$out"
done

# scratch TARGET: build/fuzz/work/TARGET, holding the kept corpus and what earlier runs found
# (libFuzzer names an input by the SHA-1 of its bytes, so a copy over one is the same file).
scratch() {
  mkdir -p "tests/fuzz/corpus/$1" "build/fuzz/work/$1"
  cp -r "tests/fuzz/corpus/$1/." "build/fuzz/work/$1/"
}

# grow FUZZER MAX_LEN TARGET DIRS...: merges into tests/fuzz/corpus/TARGET the inputs of DIRS that
# reach code the kept corpus does not, each at most MAX_LEN bytes.
grow() {
  local fuzzer=$1 max_len=$2 kept=tests/fuzz/corpus/$3 before
  shift 3
  before=$(find "$kept" -type f | wc -l)
  "$fuzzer" -merge=1 -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 "$kept" "$@" >build/fuzz/merge-$(basename "$kept").log 2>&1
  echo "fuzz: tests/fuzz/corpus/$(basename "$kept"): $before -> $(find "$kept" -type f | wc -l) inputs, $(du -sh --apparent-size "$kept" | cut -f1)"
}

log=build/fuzz/last-run.log
status=0
if ((reader_seconds > 0)); then
  scratch reader
  reader_work=build/fuzz/work/reader
  ./build/fuzz/sixdof_fuzz "$reader_work" "$seeds" -max_total_time="$reader_seconds" -max_len=65536 -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix=tests/fuzz/crashes/ -print_final_stats=1 >"$log" 2>&1 || status=$?
  grep -E '^(#[0-9]+.*(INITED|DONE)|stat::number_of_executed_units|stat::peak_rss|SUMMARY|artifact_prefix)' "$log" || true
  if [[ $status -ne 0 ]]; then
    grep -E '^==[0-9]+==ERROR|^    #[0-9] ' "$log" | head -20 || true
    echo "fuzz: the fuzzer found a failure (exit $status); see tests/fuzz/crashes/ and $log"
    exit 1
  fi
fi
if ((c3d_seconds > 0)); then
  scratch c3d
  c3d_work=build/fuzz/work/c3d
  ./build/fuzz/sixdof_c3d_fuzz "$c3d_work" "$c3d_seeds" -dict=tests/fuzz/c3d.dict -max_total_time="$c3d_seconds" \
    -max_len=65536 -timeout=10 -rss_limit_mb=2048 -artifact_prefix=tests/fuzz/crashes/c3d- -print_final_stats=1 \
    >"$log" 2>&1 || status=$?
  grep -E '^(#[0-9]+.*(INITED|DONE)|stat::number_of_executed_units|stat::peak_rss|SUMMARY)' "$log" || true
  if [[ $status -ne 0 ]]; then
    grep -E '^==[0-9]+==ERROR|^    #[0-9] ' "$log" | head -20 || true
    echo "fuzz: the C3D fuzzer found a failure (exit $status); see tests/fuzz/crashes/ and $log"
    exit 1
  fi
fi
if ((analysis_seconds > 0)); then
  scratch analysis
  analysis_work=build/fuzz/work/analysis
  ./build/fuzz/sixdof_analysis_fuzz "$analysis_work" -max_total_time="$analysis_seconds" -max_len=4096 \
    -timeout=10 -rss_limit_mb=2048 -artifact_prefix=tests/fuzz/crashes/analysis- -print_final_stats=1 >"$log" 2>&1 || status=$?
  grep -E '^(#[0-9]+.*(INITED|DONE)|stat::number_of_executed_units|SUMMARY)' "$log" || true
  if [[ $status -ne 0 ]]; then
    grep -E '^==[0-9]+==ERROR|^    #[0-9] ' "$log" | head -20 || true
    echo "fuzz: the analysis fuzzer found a failure (exit $status); see tests/fuzz/crashes/ and $log"
    exit 1
  fi
fi
echo "fuzz: no crash in $seconds s (reader $reader_seconds s, C3D $c3d_seconds s, analysis $analysis_seconds s)"
if ((grow)); then
  if ((reader_seconds > 0)); then grow ./build/fuzz/sixdof_fuzz 65536 reader "$reader_work" "$seeds"; fi
  # The C3D corpus keeps inputs of at most 4 KiB: 309 inputs, 814 KB, reaching 2285 of the 2465
  # edges the 4.1 MB of inputs up to 64 KiB reach (its seeds, the sample files' heads, are 64 KiB).
  if ((c3d_seconds > 0)); then grow ./build/fuzz/sixdof_c3d_fuzz 4096 c3d "$c3d_work" "$c3d_seeds"; fi
  if ((analysis_seconds > 0)); then grow ./build/fuzz/sixdof_analysis_fuzz 4096 analysis "$analysis_work"; fi
fi
