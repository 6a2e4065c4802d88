#!/usr/bin/env bash
# `mpirun -n 3 shelter optimize`, for real on this machine: the optimisation's two
# NLopt runs (one per bow length) go side by side on ranks 1 and 2,
# rank 1 is SIGKILLed while both ranks compute the first round, its trial runs again on rank 2,
# and the study ends with the very trials, numbers and answer of `shelter optimize` run alone
# (the rounds of optimizer/evaluation_rounds.h make them independent of who ran what).
# Usage: mpi_optimize_test.sh SHELTER MPIRUN
set -euo pipefail
shelter=$1
mpirun=$2
work=$(mktemp -d /tmp/shelter_mpi_opt.XXXXXX)
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
source "$(dirname "$0")/mpi_test_lib.sh"
rows() {  # DB QUERY: every row
  python3 -c 'import sqlite3, sys; [print(r) for r in sqlite3.connect(sys.argv[1]).execute(sys.argv[2])]' "$@"
}
# The tiny fixed streamline of the optimisation tests (about 1.5 s a trial on one thread).
python3 > "$work/opt.study.json" <<'PY'
import json
print(json.dumps({"kind": "optimize", "name": "mpi_opt", "base_scene": "paper_stream_fixed_quick",
  "overrides": {"/domain/max/0": 1.25, "/domain/max/1": 0.2, "/fluid/columns/0/max/0": 0.5,
                "/fluid/columns/0/max/1": 0.2, "/shelter/position/0": 0.95,
                "/shelter/position/1": 0.1, "/time/end": 0.5, "/resolution/dp": 0.03,
                "/resolution/dp_body": 0.02},
  "variables": {"/shelter/hull/bow/length": {"choices": [0.45, 0.1]},
                "/shelter/hull/stern/length": {"min": 0.0, "max": 0.45}},
  "objective": "fx_max", "max_evals": 3, "pruning": {"factor": 1.2},
  "refine": {"best": 1, "dp": 0.025, "dp_body": 0.015}}))
PY
mpi=(timeout 150 "$mpirun" -n 3 --oversubscribe --allow-run-as-root --enable-recovery)

# The reference: one process, one evaluation at a time.
"$shelter" optimize "$work/opt.study.json" --db "$work/alone.db" --threads 1 > "$work/alone.log" 2>&1 \
  || fail "shelter optimize alone exited $?"

"${mpi[@]}" "$shelter" optimize "$work/opt.study.json" --db "$work/ranks.db" --threads 1 \
  > "$work/ranks.log" 2>&1 &
launcher=$!
rank1=$(rank_pid "shelter optimize $work/opt.study.json --db $work/ranks.db" 1) \
  || fail "rank 1 never started"
wait_both_ranks_busy "$work/ranks.db" || fail "the two ranks never both held a trial of the first round"
kill -9 "$rank1"
code=0
wait "$launcher" || code=$?
[ "$code" != 124 ] || fail "the job did not end within 150 s after the kill"
grep -q "evaluations on 2 rank(s), 1 thread(s) each" "$work/ranks.log" || fail "no line for 2 ranks"
grep -q "1 evaluation(s) lost with their rank and run again on another" "$work/ranks.log" \
  || fail "the lost evaluation was not reported"
[ "$(sql "$work/ranks.db" "SELECT status FROM studies")" = complete ] || fail "the study did not end complete"
[ "$(sql "$work/ranks.db" "SELECT count(*) FROM trials WHERE attempts = 2")" = 1 ] \
  || fail "not exactly the killed rank's trial run twice"
[ "$(sql "$work/ranks.db" "SELECT count(*) FROM trials WHERE lease_lost > 0")" = 0 ] \
  || fail "a result came back to a lost lease"
seq_q="SELECT number, phase, run_index, params_json, scene_hash, status, objective, feasible FROM trials ORDER BY number"
[ "$(rows "$work/alone.db" "$seq_q" | wc -l)" = 7 ] || fail "the reference has not 7 trials"
[ "$(rows "$work/alone.db" "$seq_q")" = "$(rows "$work/ranks.db" "$seq_q")" ] \
  || { diff <(rows "$work/alone.db" "$seq_q") <(rows "$work/ranks.db" "$seq_q") || true; fail "the ranks' trials differ from the reference"; }
answer="SELECT json_extract(result_json, '$.answer') FROM studies"
[ "$(sql "$work/alone.db" "$answer")" = "$(sql "$work/ranks.db" "$answer")" ] || fail "another answer"
echo "PASS: 2 NLopt runs on 2 ranks, rank 1 killed, its trial re-run; 7 trials and the answer as alone"

# A scenario study (two bores, every design one trial per bore) on the ranks: the same trials,
# scenario by scenario, and the same worst-case answer as one process alone.
python3 - "$work/opt.study.json" > "$work/bores.study.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["name"] = "mpi_bores"
d["scenarios"] = [{"name": "weak", "overrides": {"/fluid/columns/0/max/2": 0.15}},
                  {"name": "strong", "overrides": {"/fluid/columns/0/max/2": 0.2}}]
d["max_evals"] = 2
d.pop("refine")
print(json.dumps(d))
PY
"$shelter" optimize "$work/bores.study.json" --db "$work/bores_alone.db" --threads 1 \
  > "$work/bores_alone.log" 2>&1 || fail "the scenario study alone exited $?"
"${mpi[@]}" "$shelter" optimize "$work/bores.study.json" --db "$work/bores_ranks.db" --threads 1 \
  > "$work/bores_ranks.log" 2>&1 || fail "the scenario study on the ranks exited $?"
[ "$(rows "$work/bores_alone.db" "$seq_q" | wc -l)" -ge 8 ] || fail "the scenario study has under 8 trials"
[ "$(sql "$work/bores_alone.db" "SELECT count(DISTINCT json_extract(params_json, '$.scenario')) FROM trials")" = 2 ] \
  || fail "the trials do not carry their two scenarios"
[ "$(rows "$work/bores_alone.db" "$seq_q")" = "$(rows "$work/bores_ranks.db" "$seq_q")" ] \
  || { diff <(rows "$work/bores_alone.db" "$seq_q") <(rows "$work/bores_ranks.db" "$seq_q") || true; fail "the ranks' scenario trials differ"; }
[ "$(sql "$work/bores_alone.db" "$answer")" = "$(sql "$work/bores_ranks.db" "$answer")" ] \
  || fail "another scenario answer"
grep -q '"worst_scenario"' <(sql "$work/bores_ranks.db" "$answer") || fail "the answer names no worst scenario"
echo "PASS: a two-bore scenario study on 2 ranks: the trials and the worst-case answer as alone"
