#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, fuzz preset), replays the seed corpora,
# then runs each target for a short while (FUZZ_SECONDS, default 20).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-20}"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
ctest --preset fuzz
for target in fuzz_value_parse fuzz_csv fuzz_evaluate fuzz_montecarlo fuzz_case_file; do
  corpus=build/fuzz/run-corpus/$target
  mkdir -p "$corpus"
  # A target's own dictionary when it has one (tests/fuzz/TARGET.dict).
  dict=tests/fuzz/crashspeed.dict
  [ -f "tests/fuzz/$target.dict" ] && dict="tests/fuzz/$target.dict"
  echo "--- $target for ${seconds} s"
  build/fuzz/tests/fuzz/$target -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -close_fd_mask=2 -print_final_stats=1 -dict="$dict" \
    -artifact_prefix=build/fuzz/$target- "$corpus" tests/fuzz/corpus/$target 2>&1 |
    grep -E 'stat::number_of_executed_units|stat::average_exec_per_sec|ERROR|SUMMARY|Done' || true
  if ls build/fuzz/$target-* >/dev/null 2>&1; then
    echo "$target found a failing input:" build/fuzz/$target-*
    exit 1
  fi
done
