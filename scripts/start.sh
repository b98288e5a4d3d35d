#!/usr/bin/env bash
# The README's first command: installs what is needed, builds, and opens the viewer on a
# bundled instance (or on the file / flags given, e.g. scripts/start.sh maps/corridor-swap.scen).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
viewer="${WEECBS_BUILD_DIR:-$root/build}/viewer/weecbs-viewer"
if [ "$#" -eq 0 ]; then set -- "$root/maps/corridor-swap.scen"; fi
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "start: no display; run the viewer under Xvfb, e.g. xvfb-run -a $viewer $*" >&2
  echo "start: or open it in a browser: bash scripts/web.sh (serves http://127.0.0.1:8000/)" >&2
  exit 0
fi
exec "$viewer" "$@"
