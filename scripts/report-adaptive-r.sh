#!/usr/bin/env bash
# Rebuilds docs/results/adaptive-r/README.md and its plots (issue 18) from the committed run CSVs
# in docs/results/adaptive-r/runs/: every sweep, the repeats (`--repeats`: per run, the run of
# median time of three) and the pooled verdicts (`--pool`). Needs only python3 with matplotlib.
#   scripts/report-adaptive-r.sh [--no-plots]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
runs="$root/docs/results/adaptive-r/runs"
main=(check lowwso-check heldout lowwso-heldout heldout2 heldout3 heldout2b heldout4 lowwso-heldout2
      heldout5 scens3-10 lowwso-heldout3 pool2 lowwso-seeds-a lowwso-seeds-b lowwso-restart even even-small lowwso-even
      even2 lowwso-even2 counts lowwso-counts fresh lowwso-fresh fresh2 lowwso-fresh2 fresh3 lowwso-fresh3)
reps=(check heldout3 heldout2b heldout4 heldout5 scens3-10 pool2 even)
csvs=() repeats=()
for s in "${main[@]}"; do
  f="$runs/adaptive-r-$s.csv"
  if [ -f "$f" ]; then csvs+=("$f"); else echo "report-adaptive-r: $f missing: left out" >&2; fi
done
for s in "${reps[@]}"; do
  for k in 2 3; do
    f="$runs/adaptive-r-$s-rep$k.csv"
    [ -f "$f" ] && repeats+=("$f")
  done
done
have() { for s in "$@"; do [ -f "$runs/adaptive-r-$s.csv" ] || return 1; done; }
pools=()
# The rule of 2026-12-22 at w_so 2: every scen but the training scens 1-2 (the verdict), and the
# sets no run of any rule had used before (the clean ones).
if have scens3-10 heldout2b heldout3 heldout4 heldout5; then
  pools+=(--pool "the rule of 2026-12-22 at w_so 2, scens 3-25 (all but the training scens)=adaptive-r-scens3-10,adaptive-r-heldout2b,adaptive-r-heldout3,adaptive-r-heldout4,adaptive-r-heldout5")
fi
if have heldout3 heldout4 heldout5; then
  pools+=(--pool "the rule of 2026-12-22 at w_so 2, the clean held-out scens 15-25=adaptive-r-heldout3,adaptive-r-heldout4,adaptive-r-heldout5")
fi
# Below w_so 2 the rule is 7efb0aa's in every one of these.
if have lowwso-check lowwso-heldout lowwso-heldout2 lowwso-heldout3; then
  pools+=(--pool "below w_so 2, every held-out set=adaptive-r-lowwso-check,adaptive-r-lowwso-heldout,adaptive-r-lowwso-heldout2,adaptive-r-lowwso-heldout3")
fi
# The same instances with f4ddc67 at seeds 0-2, EECBS and adaptive: the low-w_so verdict
# (declared in bench/sweeps/adaptive-r-lowwso-seeds-a.toml before the runs).
if have lowwso-seeds-a lowwso-seeds-b; then
  pools+=(--pool "below w_so 2 at seeds 0-2, every held-out set's instances (f4ddc67)=adaptive-r-lowwso-seeds-a,adaptive-r-lowwso-seeds-b")
fi
# The rule of d8883d3 on every even scen but the count-choosing scens 1-2 (3-14 seen by session
# 11's tuning after its verdict; 15-25 clean).
if have even even2; then
  pools+=(--pool "the rule of d8883d3 at w_so 2, even scens 3-25=adaptive-r-even,adaptive-r-even2")
fi
if have lowwso-even lowwso-even2; then
  pools+=(--pool "the rule of d8883d3 below w_so 2, even scens 3-25=adaptive-r-lowwso-even,adaptive-r-lowwso-even2")
fi
# The wait at w_so 2 (b1e0d48's rule there, 4266408's the same) on every fresh scen.
if have fresh fresh2; then
  pools+=(--pool "the wait at w_so 2 (b1e0d48, 4266408), fresh scens 1-10=adaptive-r-fresh,adaptive-r-fresh2")
fi
exec "$root/bench/bench" report "${csvs[@]}" ${repeats:+--repeats "${repeats[@]}"} "${pools[@]}" \
  --out "$root/docs/results/adaptive-r" --preamble "$root/docs/results/adaptive-r/preamble.md" --title "Adaptive r" "$@"
