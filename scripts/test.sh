#!/usr/bin/env bash
# The README's test command: installs what is needed, builds, runs every test with ctest.
# Two builds: build/ (Release, everything) runs the whole suite; build-asan/ (ASan + UBSan,
# no viewer) runs the core, CLI and fuzz-regression tests again under the sanitizers
# (docs/hardening.md). WEECBS_SKIP_SANITIZE=1 skips the second build. Before them the web
# page is built (build-web/site) so the browser tests run too; WEECBS_SKIP_WEB=1 skips that.
# Arguments go to both ctest runs (e.g. -R trace).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
# The web page first, so build/'s configure finds build-web/site and registers the browser
# tests (web.*): the toolchain and the cached SDL2 for wasm (setup-web.sh: ~10 min once on a
# fresh machine, seconds after), then the page (build-web.sh). WEECBS_SKIP_WEB=1 skips both
# (the browser tests then run against an older site if one exists, else are not registered).
if [ "${WEECBS_SKIP_WEB:-0}" != 1 ]; then
  # A toolchain that cannot be installed here (no network to apt or npm) skips the browser
  # tests loudly instead of failing the native suite; a page that does not build fails.
  if "$root/scripts/setup-web.sh"; then
    "$root/scripts/build-web.sh"
  else
    echo "test: WARNING: setup-web.sh failed: the browser tests (web.*) are NOT run" >&2
  fi
fi
"$root/scripts/build.sh"
rc=0
(cd "${WEECBS_BUILD_DIR:-$root/build}" && ctest --output-on-failure -j"$(nproc)" "$@") || rc=$?

if [ "${WEECBS_SKIP_SANITIZE:-0}" != 1 ]; then
  asan="${WEECBS_ASAN_BUILD_DIR:-$root/build-asan}"
  echo "test: sanitizer build (ASan + UBSan) in $asan"
  WEECBS_BUILD_DIR="$asan" CMAKE_BUILD_TYPE=RelWithDebInfo "$root/scripts/build.sh" \
    -DWEECBS_SANITIZE=ON -DWEECBS_BUILD_VIEWER=OFF -DWEECBS_BUILD_BENCH=OFF
  # Wall-clock limit tests (label timing) are skipped: the sanitizers change every timing.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  (cd "$asan" && ctest --output-on-failure -j"$(nproc)" -R '^(core|fuzz)\.' -LE timing "$@") || rc=$?
fi
exit "$rc"
