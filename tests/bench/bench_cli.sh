#!/usr/bin/env bash
# Benchmark (prints figures, asserts nothing): crashspeed-cli against
# references measured in the same run.
#   1. batch throw-searle on a 1,000,000-row CSV, against an awk one-liner
#      computing the same formulas (eqs. (34), (30), (24)) on the same file;
#   2. eval throw-reconstruction --mc 1000000 with six uncertain inputs.
# Usage: tests/bench/bench_cli.sh [path/to/crashspeed-cli]
set -euo pipefail
cli="${1:-build/dev/app/crashspeed-cli}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rows=1000000
awk -v n=$rows 'BEGIN { print "mu,sp"; for (i = 0; i < n; i++) printf "%.4f,%.3f\n", 0.4 + (i % 400) / 1000, 10 + (i % 2000) / 100 }' > "$work/in.csv"

seconds() { local start end; start=$(date +%s.%N); "$@" > /dev/null; end=$(date +%s.%N); awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'; }

t_cli=$(seconds "$cli" batch throw-searle --in "$work/in.csv" --out "$work/out.csv")
# The same outputs of throw-searle by awk (defaults mc 1460, mp 80, eta 0.9, s0 2, h 1, p 8 %, g 9.81).
awk_program='BEGIN { FS = ","; OFS = ","; g = 9.81; p = 0.08; s0 = 2; h = 1; f = (1 + 80 / 1460) / 0.9 * 3.6 }
NR == 1 { print "mu,sp,theta_min,v0_min,vc0_min,v0_max,vc0_max"; next }
{ mu = $1; sp = $2; d = sp - s0 - mu * h; q = sqrt(1 + p * p)
  vmin = sqrt(2 * g * (mu + p) * d / ((1 + mu * mu) * q)); vmax = sqrt(2 * g * (mu + p) / q * d)
  printf "%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g\n", $1, $2, atan2(mu, 1) * 180 / 3.141592653589793, vmin * 3.6, vmin * f, vmax * 3.6, vmax * f }'
t_awk=$(seconds awk "$awk_program" "$work/in.csv")
echo "batch throw-searle, $rows rows: crashspeed-cli ${t_cli} s, awk ${t_awk} s, awk/cli = $(awk -v a="$t_awk" -v c="$t_cli" 'BEGIN { printf "%.2f", a / c }') (target >= 3)"

t_mc=$(seconds "$cli" eval throw-reconstruction h=0.9..1.1 sp=16~0.5 s0=1.5..2.5 p=7..9 theta=tri:10,16,25 mu=0.6~0.05 --mc 1000000 --seed 1)
t_one=$(seconds "$cli" eval throw-reconstruction)
echo "eval throw-reconstruction --mc 1000000, six uncertain inputs: ${t_mc} s end to end (target <= 0.3 s on 2 cores); a single eval: ${t_one} s"
