#!/usr/bin/env bash
# Paired, interleaved timing of the ranks' balance (solver/rank_balance.hpp,
# docs/performance.md "MPI"): 1 rank x 2 threads (A), then mpirun -np 2
# ranks x 1 thread split by element count (B, --balance count) and
# following the ranks' speeds (C, --balance speed), A, B, C, A, B, C, ...
# Prints each triple (ns per element-step of rank 0's step loop, C's moves
# and its seconds in them) and the medians of C / B and C / A. With
# FDEM_RANK_SLOWDOWN set (docs/cluster.md) the ranks of B and C run with
# it, and A is left out (the variable acts on ranks only).
#   bench/mpi_balance.sh FDEM CASE [triples=5] [duration=2e-5] [--set key=value ...]
set -euo pipefail
fdem=$1 case=$2 triples=${3:-5} duration=${4:-2e-5}
shift $(( $# < 4 ? $# : 4 ))
source "$(dirname "$0")/mpi_run_setup.sh"
# ns per element-step, moves and move seconds of one run; $1 threads, $2
# --balance (or -), the rest the launcher, if any.
run() {
  local threads=$1 balance=$2; shift 2
  local extra=(); [ "$balance" != - ] && extra=(--balance "$balance")
  rm -rf "$work/out"
  "$@" "$fdem" run "$case" -o "$work/out" --threads "$threads" --quiet "${extra[@]}" "${sets[@]}" \
    >/dev/null 2>&1 || { echo "bench/mpi_balance.sh: a run failed: $* $fdem" >&2; echo "nan 0 0"; return; }
  /usr/bin/python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))
p = s.get("parallel", {})
print(s["performance"]["ns_per_element_step"], p.get("balance_moves", 0), p.get("balance_s", 0))' \
    "$work/out/summary.json"
}
for ((i = 0; i < triples; ++i)); do
  if [ -n "${FDEM_RANK_SLOWDOWN:-}" ]; then a="nan 0 0"; else a=$(FDEM_RANK_SLOWDOWN= run 2 -); fi
  b=$(run 1 count mpirun -np 2); c=$(run 1 speed mpirun -np 2)
  echo "$a $b $c"
done | /usr/bin/python3 -c '
import math, statistics, sys
rows = [tuple(map(float, line.split())) for line in sys.stdin]
for r in rows:
    print(f"A {r[0]:8.2f}  B (count) {r[3]:8.2f}  C (speed) {r[6]:8.2f}  C/B {r[6] / r[3]:.3f}  "
          f"C/A {r[6] / r[0]:.3f}  moves {int(r[7])} in {r[8] * 1e3:.1f} ms")
med = lambda k: statistics.median(r[k] for r in rows)
print(f"medians: A {med(0):.2f} ns, B {med(3):.2f} ns, C {med(6):.2f} ns; "
      f"C/B {statistics.median(r[6] / r[3] for r in rows):.3f}, "
      f"C/A {statistics.median(r[6] / r[0] for r in rows):.3f}, "
      f"B/A {statistics.median(r[3] / r[0] for r in rows):.3f} ({len(rows)} triples)")
'
