#!/usr/bin/env bash
# Usage: bench-web.sh [--variants] [bench.mjs options: --repeats N --skip-solver --skip-load
#                     --skip-trace --trace FILE.json]
# The web viewer's speed, as markdown tables on stdout (tests/web/bench.mjs):
#   solver CPU and wall time in the page (the page's own wasm) vs the native CLI on MovingAI
#   instances; page load time; frame times with a large trace (~100k CT nodes, ~1M pops,
#   written once with the native CLI into build-web-bench/) opened through the file picker.
# --variants also builds the CLI for node with other compile flags (build-web-bench/<variant>,
# a few minutes each) and times the same instances there: -O3 vs -O2, and wasm exceptions
# (the page's) vs JS-emulated exceptions vs no exception catching (emcc's default).
# Needs: build/core/weecbs (native build), build-web/site (scripts/build-web.sh), and the
# MovingAI data (WEECBS_BENCH_DIR or ../shared/mapf-bench).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${WEECBS_WEB_BENCH_DIR:-$root/build-web-bench}"
native="${WEECBS_BUILD_DIR:-$root/build}/core/weecbs"
variants=0
args=()
for a in "$@"; do
  if [ "$a" = --variants ]; then variants=1; else args+=("$a"); fi
done
[ -x "$native" ] || { echo "bench-web: $native not built (cmake --build build)" >&2; exit 1; }
[ -f "$root/build-web/site/index.html" ] || { echo "bench-web: no site: run scripts/build-web.sh" >&2; exit 1; }
mkdir -p "$out"

cd "$root/tests/web"
node bench.mjs --native "$native" --out "$out" "${args[@]}"

if [ "$variants" = 1 ]; then
  export NODE_PATH=/usr/share/nodejs
  declare -A flags=(
    [O3-wasm-eh]="-O3 -DNDEBUG -fwasm-exceptions"
    [O2-wasm-eh]="-O2 -DNDEBUG -fwasm-exceptions"
    [O3-js-eh]="-O3 -DNDEBUG -fexceptions"
    [O3-no-catch]="-O3 -DNDEBUG"
  )
  for v in O3-wasm-eh O2-wasm-eh O3-js-eh O3-no-catch; do
    b="$out/$v"
    if [ ! -f "$b/weecbs-cli.wasm" ]; then
      echo "bench-web: building the CLI for node with ${flags[$v]} in $b" >&2
      # build type None: only these flags (weecbs_flags adds -O3 for Release only)
      emcmake cmake -S "$root/tests/web/wasm-bench" -B "$b" -DCMAKE_BUILD_TYPE=None \
        -DCMAKE_CXX_FLAGS="${flags[$v]}" -DCMAKE_C_FLAGS="${flags[$v]}" \
        -DCMAKE_EXE_LINKER_FLAGS="${flags[$v]}" >/dev/null
      cmake --build "$b" --target weecbs-cli -j2 >/dev/null
    fi
  done
  node bench-variants.mjs --native "$native" --out "$out" O3-wasm-eh O2-wasm-eh O3-js-eh O3-no-catch
fi
