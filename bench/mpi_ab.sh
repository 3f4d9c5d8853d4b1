#!/usr/bin/env bash
# Paired, interleaved timing of 1 rank x 2 threads (A) against mpirun -np 2
# ranks x 1 thread (B) on one case: A, B, A, B, ... so that a noisy, shared
# machine slows both alike (docs/performance.md, "MPI"). Prints each pair and
# the medians of ns per element-step (rank 0's step loop) and of B / A.
#   bench/mpi_ab.sh FDEM CASE [pairs=5] [duration=2e-5] [--set key=value ...]
set -euo pipefail
fdem=$1 case=$2 pairs=${3:-5} duration=${4:-2e-5}
shift $(( $# < 4 ? $# : 4 ))
source "$(dirname "$0")/mpi_run_setup.sh"
ns() {  # ns per element-step of one run on $1 threads; the rest: the launcher, if any
  local threads=$1; shift
  rm -rf "$work/out"
  "$@" "$fdem" run "$case" -o "$work/out" --threads "$threads" --quiet "${sets[@]}" >/dev/null 2>&1 ||
    { echo "bench/mpi_ab.sh: a run failed: $* $fdem" >&2; echo nan; return; }
  /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["performance"]["ns_per_element_step"])' \
    "$work/out/summary.json"
}
for ((i = 0; i < pairs; ++i)); do
  a=$(ns 2); b=$(ns 1 mpirun -np 2)
  echo "$a $b"
done | /usr/bin/python3 -c '
import statistics, sys
rows = [r for r in (tuple(map(float, line.split())) for line in sys.stdin) if r[0] == r[0] and r[1] == r[1]]
for x, y in rows: print(f"A {x:8.2f}  B {y:8.2f}  B/A {y / x:.3f}")
print(f"median A (1 rank x 2 threads) {statistics.median(r[0] for r in rows):.2f} ns, "
      f"B (2 ranks x 1 thread) {statistics.median(r[1] for r in rows):.2f} ns, "
      f"median B/A {statistics.median(r[1] / r[0] for r in rows):.3f} ({len(rows)} pairs)")
'
