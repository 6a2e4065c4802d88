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
};

int user_version(SqliteDb& db) {
  SqliteStmt q(db, "PRAGMA user_version");
  q.step();
  return static_cast<int>(q.integer(0));
}

}  // namespace

int store_schema_version() {
  return static_cast<int>(std::size(kMigrations));
}

void migrate_store(SqliteDb& db) {
  const int target = store_schema_version();
  for (;;) {
    SqliteTransaction tx(db);
    const int v = user_version(db);  // read inside the write lock: two openers cannot both migrate
    if (v > target)
      throw StoreError("the database has schema version " + std::to_string(v) +
                       ", newer than this program's " + std::to_string(target));
    if (v == target) return;
    db.exec(kMigrations[v]);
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
