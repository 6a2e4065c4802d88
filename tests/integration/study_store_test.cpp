// The study store on a real SQLite file: schema version, atomic claims across connections,
// leases that expire back to the queue, no result written by a trial's former owner, and when a
// study's trials started and finished.
#include "store/study_store.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "scene/scene_json.h"
#include "store/store_schema.h"
#include "support/store_fixtures.h"

namespace {

namespace fs = std::filesystem;
using shelter::StudyStore;
using shelter::TrialState;

using shelter::test::fresh_db;

shelter::ResolvedStudy two_point_study() {
  return shelter::test::synthetic_study(2);
}

TEST(StudyStore, MigratesToTheCurrentSchemaAndReopensAStudyBySpecHash) {
  const fs::path db = fresh_db("store_schema");
  bool created = false;
  {
    StudyStore store(db.string());
    EXPECT_EQ(store.open_study(two_point_study(), created), 1);
    EXPECT_TRUE(created);
  }
  StudyStore again(db.string());
  EXPECT_EQ(again.open_study(two_point_study(), created), 1);
  EXPECT_FALSE(created);
  EXPECT_EQ(again.counts(1).queued, 2);
  shelter::SqliteDb raw(db.string());
  shelter::SqliteStmt v(raw, "PRAGMA user_version");
  ASSERT_TRUE(v.step());
  EXPECT_EQ(v.integer(0), shelter::store_schema_version());
  shelter::SqliteStmt mode(raw, "PRAGMA journal_mode");
  ASSERT_TRUE(mode.step());
  EXPECT_EQ(mode.text(0), "wal");
}

// Version 4 rebuilt the trials table to admit the verify phase: a store an older program left
// keeps its trials, metrics and series, and its references still cascade.
TEST(StudyStore, TheVerifyPhaseMigrationKeepsEveryTrialMetricAndSeriesRow) {
  const fs::path db = fresh_db("store_v3");
  auto count = [](shelter::SqliteDb& d, const std::string& sql) {
    shelter::SqliteStmt q(d, sql);
    EXPECT_TRUE(q.step());
    return q.integer(0);
  };
  const std::string insert_trial =
      "INSERT INTO trials (study_id, number, params_json, scene_json, scene_hash, fidelity_dp, "
      "status, queued_at, phase, objective) VALUES (1, ?1, '{}', '{}', 'h', 0.02, 'complete', 1, "
      "?2, 3.5)";
  {
    shelter::SqliteDb raw(db.string());
    shelter::migrate_store(raw, 3);
    ASSERT_EQ(count(raw, "PRAGMA user_version"), 3);
    raw.exec(
        "INSERT INTO studies (name, kind, spec_json, spec_hash, parameters_json, record_json, "
        "created_at) VALUES ('old', 'optimize', '{}', 'x', '[]', '[]', 1)");
    shelter::SqliteStmt t(raw, insert_trial);
    t.bind(1, static_cast<std::int64_t>(0)).bind(2, std::string("refine"));
    t.step();
    raw.exec("INSERT INTO metrics VALUES (1, 'fx_max', 12.5)");
    raw.exec("INSERT INTO series VALUES (1, '[]', 0, x'00')");
    shelter::SqliteStmt bad(raw, insert_trial);
    bad.bind(1, static_cast<std::int64_t>(1)).bind(2, std::string("verify"));
    EXPECT_THROW(bad.step(), shelter::StoreError);  // version 3 refuses the phase
  }
  { StudyStore store(db.string()); }  // migrates to the current version
  shelter::SqliteDb raw(db.string());
  EXPECT_EQ(count(raw, "PRAGMA user_version"), shelter::store_schema_version());
  EXPECT_EQ(count(raw, "SELECT count(*) FROM metrics WHERE trial_id = 1 AND value = 12.5"), 1);
  EXPECT_EQ(count(raw, "SELECT count(*) FROM series WHERE trial_id = 1"), 1);
  EXPECT_EQ(count(raw, "SELECT count(*) FROM trials WHERE phase = 'refine' AND objective = 3.5"),
            1);
  shelter::SqliteStmt ok(raw, insert_trial);
  ok.bind(1, static_cast<std::int64_t>(1)).bind(2, std::string("verify"));
  EXPECT_NO_THROW(ok.step());
  EXPECT_EQ(count(raw, "SELECT count(*) FROM sqlite_master WHERE name = 'trials_by_hash'"), 1);
  raw.exec("DELETE FROM trials WHERE id = 1");  // the references still cascade
  EXPECT_EQ(count(raw, "SELECT count(*) FROM metrics"), 0);
  EXPECT_EQ(count(raw, "SELECT count(*) FROM series"), 0);
}

TEST(StudyStore, ClaimsAreExclusiveAcrossConnectionsAndExpiredLeasesGoBackToTheQueue) {
  const fs::path db = fresh_db("store_claim");
  StudyStore a(db.string()), b(db.string());
  bool created = false;
  const auto id = a.open_study(two_point_study(), created);
  const auto ta = a.claim(id, "hostA:1", 1000.0, 30.0);
  const auto tb = b.claim(id, "hostB:2", 1000.0, 30.0);
  ASSERT_TRUE(ta && tb);
  EXPECT_NE(ta->number, tb->number);
  EXPECT_FALSE(a.claim(id, "hostA:1", 1000.0, 30.0));  // nothing left to claim
  EXPECT_EQ(a.counts(id).running, 2);
  a.heartbeat(id, "hostA:1", 1020.0, 30.0);  // A renews to 1050; B's lease ends 1030
  EXPECT_EQ(a.requeue_stale(id, 1040.0), 1);
  EXPECT_EQ(a.counts(id).queued, 1);
  shelter::TrialOutcome late;
  late.status = TrialState::Complete;
  EXPECT_FALSE(b.finish(tb->id, "hostB:2", late, 1041.0));  // B lost its lease: nothing written
  const auto again = a.claim(id, "hostA:1", 1041.0, 30.0);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->number, tb->number);
  late.metrics = {{"front_x_max", 0.25}};
  late.series_names = {"t", "x"};
  late.series = {{0.0, 1.0}, {0.1, 2.0}};
  EXPECT_TRUE(a.finish(again->id, "hostA:1", late, 1042.0));
  const auto trials = a.trials(id, true);
  EXPECT_EQ(trials[static_cast<std::size_t>(tb->number)].metrics.at("front_x_max"), 0.25);
  EXPECT_EQ(trials[static_cast<std::size_t>(tb->number)].series, late.series);
  EXPECT_EQ(trials[static_cast<std::size_t>(tb->number)].attempts, 2);
}

