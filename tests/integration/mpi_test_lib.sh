# Shared by the MPI tests (mpi_sweep_test.sh, mpi_optimize_test.sh): sourced after `work` is set.

fail() { echo "FAIL: $*"; for f in "$work"/*.log; do echo "--- $f"; cat "$f"; done; exit 1; }

sql() {  # DB QUERY: the first column of the first row
  python3 -c 'import sqlite3, sys; print(sqlite3.connect(sys.argv[1]).execute(sys.argv[2]).fetchone()[0])' "$@"
}

# Containers often forbid the cross-memory attach that Open MPI's shared-memory transport uses
# for large messages; copy-in/copy-out works everywhere.
export OMPI_MCA_btl_vader_single_copy_mechanism=none

rank_pid() {  # PATTERN RANK: the pid of that rank of the job whose command line matches, waiting up to 60 s
  local pid
  for _ in $(seq 1 600); do
    for pid in $(pgrep -f "$1" || true); do
      if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2"; then
        echo "$pid"
        return 0
      fi
    done
    sleep 0.1
  done
  return 1
}

wait_both_ranks_busy() {  # DB: until two trials run and none has finished yet (up to 30 s)
  # One Python polling every 10 ms: a trial of these tiny scenes takes well under a second, and
  # a new interpreter for each look (60-100 ms under load) could miss the window.
  python3 - "$1" <<'PY'
import os, sqlite3, sys, time
q = ("SELECT (SELECT count(*) FROM trials WHERE status = 'running') = 2 AND "
     "(SELECT count(*) FROM trials WHERE status = 'complete') = 0")
end = time.monotonic() + 30
while time.monotonic() < end:
    if os.path.exists(sys.argv[1]):
        try:
            with sqlite3.connect(sys.argv[1], timeout=0.05) as db:
                if db.execute(q).fetchone()[0] == 1:
                    sys.exit(0)
        except sqlite3.Error:
            pass  # the store is being created or written: look again
    time.sleep(0.01)
sys.exit(1)
PY
}
