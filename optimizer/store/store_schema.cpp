#include "store/store_schema.h"

#include <string>
#include <vector>

namespace shelter {

namespace {

// Migration i takes the schema from version i to i + 1. Append; never edit a released one.
const char* const kMigrations[] = {
    R"sql(
CREATE TABLE studies (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  kind TEXT NOT NULL,
  spec_json TEXT NOT NULL,
  spec_hash TEXT NOT NULL UNIQUE,
  parameters_json TEXT NOT NULL,
  record_json TEXT NOT NULL,
  created_at REAL NOT NULL
) STRICT;
CREATE TABLE trials (
  id INTEGER PRIMARY KEY,
  study_id INTEGER NOT NULL REFERENCES studies(id) ON DELETE CASCADE,
  number INTEGER NOT NULL,
  params_json TEXT NOT NULL,
  scene_json TEXT NOT NULL,
  scene_hash TEXT NOT NULL,
  fidelity_dp REAL NOT NULL,
  status TEXT NOT NULL CHECK (status IN
    ('queued', 'running', 'complete', 'unstable', 'failed', 'pruned', 'cancelled')),
  reason TEXT,
  cache_hit INTEGER NOT NULL DEFAULT 0,
  cached_from INTEGER REFERENCES trials(id),
  attempts INTEGER NOT NULL DEFAULT 0,
  owner TEXT,
  lease_until REAL,
  heartbeat_at REAL,
  queued_at REAL NOT NULL,
  started_at REAL,
  finished_at REAL,
  wall_s REAL,
  summary_json TEXT,
  UNIQUE (study_id, number)
) STRICT;
CREATE INDEX trials_by_status ON trials(study_id, status, number);
CREATE INDEX trials_by_hash ON trials(scene_hash, status);
CREATE TABLE metrics (
  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  value REAL,
  PRIMARY KEY (trial_id, name)
) STRICT, WITHOUT ROWID;
CREATE TABLE series (
  trial_id INTEGER PRIMARY KEY REFERENCES trials(id) ON DELETE CASCADE,
  columns_json TEXT NOT NULL,
  row_count INTEGER NOT NULL,
  data BLOB NOT NULL
) STRICT;
)sql",
    // 1 -> 2: optimisation studies. A study's outcome in words; each trial's phase
    // (grid point, search, refine), NLopt run, the value NLopt was given and its feasibility.
    R"sql(
ALTER TABLE studies ADD COLUMN status TEXT;
ALTER TABLE studies ADD COLUMN status_text TEXT;
ALTER TABLE studies ADD COLUMN result_json TEXT;
ALTER TABLE trials ADD COLUMN phase TEXT NOT NULL DEFAULT 'grid'
  CHECK (phase IN ('grid', 'search', 'refine'));
ALTER TABLE trials ADD COLUMN run_index INTEGER;
ALTER TABLE trials ADD COLUMN objective REAL;
ALTER TABLE trials ADD COLUMN feasible INTEGER;
)sql",
    // 2 -> 3: one lease model. How many results came back from an owner that had
    // lost the trial's lease (stored as such, never over the new owner's result).
    R"sql(
ALTER TABLE trials ADD COLUMN lease_lost INTEGER NOT NULL DEFAULT 0;
)sql",
    // 3 -> 4: an optimisation's verify stage (its answer and runners-up at three or more
    // spacings). A column's CHECK cannot be altered in SQLite: the trials table is rebuilt
    // with 'verify' among the phases (https://sqlite.org/lang_altertable.html, "making other
    // kinds of table schema changes"), with foreign keys off (migrate_store) so that dropping
    // the old table does not cascade to the metrics and series that reference it.
    R"sql(