double unix_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

TEST(StudyStore, TrialTimesAreTheFirstStartAndTheLastEndCancelsIncluded) {
  const fs::path db = fresh_db("store_times");
  StudyStore store(db.string());
  bool created = false;
  const auto id = store.open_study(two_point_study(), created);
  EXPECT_TRUE(std::isnan(store.trial_times(id).first_started_at));
  EXPECT_TRUE(std::isnan(store.trial_times(id).last_finished_at));
  const double t0 = unix_seconds() - 100;  // the runs' times, before the cancels below
  const auto first = store.claim(id, "me:1", t0, 30.0);
  ASSERT_TRUE(first);
  EXPECT_EQ(store.trial_times(id).first_started_at, t0);
  EXPECT_TRUE(std::isnan(store.trial_times(id).last_finished_at));  // running, not finished
  shelter::TrialOutcome done;
  done.status = TrialState::Complete;
  ASSERT_TRUE(store.finish(first->id, "me:1", done, t0 + 5));
  const auto second = store.claim(id, "me:1", t0 + 6, 30.0);
  ASSERT_TRUE(second);
  EXPECT_EQ(store.trial_times(id).first_started_at, t0);
  EXPECT_EQ(store.trial_times(id).last_finished_at, t0 + 5);
  // A trial cancelled while it runs ends then (the store's clock); requeued, it has not ended.
  const double cancel = unix_seconds();
  store.release(second->id, "me:1", TrialState::Cancelled, "test");
  EXPECT_GE(store.trial_times(id).last_finished_at, cancel);
  EXPECT_LE(store.trial_times(id).last_finished_at, unix_seconds());
  EXPECT_EQ(store.requeue_stale(id, unix_seconds()), 1);
  EXPECT_EQ(store.trial_times(id).last_finished_at, t0 + 5);
  // Released to the queue (a server stop): not an end.
  const auto again = store.claim(id, "me:1", t0 + 7, 30.0);
  ASSERT_TRUE(again);
  store.release(again->id, "me:1", TrialState::Queued, "stopped");
  EXPECT_EQ(store.trial_times(id).last_finished_at, t0 + 5);
  // The queued trial cancelled: its end is the cancel.
  const double cancel_queued = unix_seconds();
  EXPECT_EQ(store.cancel_queued(id, "cancelled by request"), 1);
  EXPECT_GE(store.trial_times(id).last_finished_at, cancel_queued);
  EXPECT_EQ(store.trial_times(id).first_started_at, t0);
}

}  // namespace
