#!/usr/bin/env bash
# Paired, interleaved timing of two fdem binaries on the paper's horizontal
# cracked plate: A, B, A, B, ... so that a noisy, shared machine slows both
# alike. Prints each pair and the medians of ns per element-step and of the
# ratio B / A.
#   bench/ab_compare.sh OLD_FDEM NEW_FDEM [pairs=5] [threads=1] [duration=2e-5]
set -euo pipefail
a=$1 b=$2 pairs=${3:-5} threads=${4:-1} duration=${5:-2e-5}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

ns() {  # ns per element-step of one run of binary $1
  "$1" run "$root/cases/paper/horizontal.toml" -o "$work/out" --threads "$threads" --quiet \
    --set time.duration="$duration" --set "analysis.window=[0.0,$duration]" >/dev/null
  /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["performance"]["ns_per_element_step"])' \
    "$work/out/summary.json"
}

for ((i = 0; i < pairs; ++i)); do echo "$(ns "$a") $(ns "$b")"; done | /usr/bin/python3 -c '
import statistics, sys
rows = [tuple(map(float, line.split())) for line in sys.stdin]
for x, y in rows: print(f"A {x:8.2f}  B {y:8.2f}  B/A {y / x:.3f}")
print(f"median A {statistics.median(r[0] for r in rows):.2f} ns, B {statistics.median(r[1] for r in rows):.2f} ns, "
      f"median B/A {statistics.median(r[1] / r[0] for r in rows):.3f} ({len(rows)} pairs, threads '"$threads"')")
'
