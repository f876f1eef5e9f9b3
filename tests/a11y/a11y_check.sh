#!/usr/bin/env bash
# The accessibility check of issue #15 (ctest test_a11y_xcb, label xcb: run
# under xvfb-run by .ci/run's "gui on xcb" stage). In a D-Bus session of its
# own it starts the AT-SPI bus, runs CrashSpeed on a copy of a case with
# QT_LINUX_ACCESSIBILITY_ALWAYS_ON=1 at 1440 × 900, and walks the window's
# accessibility tree (walk_tree.py): every control must have a name, and no
# name or description may carry HTML tags.
#   a11y_check.sh CRASHSPEED CASE.json [LANGUAGE]
# Needs at-spi2-core, python3-pyatspi and dbus (.ci/setup.sh).
set -euo pipefail
app="$1"
case_file="$2"
language="${3:-en}"
here="$(cd "$(dirname "$0")" && pwd)"

if [ -z "${DISPLAY:-}" ]; then
  echo "a11y_check: no DISPLAY; run it under xvfb-run (the xcb stage of .ci/run)" >&2
  exit 1
fi
for tool in dbus-run-session /usr/libexec/at-spi-bus-launcher; do
  if ! command -v "$tool" >/dev/null; then
    echo "a11y_check: $tool is missing (packages dbus, at-spi2-core: .ci/setup.sh)" >&2
    exit 1
  fi
done
if ! /usr/bin/python3 -c 'import pyatspi' 2>/dev/null; then
  echo "a11y_check: /usr/bin/python3 cannot import pyatspi (package python3-pyatspi: .ci/setup.sh)" >&2
  exit 1
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/config" "$work/data" "$work/run"
chmod 700 "$work/run"
cp "$case_file" "$work/case.json"  # opening leaves a lock file beside the case

export XDG_CONFIG_HOME="$work/config" XDG_DATA_HOME="$work/data" XDG_RUNTIME_DIR="$work/run"
export CRASHSPEED_A11Y_APP="$app" CRASHSPEED_A11Y_CASE="$work/case.json" CRASHSPEED_A11Y_LANG="$language"
export CRASHSPEED_A11Y_WALK="$here/walk_tree.py"
dbus-run-session -- bash -c '
  set -u
  /usr/libexec/at-spi-bus-launcher --launch-immediately &
  bus=$!
  QT_LINUX_ACCESSIBILITY_ALWAYS_ON=1 QT_QPA_PLATFORM=xcb \
    "$CRASHSPEED_A11Y_APP" --lang "$CRASHSPEED_A11Y_LANG" -qwindowgeometry 1440x900+0+0 "$CRASHSPEED_A11Y_CASE" &
  app=$!
  /usr/bin/python3 "$CRASHSPEED_A11Y_WALK" --pid "$app"
  status=$?
  kill "$app" 2>/dev/null
  wait "$app" 2>/dev/null
  kill "$bus" 2>/dev/null
  exit $status
'
