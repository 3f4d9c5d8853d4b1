#!/bin/bash
# The MPI checks of issue 18 (docs/cluster.md), one per ctest test:
#   tests/mpi/mpi_checks.sh FDEM MPIRUN CHECK
# CHECK is one of run_horizontal, run_inclined, resume_across_ranks,
# sigterm_on_a_rank, error_on_one_rank, sweep, every_term_across_ranks,
# contact_divided, balance_follows_speed. Each
# compares what mpirun -np 2 and -np 3 (--oversubscribe: more ranks than this
# machine's cores; run_horizontal also 9, past kDirectRanks) write with
# what fdem writes without mpirun, byte for byte but for timings and
# summary.json's `parallel` (tools/compare_outputs.py). The case is the small
# cracked plate with a finer mesh (2420 elements, 9 parts of the element set,
# in bands across y: on 2 ranks the cut lies between parts 3 and 4, near
# y = 3.53 mm, the centroids there). The horizontal crack is moved to y = 3.6 mm,
# by that cut (the elements of its lower face have their centroids at the cut);
# the 30-degree crack (y from 2.75 to 5.25 mm) crosses it. Its contact runs on
# every rank, on the crack faces' nodes that every rank receives each step
# (the shared nodes, solver/domain_split.hpp), so couples across the cut need
# nothing else; contact_divided takes a case of more couples, which the
# ranks divide (contact/couple_share.hpp).
set -u
FDEM=$(realpath "$1"); MPIRUN=$2; CHECK=$3
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(dirname "$(dirname "$HERE")")
CASE=$ROOT/tests/cases/small_cracked.toml
COMPARE="/usr/bin/python3 $ROOT/tools/compare_outputs.py"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
WORK=$(mktemp -d /tmp/fdem_mpi.XXXXXX); trap 'rm -rf "$WORK"' EXIT
FINE=(--set geometry.mesh_size=0.25e-3 --threads 1 --quiet)
fail() { echo "FAIL: $*"; exit 1; }
same() { $COMPARE "$1" "$2" || fail "$2 differs from $1"; }
serial() { "$FDEM" run "$CASE" -o "$WORK/$1" "${FINE[@]}" "${@:2}" 2>/dev/null || fail "serial run $1"; }
ranks() { local r=$1 out=$2; shift 2
  "$MPIRUN" -np "$r" "$FDEM" run "$CASE" -o "$WORK/$out" "${FINE[@]}" "$@" 2>"$WORK/$out.err"; }
# The pids of fdem's ranks under the mpirun of pid $1.
rank_pids() { pgrep -P "$1" -f "$FDEM run"; }
# Starts a long run on $1 ranks into $2 in the background, waits until it
# steps (summary.json written at its first step), then sends SIGTERM to
# the rank ($3: first or last) and returns mpirun's exit status.
interrupted() { local r=$1 out=$2 which=$3
  "$MPIRUN" -np "$r" "$FDEM" run "$CASE" -o "$WORK/$out" "${FINE[@]}" "${LONG[@]}" \
    2>"$WORK/$out.err" & local mp=$!
  for _ in $(seq 600); do [ -f "$WORK/$out/summary.json" ] && break; sleep 0.05; done
  sleep 0.3
  local pids; pids=$(rank_pids $mp | sort -n)
  [ "$which" = first ] && kill -TERM "$(echo "$pids" | head -1)" || kill -TERM "$(echo "$pids" | tail -1)"
  wait $mp
}
LONG=(--set time.duration=4e-5)
# A run on 2 ranks stopped by SIGTERM on its $1 rank (first or last), then
# resumed on 3 ranks: the outputs of an uninterrupted serial run.
stopped_then_resumed() { local which=$1
  serial whole "${LONG[@]}"
  interrupted 2 part "$which"; local status=$?
  [ $status = 130 ] || fail "2 ranks, SIGTERM on the $which rank: exit $status, not 130"
  "$MPIRUN" -np 3 "$FDEM" run --resume "$WORK/part" --threads 1 --quiet 2>/dev/null ||
    fail "resume on 3 ranks: exit $?"
  same "$WORK/whole" "$WORK/part"
  grep -q '"resumed_at_step": [0-9]' "$WORK/part/summary.json" || fail "not resumed"
}

