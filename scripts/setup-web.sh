#!/usr/bin/env bash
# Installs the web toolchain and builds the cached pieces the wasm build links against.
# Idempotent; the SDL2 wasm build (~10 min on 2 cores) runs once and is reused from
#   ${WEECBS_CACHE:-$HOME/.cache/weecbs}/sdl2-wasm
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
cache="${WEECBS_CACHE:-$HOME/.cache/weecbs}"
sdl_prefix="$cache/sdl2-wasm"

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

# 1. Packages: emscripten (3.1.6), chromium for the browser tests, node/npm for playwright-core,
#    GNU time for the benchmark (scripts/bench-web.sh).
packages=(emscripten chromium cmake make dpkg-dev fonts-dejavu-core nodejs npm python3 time)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# A node/npm not from Debian (e.g. preinstalled) is fine: skip the Debian ones then.
if command -v node >/dev/null && command -v npm >/dev/null; then
  filtered=(); for p in "${missing[@]}"; do [[ "$p" == nodejs || "$p" == npm ]] || filtered+=("$p"); done
  missing=("${filtered[@]}")
fi
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup-web: installing ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# 2. ImGui source (shared with the native build).
"$here/fetch-imgui-source.sh"

# 3. SDL2 for wasm, from Debian's source; -sUSE_SDL=2 would download a port.
if [ -f "$sdl_prefix/lib/libSDL2.a" ]; then
  echo "setup-web: SDL2 wasm cached at $sdl_prefix"
else
  sdl_src="$("$here/fetch-debian-source.sh" libsdl2)"
  build="$cache/sdl2-wasm-build"
  stage="$cache/.sdl2-wasm-stage"
  rm -rf "$build" "$stage"
  echo "setup-web: building SDL2 for wasm from $sdl_src (about 10 min on 2 cores)"
  start=$(date +%s)
  emcmake cmake -S "$sdl_src" -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DSDL_STATIC=ON -DSDL_SHARED=OFF -DSDL_TEST=OFF -DCMAKE_INSTALL_PREFIX="$stage"
  cmake --build "$build" -j"$(nproc)"
  cmake --install "$build"
  # Install to a stage, then rename: a half-built cache is never mistaken for a good one.
  rm -rf "$sdl_prefix"
  mv "$stage" "$sdl_prefix"
  rm -rf "$build"
  echo "setup-web: SDL2 wasm built in $(( $(date +%s) - start )) s -> $sdl_prefix"
fi

# 4. Browser test deps (playwright-core only; it never downloads a browser). Skipped when the
#    installed tree matches the lock file; WEECBS_SKIP_TEST_DEPS=1 skips it (scripts/web.sh).
web_tests="$root/tests/web"
if [ "${WEECBS_SKIP_TEST_DEPS:-0}" != 1 ] && [ -f "$web_tests/package.json" ]; then
  stamp="$web_tests/node_modules/.weecbs-lock"
  want="$(cat "$web_tests/package.json" "$web_tests/package-lock.json" 2>/dev/null | sha256sum | cut -d' ' -f1)"
  if [ -d "$web_tests/node_modules/playwright-core" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$want" ]; then
    echo "setup-web: tests/web/node_modules up to date"
  else
    if [ -f "$web_tests/package-lock.json" ]; then
      (cd "$web_tests" && npm ci --no-audit --no-fund)
    else
      (cd "$web_tests" && npm install --no-audit --no-fund)
    fi
    want="$(cat "$web_tests/package.json" "$web_tests/package-lock.json" 2>/dev/null | sha256sum | cut -d' ' -f1)"
    echo "$want" > "$stamp"
  fi
fi
echo "setup-web: done"
