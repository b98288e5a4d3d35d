#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan, -DWEECBS_FUZZ=ON) into build-fuzz/ and
# runs each for SECONDS (default 60), one after the other, then prints executions and coverage.
#
#   scripts/fuzz.sh [SECONDS] [target...]      targets: map scen trace args paths (default all)
#
# Environment: WEECBS_FUZZ_BUILD_DIR (default build-fuzz), FUZZ_RSS_MB (2048), FUZZ_TIMEOUT (10 s
# per input), FUZZ_ARGS (extra libFuzzer flags), FUZZ_CPU=1: SECONDS are CPU seconds (on a
# shared machine the target runs again until its CPU time adds up). New corpus entries go to build-fuzz/corpus/<t>/
# (kept between runs), crashes to build-fuzz/artifacts/<t>/. A crashing input belongs in
# tests/fuzz/regressions/<t>/ once fixed (docs/hardening.md). Exit 1 if any target crashed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${WEECBS_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${1:-60}"
[ $# -gt 0 ] && shift
all_targets=(map scen trace args paths)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  case " ${all_targets[*]} " in *" $t "*) ;; *) echo "fuzz: unknown target '$t' (${all_targets[*]})" >&2; exit 2 ;; esac
done
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS] [target...]" >&2
  exit 2
fi

# clang-14 and its runtimes (libFuzzer, ASan, UBSan, LSan) are Debian packages.
need=()
command -v clang++-14 >/dev/null || need+=(clang-14)
[ -e /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a ] || ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-*.a >/dev/null 2>&1 || need+=(libclang-rt-14-dev)
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "fuzz: installing ${need[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${need[@]}"
fi

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DWEECBS_FUZZ=ON -DWEECBS_BUILD_VIEWER=OFF -DWEECBS_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"${WEECBS_JOBS:-2}" --target $(printf 'weecbs-fuzz-%s ' "${targets[@]}")

max_len() { case "$1" in trace) echo 16384 ;; map) echo 8192 ;; *) echo 4096 ;; esac; }

summary=()
failed=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  log="$build/logs/$t.log"
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  echo "fuzz: $t for ${seconds}s$([ "${FUZZ_CPU:-0}" = 1 ] && echo " of CPU") (log $log)"
  : >"$log"
  rc=0 execs=0 cpu=0 round=0 left="$seconds"
  while :; do
    round=$((round + 1))
    # First folder: where new inputs go; the seeds and regressions are read only.
    /usr/bin/time -f "cpu_user_s=%U cpu_sys_s=%S wall_s=%e max_rss_kb=%M" \
      "$build/tests/fuzz/weecbs-fuzz-$t" "$corpus" "$root/tests/fuzz/corpus/$t" "$root/tests/fuzz/regressions/$t" \
      -dict="$root/tests/fuzz/dict/$t.dict" -max_total_time="$left" -rss_limit_mb="${FUZZ_RSS_MB:-2048}" \
      -timeout="${FUZZ_TIMEOUT:-10}" -max_len="$(max_len "$t")" -print_final_stats=1 \
      -artifact_prefix="$artifacts/" ${FUZZ_ARGS:-} >"$log.round" 2>&1 || rc=$?
    cat "$log.round" >>"$log"
    e=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log.round" | tail -1)
    c=$(sed -n 's/^cpu_user_s=\([0-9.]*\) cpu_sys_s=\([0-9.]*\).*/\1 \2/p' "$log.round" | tail -1)
    execs=$((execs + ${e:-0}))
    cpu=$(awk -v a="$cpu" -v b="${c:-0 0}" 'BEGIN { split(b, x, " "); printf "%.1f", a + x[1] + x[2] }')
    [ "$rc" -ne 0 ] && break
    [ "${FUZZ_CPU:-0}" = 1 ] || break
    left=$(awk -v s="$seconds" -v c="$cpu" 'BEGIN { l = s - c; printf "%d", l < 1 ? 0 : l + 1 }')
    [ "$left" -gt 0 ] || break
  done
  rm -f "$log.round"
  last=$(grep -aE '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9A-Za-z]*\).*/\1/p' <<<"$last")
  status="ok ($round run(s))"
  if [ "$rc" -ne 0 ]; then
    status="CRASH (exit $rc; see $log and $artifacts)"
    failed=1
  fi
  summary+=("$(printf '%-6s execs=%-10s cov=%-5s ft=%-6s corpus=%-12s cpu_s=%-7s %s' "$t" "$execs" "${cov:-?}" "${ft:-?}" "${corp:-?}" "$cpu" "$status")")
done
echo
echo "fuzz summary (${seconds}s$([ "${FUZZ_CPU:-0}" = 1 ] && echo " of CPU") per target):"
printf '  %s\n' "${summary[@]}"
exit "$failed"
