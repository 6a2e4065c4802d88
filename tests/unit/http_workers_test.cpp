// The server's pool of HTTP workers without HTTP: a sweep thread reserves a
// worker's poll, hands it a trial and waits; heartbeats and results count only with the
// trial's own lease key; a silent worker's trial is taken back; a cancel ends the wait.
#include "http_workers.h"

#include <gtest/gtest.h>

#include <future>
#include <thread>

namespace {

using namespace shelter;

ClaimedTrial trial(std::int64_t id) {
  ClaimedTrial t;
  t.id = id;
  t.number = static_cast<int>(id);
  t.params = {{"/x", id}};
  t.scene = {{"name", "s"}};
  t.scene_hash = "h";
  t.scene_hash += std::to_string(id);  // not "h" + ...: GCC 12 misreports -Wrestrict there
  return t;
}

/// A sweep thread's side: reserve a poll, run trial `id` on it.
std::future<RemoteEnd> sweep_side(HttpWorkers& pool, std::int64_t id, TrialOutcome& outcome,
                                  std::string& why, const std::atomic<bool>* cancel = nullptr) {
  return std::async(std::launch::async, [&pool, id, &outcome, &why, cancel] {
    const int runner = pool.reserve([] { return false; });
    return pool.run(runner, trial(id), cancel, outcome, why);
  });
}

TEST(HttpWorkers, AResultCountsOnlyWithItsTrialsLeaseKey) {
  HttpWorkers pool(LeaseTerms{5.0});
  TrialOutcome outcome;
  std::string why;
  auto sweep = sweep_side(pool, 7, outcome, why);
  const auto given = pool.claim("w1", 5.0);
  ASSERT_TRUE(given);
  EXPECT_EQ(given->trial.at("trial"), 7);
  EXPECT_EQ(given->lease.size(), 64u);
  TrialOutcome posted;
  posted.status = TrialState::Complete;
  posted.metrics = {{"fx_max", 3.5}};
  EXPECT_EQ(pool.heartbeat(7, "wrong"), WorkerReply::NotHeld);
  EXPECT_EQ(pool.finish(8, given->lease, posted), WorkerReply::NotHeld);
  EXPECT_EQ(pool.finish(7, std::string(64, '0'), posted), WorkerReply::NotHeld);
  EXPECT_EQ(pool.heartbeat(7, given->lease), WorkerReply::Accepted);
  EXPECT_EQ(pool.finish(7, given->lease, posted), WorkerReply::Accepted);
  EXPECT_EQ(pool.finish(7, given->lease, posted), WorkerReply::NotHeld);  // once only
  ASSERT_EQ(sweep.get(), RemoteEnd::Done);
  EXPECT_DOUBLE_EQ(outcome.metrics.at("fx_max"), 3.5);
  EXPECT_EQ(pool.load(), std::make_pair(0, 0));
}

TEST(HttpWorkers, ASilentWorkersTrialIsTakenBackAfterItsLease) {
  HttpWorkers pool(LeaseTerms{0.6});
  TrialOutcome outcome;
  std::string why;
  auto sweep = sweep_side(pool, 3, outcome, why);
  const auto given = pool.claim("quiet", 5.0);
  ASSERT_TRUE(given);
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(sweep.get(), RemoteEnd::Lost);
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GT(waited, 0.5);
  EXPECT_LT(waited, 2.0);
  EXPECT_NE(why.find("quiet"), std::string::npos) << why;
  TrialOutcome late;
  late.status = TrialState::Complete;
  EXPECT_EQ(pool.finish(3, given->lease, late), WorkerReply::NotHeld);
}

TEST(HttpWorkers, AHandedBackTrialReturnsAtOnceAndIsHeldNoMore) {
  HttpWorkers pool(LeaseTerms{30.0});
  TrialOutcome outcome;
  std::string why;
  auto sweep = sweep_side(pool, 5, outcome, why);
  const auto given = pool.claim("stopping", 5.0);
  ASSERT_TRUE(given);
  EXPECT_EQ(pool.release(5, "wrong"), WorkerReply::NotHeld);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(pool.release(5, given->lease), WorkerReply::Accepted);
  ASSERT_EQ(sweep.get(), RemoteEnd::Lost);  // back to the queue, not after the 30 s lease
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  EXPECT_NE(why.find("handed it back"), std::string::npos) << why;
  TrialOutcome late;
  late.status = TrialState::Complete;
  EXPECT_EQ(pool.finish(5, given->lease, late), WorkerReply::NotHeld);
  EXPECT_EQ(pool.release(5, given->lease), WorkerReply::NotHeld);
}

TEST(HttpWorkers, ACancelEndsTheWaitAndAnUnreservedPollReturnsEmpty) {
  HttpWorkers pool(LeaseTerms{30.0});
  std::atomic<bool> cancel{false};
  TrialOutcome outcome;
  std::string why;
  auto sweep = sweep_side(pool, 4, outcome, why, &cancel);
  const auto given = pool.claim("w", 5.0);
  ASSERT_TRUE(given);
  cancel = true;
  EXPECT_EQ(sweep.get(), RemoteEnd::Cancelled);
  EXPECT_EQ(pool.heartbeat(4, given->lease), WorkerReply::NotHeld);  // the worker stops
  // A poll reserved then freed (nothing left to claim) times out empty.
  auto poll = std::async(std::launch::async, [&] { return pool.claim("w2", 0.5); });
  const int runner = pool.reserve([] { return false; });
  pool.unreserve(runner);
  EXPECT_FALSE(poll.get());
  // With no poll at all, a reservation gives up when told to.
  EXPECT_EQ(pool.reserve([] { return true; }), -1);
}

}  // namespace
