#!/usr/bin/env bash
# `mpirun -n 3 shelter sweep`, for real on this machine: rank 0 coordinates and
# alone writes the store, ranks 1 and 2 run the trials. First a sweep that ends with every
# trial run exactly once; then a second one where rank 1 is SIGKILLed mid-trial: its trial is
# sent back to the queue once the rank is silent for 10 s, runs on rank 2, and the sweep ends
# complete; then a third where rank 0 is killed: the other ranks stop once it has been silent
# for 10 s, and the same command resumes the study. OpenMPI aborts a job when one of its
# processes dies unless recovery is enabled (--enable-recovery); docs/cluster.md says so.
# Usage: mpi_sweep_test.sh SHELTER MPIRUN
set -euo pipefail
shelter=$1
mpirun=$2
work=$(mktemp -d /tmp/shelter_mpi.XXXXXX)
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
source "$(dirname "$0")/mpi_test_lib.sh"

# The tiny dam break of the sweep tests (about 1.5 s a trial on one thread at end = 0.04 s).
study() {  # NAME END VALUES...
  local name=$1; shift
  python3 - "$name" "$@" > "$work/$name.study.json" <<'PY'
import json, sys
name, end, values = sys.argv[1], float(sys.argv[2]), [float(v) for v in sys.argv[3:]]
print(json.dumps({"kind": "sweep", "name": name, "base_scene": "dambreak_martin_moyce",
  "overrides": {"/resolution/dp": 0.005, "/domain/max/1": 0.04, "/fluid/columns/0/max/1": 0.04,
                "/probes/0/at/1": 0.02, "/probes/1/at/1": 0.02, "/time/end": end},
  "grid": {"/fluid/artificial_viscosity": values}, "record": ["front_x_max"]}))
PY
}
# Each job gets 120 s: a job that does not end (a rank stuck in MPI_Finalize) fails the test
# with its logs instead of hanging it.
mpi=(timeout 120 "$mpirun" -n 3 --oversubscribe --allow-run-as-root --enable-recovery)

# 1. A sweep on two ranks: every trial once.
study plain 0.04 0.01 0.02 0.03 0.04
"${mpi[@]}" "$shelter" sweep "$work/plain.study.json" --db "$work/plain.db" > "$work/plain.log" 2>&1 \
  || fail "mpirun exited $? (124: it did not end within 120 s)"
grep -q "4 trials, 4 to run (new), 2 rank(s) x 1 thread(s)" "$work/plain.log" || fail "no plan line for 2 ranks"
[ "$(sql "$work/plain.db" "SELECT count(*) FROM trials WHERE status = 'complete' AND attempts = 1")" = 4 ] \
  || fail "not every trial complete exactly once"
[ "$(sql "$work/plain.db" "SELECT count(*) FROM metrics WHERE name = 'front_x_max' AND value > 0")" = 4 ] \
  || fail "a trial has no front_x_max"
grep -q "computed 4, cache hits 0" "$work/plain.log" || fail "not 4 computed"

# 2. Rank 1 killed while it runs a trial.
study killed 0.08 0.011 0.021 0.031 0.041 0.051 0.061  # about 3 s a trial
"${mpi[@]}" "$shelter" sweep "$work/killed.study.json" --db "$work/killed.db" > "$work/killed.log" 2>&1 &
launcher=$!
rank1=$(rank_pid "shelter sweep $work/killed.study.json" 1) || fail "rank 1 never started"
# Once both ranks hold their first trial (two running, none finished: rank 1 is computing, not
# sending), kill rank 1.
wait_both_ranks_busy "$work/killed.db" || fail "the ranks never both held their first trial"
kill -9 "$rank1"
code=0
wait "$launcher" || code=$?  # mpirun may report the killed rank in its exit code
[ "$code" != 124 ] || fail "the job did not end within 120 s after the kill"
grep -q "lost (rank 1 silent for 10 s" "$work/killed.log" || fail "the lost trial was not reported"
[ "$(sql "$work/killed.db" "SELECT count(*) FROM trials WHERE status = 'complete'")" = 6 ] \
  || fail "not every trial complete after the kill"
[ "$(sql "$work/killed.db" "SELECT count(*) FROM trials WHERE attempts = 2")" = 1 ] \
  || fail "not exactly the killed rank's trial run twice"
[ "$(sql "$work/killed.db" "SELECT count(*) FROM trials WHERE lease_lost > 0")" = 0 ] \
  || fail "a result came back to a lost lease"
grep -q "6 trials: 6 complete" "$work/killed.log" || fail "the sweep did not end complete"

# 3. Rank 0, the coordinator, killed mid-sweep: the other ranks hear nothing from it for 10 s and
# stop (under --enable-recovery Open MPI would leave them waiting); the same command resumes.
study orphan 0.08 0.012 0.022 0.032 0.042  # about 3 s a trial
"${mpi[@]}" "$shelter" sweep "$work/orphan.study.json" --db "$work/orphan.db" > "$work/orphan.log" 2>&1 &
launcher=$!
wait_both_ranks_busy "$work/orphan.db" || fail "the ranks never both held a trial"
rank0=$(rank_pid "shelter sweep $work/orphan.study.json" 0) || fail "rank 0 not found"
kill -9 "$rank0"
gone=0
for _ in $(seq 1 400); do  # 10 s of silence, then the ranks stop: up to 40 s
  if ! pgrep -f "shelter sweep $work/orphan.study.json" > /dev/null; then gone=1; break; fi
  sleep 0.1
done
[ "$gone" = 1 ] || fail "the ranks kept running 40 s after rank 0 died"
wait "$launcher" || true
grep -q "rank 0 silent for 10 s (the coordinator died or hung): stopping" "$work/orphan.log" \
  || fail "no rank said its coordinator was gone"
timeout 120 "$mpirun" -n 3 --oversubscribe --allow-run-as-root --enable-recovery \
  "$shelter" sweep "$work/orphan.study.json" --db "$work/orphan.db" > "$work/resume.log" 2>&1 \
  || fail "the resumed sweep exited $?"
[ "$(sql "$work/orphan.db" "SELECT count(*) FROM trials WHERE status = 'complete'")" = 4 ] \
  || fail "the resumed sweep did not complete every trial"
echo "PASS: 4 trials on 2 ranks once each; rank 1 killed, its trial re-run, 6 of 6 complete;"
echo "      rank 0 killed, the ranks stopped by themselves, and the same command finished the study"
