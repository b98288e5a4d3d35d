#!/bin/bash
# usage: tune.sh BIN LABEL RVALUES... ; prints map scen k label r status runtime hl ll
B=${WEECBS_BENCH_DIR:-/work/shared/mapf-bench}; BIN=$1; LABEL=$2; shift 2
declare -A K=( [empty-32-32]=450 [random-32-32-10]=350 [random-32-32-20]=250 [den312d]=200 [empty-48-48]=700 [ht_chantry]=450 [den520d]=400 [Paris_1_256]=700 )
for m in "${!K[@]}"; do for s in 1 2; do for r in "$@"; do echo "$m $s ${K[$m]} $r"; done; done; done | \
xargs -P2 -L1 bash -c 'out=$(timeout 60 '$BIN' -m '$B'/maps/$0.map -a '$B'/scen-random/$0-random-$1.scen -k $2 --low-level wf -w 2 --wh 8 --r $3 --clock cpu -t 20 2>&1 | tail -1); echo "$0 $1 $2 '$LABEL' $3 $out"'
