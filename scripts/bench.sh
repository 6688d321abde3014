#!/usr/bin/env bash
# `npm run bench`: the reader natively against strtod, then in headless Chromium against
# PapaParse and d3-dsv; derived series against plain JS (Node and Chromium); events and cycles;
# force plates' per-contact figures beside their floor; joints against plain JS (Node); the % of
# cycle plot of 1,000 cycles against plain polylines; playback of the viewer against a plain
# three.js scene (bench/playback/); the C3D reader in wasm against the TSV reader on the same data
# and a plain JS DataView loop, beside the floor (bench/c3d/). Prints medians and ratios measured
# in the same run; never pass/fail.
# SIXDOF_BASELINE=REV also measures revision REV's reader against this tree's (bench/ab.mjs).
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p bench/out
file=bench/out/synthetic-6d-10-bodies-100MB.tsv
[[ -f $file ]] || build/native/sixdof synth -o "$file" --bodies 10 --mb 100
printf '\n=== Native: sixdof bench (%s)\n' "$file"
build/native/sixdof bench "$file" --runs "${SIXDOF_BENCH_RUNS:-7}"
printf '\n=== Fresh memory on this machine (bench/native/first-touch.c)\n'
cc -O2 -o bench/out/first-touch bench/native/first-touch.c && bench/out/first-touch
if [[ -n ${SIXDOF_BASELINE:-} ]]; then
  printf '\n=== A/B: %s against this tree (scripts/baseline.sh, bench/ab.mjs)\n' "$SIXDOF_BASELINE"
  node bench/ab.mjs "$(bash scripts/baseline.sh "$SIXDOF_BASELINE")"
fi
printf '\n=== Derived series: deriveSeries (C++ in wasm) against plain JS (bench/derive/)\n'
node --expose-gc bench/derive/node.mjs
node bench/derive/chromium.mjs
printf '\n=== Events and cycles: detectEvents, findCycles, normaliseCycles against plain JS (bench/events/)\n'
node bench/events/node.mjs
node bench/events/chromium.mjs
printf '\n=== Force plates: plateContacts for an hour of 4-plate data, beside its floor (bench/plates/)\n'
node bench/plates/node.mjs
node bench/plates/chromium.mjs
printf '\n=== Joints: segmentsFromMarkers and joint: SPECs (C++ in wasm) against plain JS (bench/joints/)\n'
node bench/joints/node.mjs
node bench/joints/chromium.mjs
printf '\n=== The %% of cycle plot: 1,000 cycles drawn, against plain polylines (bench/cycles/)\n'
node bench/cycles/chromium.mjs
printf '\n=== C3D: parseCapture of a float C3D against the TSV of the same data and a plain JS DataView loop, beside the floor (bench/c3d/)\n'
node --expose-gc bench/c3d/node.mjs
node bench/c3d/chromium.mjs
printf '\n=== Playback: the viewer against a plain three.js scene (bench/playback/)\n'
node bench/playback/run.mjs
if [[ -f bench/web/run.mjs ]]; then
  printf '\n=== Browser: headless Chromium\n'
  node bench/web/run.mjs "$@"
fi
