#!/usr/bin/env bash
# `make demo`'s script run for real: scripts/demo on a 2-trial study
# (tests/data/demo_tiny.study.json through DEMO_STUDY) into a temporary store, first with
# DEMO_SERVE=0 (the table, the study finished in the store), then again serving on a free
# loopback port: it reuses the stored trials, serves at once, the page and the API answer, and
# SIGTERM stops it with exit 0 and nothing left behind.
#   demo_test.sh SHELTER_BINARY SOURCE_DIR
set -euo pipefail
shelter=$1 src=$2
work=$(mktemp -d)
demo_pid=0
# The demo's last step execs the server, so $demo_pid is the server once it serves; before
# that it leads its own process group (setsid), which takes a sweep it started with it.
trap 'if [ "$demo_pid" -gt 0 ]; then kill -TERM -- "-$demo_pid" 2>/dev/null || kill -TERM "$demo_pid" 2>/dev/null || true; fi; rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
db=$work/demo.db
study=tests/data/demo_tiny.study.json
cd "$src"
export DEMO_SHELTER=$shelter DEMO_DB=$db DEMO_STUDY=$study

# Trials as stored: id, number, status, attempts and finish time of each (python3's sqlite3).
trials() {
  python3 - "$db" <<'EOF'
import sqlite3, sys
con = sqlite3.connect(sys.argv[1])
for row in con.execute("SELECT t.id, t.number, t.status, t.attempts, t.finished_at, s.status "
                       "FROM trials t JOIN studies s ON s.id = t.study_id ORDER BY t.id"):
    print(*row)
EOF
}

# (a) DEMO_SERVE=0: the plan, the sweep, the results table, and an exit.
t0=$(date +%s.%N)
DEMO_SERVE=0 scripts/demo > "$work/first.log" 2>&1 || fail "DEMO_SERVE=0 scripts/demo failed: $(cat "$work/first.log")"
first_s=$(python3 -c "import time; print(f'{time.time() - $t0:.1f}')")
cat "$work/first.log"
grep -q '^estimate: 0 stored already, 2 to run' "$work/first.log" || fail "no plan line for 2 trials to run"
# The table: a header naming the recorded metrics, then one row per trial with its numbers.
python3 - "$work/first.log" <<'EOF' || fail "the results table is not there or its numbers are wrong"
import sys
lines = open(sys.argv[1]).read().splitlines()
head = next(i for i, l in enumerate(lines) if l.split()[:2] == ["trial", "status"])
cols = lines[head].split()
assert cols[2:] == ["layout", "stiffness", "support_max", "fx_max", "tension_max", "ax_max_g",
                    "ay_max_g", "roll_max_deg"], cols
assert set(lines[head + 1]) == {"-"}, lines[head + 1]
rows = [l.split() for l in lines[head + 2:head + 4]]
assert [r[:4] for r in rows] == [["0", "complete", "corners4", "298"],
                                 ["1", "complete", "corners4+sides2", "298"]], rows
for r in rows:
    m = dict(zip(cols, r))
    # Peaks are screening-grade at every spacing (docs/accuracy-cost.md): marked with a "~".
    for k in ("support_max", "fx_max", "tension_max", "ax_max_g"):
        assert m[k].endswith("~"), (k, m)
    v = {k: float(x.rstrip("~")) for k, x in m.items() if k not in ("status", "layout")}
    # The bore reaches the hull within 0.55 s: a fluid force of newtons, lines under tension.
    assert 1 < v["fx_max"] < 1000, m
    assert 0.1 < v["support_max"] < 1000, m
    assert 0 < v["tension_max"] < 1000, m
assert any(l.startswith("~ screening-grade") for l in lines[head + 4:head + 6]), lines[head + 4:]
print("table rows:", rows)
EOF
grep -q "^CSV: .* studies export 1 --db $db --format csv" "$work/first.log" || fail "no CSV hint for study 1"
before=$(trials)
echo "$before"
[ "$(echo "$before" | wc -l)" -eq 2 ] || fail "expected 2 stored trials: $before"
echo "$before" | awk '$3 != "complete" || $4 != 1 || $6 != "complete" {bad = 1} END {exit bad}' ||
  fail "every trial complete after one attempt and the study complete: $before"

# (b) Again, serving: nothing re-runs, it serves at once, then stops on SIGTERM.
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
t1=$(date +%s.%N)
DEMO_PORT=$port setsid scripts/demo > "$work/second.log" 2>&1 &
demo_pid=$!
served=0
for _ in $(seq 150); do
  curl -s "http://127.0.0.1:$port/api/health" > /dev/null 2>&1 && { served=1; break; }
  kill -0 "$demo_pid" 2>/dev/null || fail "the demo exited before serving: $(cat "$work/second.log")"
  sleep 0.1
done
serve_s=$(python3 -c "import time; print(f'{time.time() - $t1:.1f}')")
[ "$served" = 1 ] || fail "not serving on port $port after 15 s: $(cat "$work/second.log")"
grep -q '^estimate: 2 stored already, 0 to run' "$work/second.log" || fail "the second run plans to run trials: $(cat "$work/second.log")"
grep -q "== serving $db: open http://127.0.0.1:$port/" "$work/second.log" || fail "no URL line: $(cat "$work/second.log")"
[ "$(trials)" = "$before" ] || fail "the second run changed the trials: $(trials) (was $before)"
python3 -c "import sys; sys.exit(0 if float('$serve_s') < 10 else 1)" || fail "serving took $serve_s s (it ran nothing)"
page=$(curl -s -w '\n%{http_code}' "http://127.0.0.1:$port/")
[ "${page##*$'\n'}" = 200 ] || fail "GET / answered ${page##*$'\n'}"
echo "$page" | grep -qi '<title>' || fail "GET / is not the page: $(echo "$page" | head -5)"
curl -s "http://127.0.0.1:$port/api/studies" | python3 -c '
import json, sys
d = json.load(sys.stdin)["studies"]
assert [(s["id"], s["name"], s["status"], s["progress"]["complete"]) for s in d] == [(1, "demo_tiny", "complete", 2)], d
assert d[0]["started_at"] <= d[0]["finished_at"], d' || fail "/api/studies does not list the finished demo_tiny"
kill -TERM "$demo_pid"
rc=0
wait "$demo_pid" || rc=$?
demo_pid=0
[ "$rc" = 0 ] || fail "the server exited $rc on SIGTERM: $(cat "$work/second.log")"
! curl -s "http://127.0.0.1:$port/api/health" > /dev/null 2>&1 || fail "something still answers on port $port"
echo "demo: first run (2 trials) ${first_s} s; second run served after ${serve_s} s on port $port, reused both trials, stopped with 0"