case $CHECK in
run_horizontal|run_inclined)
  CRACK=(--set geometry.cracks.0.angle=30)
  [ "$CHECK" = run_horizontal ] && CRACK=(--set "geometry.cracks.0.center=[4e-3, 3.6e-3]")
  serial one "${CRACK[@]}"
  ranks 2 two "${CRACK[@]}" || fail "2 ranks: exit $?"
  ranks 3 three "${CRACK[@]}" || fail "3 ranks: exit $?"
  same "$WORK/one" "$WORK/two"; same "$WORK/one" "$WORK/three"
  grep -q '"ranks": 3' "$WORK/three/summary.json" || fail "no parallel.ranks in summary.json"
  grep -q '"parallel"' "$WORK/one/summary.json" && fail "a serial run wrote parallel"
  # A skin of 1e-9 m rebuilds the candidate list every few steps, when a
  # node of any rank's moves past it (each rank checks its own nodes, the
  # ranks agree in the exchange after the kick): the same list builds
  # (summary.json contact.list_builds, 417 serially) and outputs.
  if [ "$CHECK" = run_inclined ]; then
    SKIN=(--set contact.skin=1e-9 "${CRACK[@]}")
    serial skin1 "${SKIN[@]}"
    grep -q '"list_builds": [1-9][0-9][0-9]' "$WORK/skin1/summary.json" || fail "few list builds"
    for r in 2 3; do
      ranks $r skin$r "${SKIN[@]}" || fail "skin on $r ranks: exit $?"
      same "$WORK/skin1" "$WORK/skin$r"
    done
  fi
  # Two ranks of two threads: the same again.
  "$MPIRUN" -np 2 "$FDEM" run "$CASE" -o "$WORK/hybrid" --set geometry.mesh_size=0.25e-3 \
    "${CRACK[@]}" --threads 2 --quiet 2>/dev/null || fail "2 x 2"
  same "$WORK/one" "$WORK/hybrid"
  if [ "$CHECK" = run_horizontal ]; then
    # 9 ranks, one part each: the shared nodes go by Allgatherv, not in the halo messages.
    ranks 9 nine "${CRACK[@]}" || fail "9 ranks: exit $?"
    same "$WORK/one" "$WORK/nine"
  fi
  ;;
