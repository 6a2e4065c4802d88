// One lease model on a real SQLite file: a study's requeue touches only its own
// trials; an optimisation trial is started under a lease, renewed by heartbeat and requeued
// only once it runs out; a result that comes back after its lease is stored as such (counted,
// never over the new owner's); the LeaseKeeper renews leases through the one writer.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "store/lease_keeper.h"
#include "store/search_trials.h"
#include "support/cli_store_support.h"
#include "support/store_fixtures.h"

namespace {

using shelter::StudyStore;
using shelter::TrialState;
using shelter::test::query_scalar;

TEST(LeaseModel, ARequeueTouchesOnlyItsOwnStudysTrials) {
  const auto db = shelter::test::fresh_db("lease_scope");
  StudyStore store(db.string());
  bool created = false;
  const auto a = store.open_study(shelter::test::synthetic_study(2, "study-a"), created);
  const auto b = store.open_study(shelter::test::synthetic_study(2, "study-b"), created);
  const auto held = store.claim(a, "hostA:1", 1000.0, 1.0);  // lease ends at 1001
  ASSERT_TRUE(held);
  EXPECT_EQ(store.requeue_stale(b, 1010.0), 0);  // study b's start: a's trial is not its own
  EXPECT_EQ(store.counts(a).running, 1);
  EXPECT_EQ(store.requeue_stale(a, 1010.0), 1);  // a's own requeue: the lease ran out
  EXPECT_EQ(store.counts(a).queued, 2);
}

TEST(LeaseModel, OptimisationTrialsAreLeasedRenewedAndALateResultIsStoredAsLost) {
  const auto db = shelter::test::fresh_db("lease_optimize");
  StudyStore store(db.string());
  shelter::SearchTrials optimize(store);
  bool created = false;
  const auto sweep = store.open_study(shelter::test::synthetic_study(1, "sweep"), created);
  const auto study = optimize.open_study("opt", {{"name", "opt"}}, "opt-hash", {"/x"}, {}, created);
  const shelter::NewTrial design{0, {{"/x", 1.0}}, {{"scene", 1}}, "hash-0", 0.01, "search", 0};
  const auto id = optimize.start_trial(study, design, "hostA:1", 1000.0, 1.0);
  const std::string where = " FROM trials WHERE id = " + std::to_string(id);
  EXPECT_EQ(query_scalar(db, "SELECT lease_until" + where), "1001.0");
  store.heartbeat(study, "hostA:1", 1000.8, 1.0);
  EXPECT_EQ(query_scalar(db, "SELECT lease_until" + where), "1001.8");
  EXPECT_EQ(store.requeue_stale(sweep, 1001.5), 0);  // a sweep beside it: not its trial
  EXPECT_EQ(store.requeue_stale(study, 1001.5), 0);  // still leased: its owner lives
  EXPECT_EQ(query_scalar(db, "SELECT status" + where), "running");
  EXPECT_EQ(store.requeue_stale(study, 1005.0), 1);  // no heartbeat for 3 s: requeued
  shelter::TrialOutcome late;
  late.status = TrialState::Complete;
  late.metrics = {{"fx_max", 1.0}};
  EXPECT_FALSE(store.finish(id, "hostA:1", late, 1006.0));  // the evaluator is told
  EXPECT_EQ(query_scalar(db, "SELECT status || '/' || lease_lost" + where), "queued/1");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM metrics"), "0");
  // The same design claimed again: one more attempt under a fresh lease.
  EXPECT_TRUE(optimize.restart_trial(id, "hostB:2", 1007.0, 1.0));
  EXPECT_FALSE(optimize.restart_trial(id, "hostC:3", 1007.1, 1.0));  // B holds it now
  EXPECT_EQ(query_scalar(db, "SELECT owner || '/' || attempts" + where), "hostB:2/2");
}

TEST(LeaseModel, TheLeaseKeeperRenewsThroughTheOneWriterUntilItStops) {
  const auto db = shelter::test::fresh_db("lease_keeper");
  shelter::StoreWriter writer(db.string());
  bool created = false;
  const auto study = writer.with(
      [&](StudyStore& s) { return s.open_study(shelter::test::synthetic_study(1), created); });
  const double t0 = shelter::lease_clock_now();
  ASSERT_TRUE(writer.with([&](StudyStore& s) { return s.claim(study, "me:1", t0, 0.4); }));
  {
    shelter::LeaseKeeper keeper(writer, study, "me:1", shelter::LeaseTerms{0.4});
    std::this_thread::sleep_for(std::chrono::milliseconds(900));  // twice the lease
    EXPECT_EQ(writer.with([&](StudyStore& s) {
      return s.requeue_stale(study, shelter::lease_clock_now());
    }),
              0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // keeper gone: it runs out
  EXPECT_EQ(writer.with(
                [&](StudyStore& s) { return s.requeue_stale(study, shelter::lease_clock_now()); }),
            1);
}

}  // namespace
