#!/usr/bin/env bash
# The benchmarks of issue #5 in one command (prints figures, asserts nothing).
# Each figure is printed beside its target and, where there is one, a
# reference measured in the same run:
#   1. bench_core: core evaluations per second on one core (throw-searle
#      >= 1e7, throw-flight-searle >= 1e6) against eq. (34) written inline,
#      the band search and Monte Carlo in process;
#   2. bench_cli.sh: batch throw-searle on 1,000,000 rows against awk
#      (>= 3x faster), eval --mc 1000000 end to end (<= 0.3 s on 2 cores);
#   3. bench_ui: keystroke to updated results and start-up against a bare Qt
#      window (offscreen platform; skipped with a message when the GUI is not
#      built).
# Usage: tests/bench/run.sh [build-dir]      (default: build/dev)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build="${1:-build/dev}"
if [[ ! -x "$build/tests/bench_core" || ! -x "$build/app/crashspeed-cli" ]]; then
    echo "run.sh: $build has no tests/bench_core or app/crashspeed-cli; build it first" \
         "(cmake --preset dev && cmake --build --preset dev)" >&2
    exit 2
fi

echo "== core (bench_core)"
"$build/tests/bench_core"
echo
echo "== command line (bench_cli.sh)"
bash "$here/bench_cli.sh" "$build/app/crashspeed-cli"
echo
echo "== desktop application (bench_ui)"
if [[ -x "$build/tests/bench_ui" ]]; then
    QT_QPA_PLATFORM="${QT_QPA_PLATFORM:-offscreen}" "$build/tests/bench_ui"
else
    echo "skipped: $build/tests/bench_ui is not built (configured with CRASHSPEED_BUILD_GUI=OFF?)"
fi