every_term_across_ranks)
  # Each kind of term and observer that reads nodes of its own, against one
  # rank, shortened, with field snapshots (the steps that gather every node):
  # traction drives, absorbing edges and a sensor line (transducer_burst), a
  # pre-stress with mass damping (prestressed_crack, the block sums of the
  # damping loss), a wavy crack (shaped contact faces), and gravity, whose
  # work reads every node (every node shared).
  SHORT=(--set geometry.mesh_size=1e-3 --set time.duration=0.05e-3
         --set 'analysis.window=[0.025e-3,0.05e-3]' --set output.fields_every=400 --threads 1 --quiet)
  for spec in transducer_burst prestressed_crack wavy_crack "cracked_plate body_force.gravity=[0.0,-9.81e5]"; do
    set -- $spec; name=$1; extra=(); [ $# -gt 1 ] && extra=(--set "$2")
    f=$ROOT/cases/examples/$name.toml
    "$FDEM" run "$f" -o "$WORK/$name.1" "${SHORT[@]}" "${extra[@]}" 2>/dev/null || fail "$name serial"
    for r in 2 3; do
      "$MPIRUN" -np $r "$FDEM" run "$f" -o "$WORK/$name.$r" "${SHORT[@]}" "${extra[@]}" 2>/dev/null ||
        fail "$name on $r ranks: exit $?"
      same "$WORK/$name.1" "$WORK/$name.$r"
    done
    ls "$WORK/$name.2"/fields/*.vtu >/dev/null 2>&1 || fail "$name wrote no snapshot"
  done
  ;;
resume_across_ranks)
  stopped_then_resumed last
  ;;
sigterm_on_a_rank)
  interrupted 3 stop first; status=$?
  [ $status = 130 ] || fail "3 ranks, SIGTERM on rank 0: exit $status, not 130"
  [ -f "$WORK/stop/checkpoint.bin" ] || fail "no checkpoint"
  grep -q '"interrupted": true' "$WORK/stop/summary.json" || fail "summary not interrupted"
  # The rest on one rank, without mpirun.
  "$FDEM" run --resume "$WORK/stop" --threads 1 --quiet 2>/dev/null || fail "serial resume"
  serial whole "${LONG[@]}"
  same "$WORK/whole" "$WORK/stop"
  ;;
error_on_one_rank)
  # Bad input (every rank meets it): exit 2 and one message.
  "$MPIRUN" -np 2 "$FDEM" run "$CASE" -o "$WORK/bad" --set material.density=-1 2>"$WORK/bad.err"
  status=$?; [ $status = 2 ] || fail "bad input: exit $status, not 2"
  [ "$(grep -c '^fdem:' "$WORK/bad.err")" = 1 ] || fail "not one message: $(cat "$WORK/bad.err")"
  # An output folder that rank 0 alone cannot create: exit 4, no rank left waiting.
  timeout 60 "$MPIRUN" -np 3 "$FDEM" run "$CASE" -o /dev/null/out "${FINE[@]}" 2>"$WORK/io.err"
  status=$?; [ $status = 4 ] || fail "unwritable folder: exit $status, not 4: $(cat "$WORK/io.err")"
  grep -q "cannot create output folder" "$WORK/io.err" || fail "no message"
  # A folder another fdem is writing (rank 0 alone checks a fresh run's lock;
  # every rank probes it for a resume, side by side): exit 2, no rank left waiting.
  "$FDEM" run "$CASE" -o "$WORK/busy" "${FINE[@]}" "${LONG[@]}" --set time.duration=4e-3 2>/dev/null &
  writer=$!
  trap 'kill -9 $writer 2>/dev/null; wait $writer 2>/dev/null; rm -rf "$WORK"' EXIT
  for _ in $(seq 600); do [ -f "$WORK/busy/summary.json" ] && break; sleep 0.05; done
  timeout 60 "$MPIRUN" -np 2 "$FDEM" run "$CASE" -o "$WORK/busy" "${FINE[@]}" 2>"$WORK/busy.err"
  status=$?; [ $status = 2 ] || fail "a folder being written: exit $status, not 2: $(cat "$WORK/busy.err")"
  timeout 60 "$MPIRUN" -np 3 "$FDEM" run --resume "$WORK/busy" --threads 1 --quiet 2>"$WORK/busy2.err"
  status=$?; [ $status = 2 ] || fail "resuming a folder being written: exit $status, not 2: $(cat "$WORK/busy2.err")"
  kill -TERM $writer; wait $writer
  # Instability (the same state on every rank): exit 3. Runaway energy at
  # step 100, then an inverted element at step 112 (with energy rows too
  # rare to see the runaway first), which the ranks meet after the kick's
  # exchange and one process before the kick: the same message and files.
  "$MPIRUN" -np 2 "$FDEM" run "$CASE" -o "$WORK/unstable" "${FINE[@]}" --set time.dt=4e-8 \
    --set time.allow_unstable=true 2>"$WORK/unstable.err"
  status=$?; [ $status = 3 ] || fail "unstable: exit $status, not 3: $(cat "$WORK/unstable.err")"
  INVERTED=(--set time.dt=4e-8 --set time.allow_unstable=true --set output.energy_every=1000
            --set sensors.0.every=1)
  "$FDEM" run "$CASE" -o "$WORK/inverted1" "${FINE[@]}" "${INVERTED[@]}" 2>"$WORK/inverted1.err"
  for r in 2 3; do
    ranks $r inverted$r "${INVERTED[@]}"
    status=$?; [ $status = 3 ] || fail "inverted on $r ranks: exit $status, not 3"
    grep -q "unstable at step 112 .*element 2514 is inverted" "$WORK/inverted$r.err" ||
      fail "inverted on $r ranks: $(cat "$WORK/inverted$r.err")"
    [ "$(grep -c 'unstable at' "$WORK/inverted$r.err")" = 1 ] || fail "not one message"
    diff <(grep 'unstable at' "$WORK/inverted1.err") <(grep 'unstable at' "$WORK/inverted$r.err") ||
      fail "inverted on $r ranks: another message than one process's"
    same "$WORK/inverted1" "$WORK/inverted$r"
  done
  ;;
sweep)
  SWEEP=$ROOT/cases/examples/sweep_small.toml
  "$FDEM" sweep "$SWEEP" -o "$WORK/serial" --jobs 1 --threads 1 2>/dev/null || fail "serial sweep"
  "$MPIRUN" -np 3 "$FDEM" sweep "$SWEEP" -o "$WORK/three" --threads 1 2>/dev/null || fail "3 ranks"
  same "$WORK/serial" "$WORK/three"
  # Killed on 3 ranks (SIGTERM on the coordinator), resumed on 2.
  "$MPIRUN" -np 3 "$FDEM" sweep "$SWEEP" -o "$WORK/killed" --threads 1 --set time.duration=1.5e-4 \
    2>"$WORK/killed.err" & mp=$!
  for _ in $(seq 600); do ls "$WORK"/killed/p000*/summary.json >/dev/null 2>&1 && break; sleep 0.05; done
  sleep 0.3
  kill -TERM "$(pgrep -P $mp -f "$FDEM sweep" | sort -n | head -1)"; wait $mp; status=$?
  [ $status = 130 ] || fail "killed sweep: exit $status, not 130"
  "$MPIRUN" -np 2 "$FDEM" sweep "$SWEEP" -o "$WORK/killed" --threads 1 --set time.duration=1.5e-4 \
    2>/dev/null || fail "resumed sweep"
  "$FDEM" sweep "$SWEEP" -o "$WORK/whole" --threads 1 --set time.duration=1.5e-4 2>/dev/null ||
    fail "serial long sweep"
  same "$WORK/whole" "$WORK/killed"
  ;;
balance_follows_speed)
  # A slower rank emulated (FDEM_RANK_SLOWDOWN: its element pass made that
  # many times as long, by a busy wait it measures): every 64 steps the
  # ranks look at their timings and the parts move away from the slow rank
  # when that pays (solver/rank_balance.hpp), every node gathered first;
  # the outputs stay one process's, byte for byte.
  owned() { /usr/bin/python3 -c '
import json, sys
p = json.load(open(sys.argv[1]))["parallel"]
print(p["balance"], p["balance_moves"], *p["owned_elements"])' "$WORK/$1/summary.json"; }
  # Three times the case's 6 us (5,145 steps): a move must pay for itself
  # over the steps left against the first split's time on the slowest rank,
  # and on this oversubscribed machine a rank descheduled during that split
  # made it a few ms, more than 1,715 steps' saving (1 run in 14 by hand).
  CRACK=(--set "geometry.cracks.0.center=[4e-3, 3.6e-3]" --set time.duration=18e-6)
  serial one "${CRACK[@]}"
  FDEM_RANK_SLOWDOWN=1:3 ranks 2 two "${CRACK[@]}" || fail "2 ranks: exit $?"
  FDEM_RANK_SLOWDOWN=0:3,2:2 ranks 3 three "${CRACK[@]}" || fail "3 ranks: exit $?"
  same "$WORK/one" "$WORK/two"; same "$WORK/one" "$WORK/three"
  read -r how moves e0 e1 <<<"$(owned two)"
  [ "$how" = speed ] && [ "$moves" -ge 1 ] && [ "$e1" -lt "$e0" ] ||
    fail "2 ranks, rank 1 slow: $how, $moves moves, owned $e0 $e1"
  read -r how moves e0 e1 e2 <<<"$(owned three)"
  [ "$moves" -ge 1 ] && [ "$e0" -lt "$e1" ] && [ "$e2" -lt "$e1" ] ||
    fail "3 ranks, ranks 0 and 2 slow: $moves moves, owned $e0 $e1 $e2"
  # --balance count keeps the split by element count.
  FDEM_RANK_SLOWDOWN=1:3 ranks 2 count "${CRACK[@]}" --balance count || fail "count: exit $?"
  same "$WORK/one" "$WORK/count"
  [ "$(owned count | cut -d' ' -f1-2)" = "count 0" ] || fail "--balance count: $(owned count)"
  # Either way each rank's cost is measured (about 3 times rank 0's for
  # rank 1 in 8 runs by hand; once, under load, less than twice): rank 1's
  # the larger.
  /usr/bin/python3 -c '
import json, sys
ns = json.load(open(sys.argv[1]))["parallel"]["pass_ns_per_element"]
print(ns)
sys.exit(0 if len(ns) == 2 and ns[1] > ns[0] > 0 else 1)' "$WORK/count/summary.json" \
    >"$WORK/count.ns" || fail "--balance count: pass_ns_per_element $(cat "$WORK/count.ns")"
  # The couples divided too: the nodes change hands, the couples stay with
  # their ranks and joint histories (with a skin of 1e-9 m the list is
  # rebuilt every few steps, so couples cut anew at a move would land on
  # other ranks than their histories).
  MANY=$ROOT/tests/cases/many_couples.toml SKIN=(--set contact.skin=1e-9)
  "$FDEM" run "$MANY" -o "$WORK/many1" --threads 1 --quiet "${SKIN[@]}" 2>/dev/null ||
    fail "many serial"
  FDEM_RANK_SLOWDOWN=0:3 "$MPIRUN" -np 2 "$FDEM" run "$MANY" -o "$WORK/many2" --threads 1 \
    --quiet "${SKIN[@]}" 2>/dev/null || fail "many on 2 ranks: exit $?"
  same "$WORK/many1" "$WORK/many2"
  grep -q '"contact_divided": true' "$WORK/many2/summary.json" || fail "the couples were not divided"
  [ "$(owned many2 | cut -d' ' -f2)" -ge 1 ] || fail "many on 2 ranks: $(owned many2)"
  # Moved, stopped by SIGTERM and resumed on 3 ranks with another slow
  # rank: the uninterrupted serial run's outputs.
  export FDEM_RANK_SLOWDOWN=0:3
  stopped_then_resumed last
  # A text that is not RANK:FACTOR: exit 2, the variable named once.
  for bad in 1 1:0.5 x:2 1:2,; do
    FDEM_RANK_SLOWDOWN=$bad "$MPIRUN" -np 2 "$FDEM" run "$CASE" -o "$WORK/bad" "${FINE[@]}" \
      2>"$WORK/bad.err"
    status=$?; [ $status = 2 ] || fail "FDEM_RANK_SLOWDOWN=$bad: exit $status, not 2"
    [ "$(grep -c 'FDEM_RANK_SLOWDOWN' "$WORK/bad.err")" = 1 ] || fail "$bad: $(cat "$WORK/bad.err")"
  done
  ;;
contact_divided)
  # More couples than kCouplesDividedMin: each rank computes its run of the
  # candidate list and receives the others' active couples; the joint
  # history of a couple lives on its rank and is gathered for checkpoints.
  CASE=$ROOT/tests/cases/many_couples.toml FINE=(--threads 1 --quiet)
  serial one
  ranks 2 two || fail "2 ranks: exit $?"
  ranks 3 three || fail "3 ranks: exit $?"
  same "$WORK/one" "$WORK/two"; same "$WORK/one" "$WORK/three"
  grep -q '"contact_divided": true' "$WORK/three/summary.json" || fail "the couples were not divided"
  # 9 ranks: the records go by Allgatherv, past kDirectRanks.
  ranks 9 nine || fail "9 ranks: exit $?"
  same "$WORK/one" "$WORK/nine"
  # 2 ranks of 2 threads: each rank's share, under 512 couples, runs on its
  # first thread alongside the element pass (its messages from there).
  "$MPIRUN" -np 2 "$FDEM" run "$CASE" -o "$WORK/hybrid" --threads 2 --quiet 2>/dev/null ||
    fail "2 x 2: exit $?"
  same "$WORK/one" "$WORK/hybrid"
  # Stopped on 2 ranks (its checkpoint holds every rank's history), resumed on 3.
  LONG=(--set time.duration=2e-5)
  stopped_then_resumed first
  ;;
*) fail "unknown check $CHECK" ;;
esac
echo "ok: $CHECK"
