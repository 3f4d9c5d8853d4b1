#!/usr/bin/env bash
# Paired timing of two builds on R ranks x 1 thread (default 2) of one
# case, in ABBA order (A B, B A, ...) so that a drift of the machine weighs
# on both alike (docs/performance.md, "MPI"). Prints each pair's B / A and
# the medians of ns per element-step (rank 0's step loop) and of the
# contact's phases per step.
#   bench/mpi_ab_builds.sh OLD NEW CASE [pairs=8] [duration=4e-5] [--set key=value ...]
#   RANKS=9 bench/mpi_ab_builds.sh ...   # oversubscribed past this machine's cores
set -euo pipefail
a=$1 b=$2 case=$3 pairs=${4:-8} duration=${5:-4e-5}
shift $(( $# < 5 ? $# : 5 ))
source "$(dirname "$0")/mpi_run_setup.sh"
one() {  # ns per element-step, contact_forces and contact_detection us per step of build $1
  rm -rf "$work/out"
  mpirun -np "${RANKS:-2}" "$1" run "$case" -o "$work/out" --threads 1 --quiet "${sets[@]}" \
    >/dev/null 2>&1 || { echo "bench/mpi_ab_builds.sh: a run of $1 failed" >&2; echo "nan nan nan"; return; }
  /usr/bin/python3 -c '
import json, sys
s = json.load(open(sys.argv[1])); p = s["performance"]; n = s["time"]["steps"]
print(p["ns_per_element_step"], 1e6 * p["phases_s"]["contact_forces"] / n,
      1e6 * p["phases_s"]["contact_detection"] / n)' "$work/out/summary.json"
}
for ((i = 0; i < pairs; ++i)); do
  if ((i % 2 == 0)); then x=$(one "$a"); y=$(one "$b"); else y=$(one "$b"); x=$(one "$a"); fi
  echo "$x $y"
done | /usr/bin/python3 -c '
import statistics, sys
rows = [tuple(map(float, line.split())) for line in sys.stdin]
rows = [r for r in rows if all(v == v for v in r)]
print("B/A per pair: " + " ".join(f"{r[3] / r[0]:.3f}" for r in rows))
m = lambda k: statistics.median(r[k] for r in rows)
print(f"median ns/element-step A {m(0):.3f} B {m(3):.3f}, B/A {statistics.median(r[3] / r[0] for r in rows):.3f}; "
      f"contact_forces A {m(1):.2f} B {m(4):.2f} us, contact_detection A {m(2):.2f} B {m(5):.2f} us ({len(rows)} pairs)")
'
