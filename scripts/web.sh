#!/usr/bin/env bash
# Usage: web.sh [--port N]   (default 8000; 0 = any free port)
# The one command for the browser viewer: installs the web toolchain and builds the cached
# SDL2 for wasm the first time (scripts/setup-web.sh, ~10 min once), builds the page into
# build-web/site (scripts/build-web.sh, seconds when little changed), and serves it on
# http://127.0.0.1:PORT/ only (scripts/serve-web.py) until Ctrl-C.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
WEECBS_SKIP_TEST_DEPS=1 "$here/setup-web.sh"
"$here/build-web.sh"
exec python3 "$here/serve-web.py" "$@"
