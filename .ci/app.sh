#!/usr/bin/env bash
# README command 1: install what is missing, build, and start CrashSpeed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/setup.sh
bash .ci/build.sh release
app=build/release/app/crashspeed
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "No display: starting CrashSpeed under Xvfb, where it cannot be seen." >&2
  echo "Run this from a desktop session (or set DISPLAY) to use the window." >&2
  exec xvfb-run -a -s '-screen 0 1280x800x24' "$app" "$@"
fi
exec "$app" "$@"
