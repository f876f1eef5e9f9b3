#!/usr/bin/env bash
# README command 2: install what is missing, build (warnings are errors) and run
# the whole test suite headless (GUI tests on the offscreen platform).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/setup.sh
bash .ci/build.sh dev
ctest --preset dev --label-exclude xcb
