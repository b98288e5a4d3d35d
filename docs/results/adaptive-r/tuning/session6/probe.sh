#!/usr/bin/env bash
# Agent counts where EECBS (focal, w_h 1, w_so 2) needs >= 1 s of CPU: each map at a ladder of
# counts on the training scens 1-2 (random), one run at a time, CPU clock. One CSV row per run
# (the solver's --stats) in $out; the chosen count per map is the smallest whose median of the
# two scens is >= 1 s. Usage: probe.sh SOLVER BENCH_DIR OUT.csv
set -euo pipefail
solver=$1 data=$2 out=$3
probe() {  # map counts...
  local map=$1; shift
  for k in "$@"; do
    for s in 1 2; do
      "$solver" -m "$data/maps/$map.map" -a "$data/scen-random/$map-random-$s.scen" -k "$k" \
        --high-level eecbs --low-level focal -w 2 --wh 1 --clock cpu -t 60 --quiet --stats "$out" || true
    done
  done
}
probe empty-32-32 450 500 550
probe empty-48-48 700 800 900 1000
probe random-32-32-10 350 400 450
probe random-32-32-20 250 275 300 325 350
probe den312d 250 300 350
probe den520d 600 800 1000
probe ht_chantry 450 600 750
probe Paris_1_256 800 1000