CREATE TABLE trials_v4 (
  id INTEGER PRIMARY KEY,
  study_id INTEGER NOT NULL REFERENCES studies(id) ON DELETE CASCADE,
  number INTEGER NOT NULL,
  params_json TEXT NOT NULL,
  scene_json TEXT NOT NULL,
  scene_hash TEXT NOT NULL,
  fidelity_dp REAL NOT NULL,
  status TEXT NOT NULL CHECK (status IN
    ('queued', 'running', 'complete', 'unstable', 'failed', 'pruned', 'cancelled')),
  reason TEXT,
  cache_hit INTEGER NOT NULL DEFAULT 0,
  cached_from INTEGER REFERENCES trials(id),
  attempts INTEGER NOT NULL DEFAULT 0,
  owner TEXT,
  lease_until REAL,
  heartbeat_at REAL,
  queued_at REAL NOT NULL,
  started_at REAL,
  finished_at REAL,
  wall_s REAL,
  summary_json TEXT,
  phase TEXT NOT NULL DEFAULT 'grid' CHECK (phase IN ('grid', 'search', 'refine', 'verify')),
  run_index INTEGER,
  objective REAL,
  feasible INTEGER,
  lease_lost INTEGER NOT NULL DEFAULT 0,
  UNIQUE (study_id, number)
) STRICT;
INSERT INTO trials_v4 (id, study_id, number, params_json, scene_json, scene_hash, fidelity_dp,
  status, reason, cache_hit, cached_from, attempts, owner, lease_until, heartbeat_at, queued_at,
  started_at, finished_at, wall_s, summary_json, phase, run_index, objective, feasible,
  lease_lost)
SELECT id, study_id, number, params_json, scene_json, scene_hash, fidelity_dp, status, reason,
  cache_hit, cached_from, attempts, owner, lease_until, heartbeat_at, queued_at, started_at,
  finished_at, wall_s, summary_json, phase, run_index, objective, feasible, lease_lost
FROM trials;
DROP TABLE trials;
ALTER TABLE trials_v4 RENAME TO trials;
CREATE INDEX trials_by_status ON trials(study_id, status, number);
CREATE INDEX trials_by_hash ON trials(scene_hash, status);
)sql",
    // 4 -> 5: design tsunamis calibrated once (study/tsunami_calibration.h): each target's
    // calibration runs and the column they found, keyed by the first-guess scene's hash.
    R"sql(
CREATE TABLE tsunami_calibrations (
  key TEXT PRIMARY KEY,
  result_json TEXT NOT NULL,
  created_at REAL NOT NULL
) STRICT;
)sql",
};

int user_version(SqliteDb& db) {
  SqliteStmt q(db, "PRAGMA user_version");
  q.step();
  return static_cast<int>(q.integer(0));
}

/// Throws when a migration left a reference dangling (PRAGMA foreign_key_check reports rows).
void check_foreign_keys(SqliteDb& db, int version) {
  SqliteStmt q(db, "PRAGMA foreign_key_check");
  if (q.step())
    throw StoreError("migrating the store to schema version " + std::to_string(version) +
                     " left a dangling reference in table " + q.text(0));
}

}  // namespace

int store_schema_version() {
  return static_cast<int>(std::size(kMigrations));
}

void migrate_store(SqliteDb& db, int target) {
  if (target < 0) target = store_schema_version();
  // A rebuilt table must not cascade its drop to the tables that reference it; the pragma is
  // a no-op inside a transaction, so it is set around the loop, and set back however it ends.
  struct ForeignKeysOff {
    SqliteDb& db;
    explicit ForeignKeysOff(SqliteDb& d) : db(d) { db.exec("PRAGMA foreign_keys = OFF"); }
    ~ForeignKeysOff() {
      try {
        db.exec("PRAGMA foreign_keys = ON");
      } catch (...) {  // cannot fail outside a transaction; a destructor must not throw
      }
    }
  } off(db);
  for (;;) {
    SqliteTransaction tx(db);
    const int v = user_version(db);  // read inside the write lock: two openers cannot both migrate
    if (v > target)
      throw StoreError("the database has schema version " + std::to_string(v) +
                       ", newer than this program's " + std::to_string(target));
    if (v == target) return;
    db.exec(kMigrations[v]);
    check_foreign_keys(db, v + 1);
    db.exec("PRAGMA user_version = " + std::to_string(v + 1));
    tx.commit();
  }
}

int stored_schema_version(const std::string& file) {
  sqlite3* h = nullptr;
  int rc = sqlite3_open_v2(file.c_str(), &h, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* q = nullptr;
  if (rc == SQLITE_OK) rc = sqlite3_prepare_v2(h, "PRAGMA user_version", -1, &q, nullptr);
  int version = -1;
  if (rc == SQLITE_OK && sqlite3_step(q) == SQLITE_ROW) version = sqlite3_column_int(q, 0);
  const std::string message = h ? sqlite3_errmsg(h) : sqlite3_errstr(rc);
  sqlite3_finalize(q);
  sqlite3_close(h);
  if (version < 0) throw StoreError("cannot read " + file + ": " + message);
  return version;
}

}  // namespace shelter
