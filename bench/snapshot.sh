#!/usr/bin/env bash
# Builds the solver of one commit apart from the work tree, for sweeps that run for hours while
# work goes on: `git archive` of COMMIT into DIR/src, a Release build of core/ only, the binary
# at DIR/weecbs and its commit in DIR/weecbs.commit (read by the bench and bench/reproduce.sh,
# so rows name that commit and a resumed sweep keeps to it).
#   bench/snapshot.sh [COMMIT] [DIR]      # default: HEAD, out/snapshot/<commit>
#   WEECBS_SOLVER=DIR/weecbs PROTOCOL=1 bench/reproduce.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
commit="$(git -C "$root" rev-parse "${1:-HEAD}^{commit}")"
dir="${2:-$root/out/snapshot/${commit:0:12}}"
if [ -x "$dir/weecbs" ] && [ "$(cat "$dir/weecbs.commit" 2>/dev/null)" = "$commit" ]; then
  echo "$dir/weecbs"; exit 0
fi
rm -rf "$dir/src" "$dir/build" && mkdir -p "$dir/src"
git -C "$root" archive "$commit" | tar -x -C "$dir/src"
cmake -S "$dir/src" -B "$dir/build" -DCMAKE_BUILD_TYPE=Release -DWEECBS_BUILD_VIEWER=OFF \
  -DWEECBS_BUILD_TESTS=OFF -DWEECBS_BUILD_BENCH=OFF > "$dir/cmake.log"
cmake --build "$dir/build" -j"${JOBS:-2}" --target weecbs > "$dir/build.log"
cp "$dir/build/core/weecbs" "$dir/.weecbs.tmp" && mv "$dir/.weecbs.tmp" "$dir/weecbs"
echo "$commit" > "$dir/.weecbs.commit.tmp" && mv "$dir/.weecbs.commit.tmp" "$dir/weecbs.commit"
echo "$dir/weecbs"
