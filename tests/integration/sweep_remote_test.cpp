// A sweep whose trials run on remote runners: the coordinator claims and writes
// every trial; a runner lost mid-trial sends its trial back to the queue, where it runs again;
// with no runner at all, nothing is claimed and the study stays queued. The runners here are
// named test doubles in this process (the real ones, MPI ranks and HTTP workers, are tested
// in mpi_sweep_test.sh and server_workers_test.cpp); the trials they run are real.
#include <gtest/gtest.h>

#include <mutex>

#include "execution/remote_runners.h"
#include "execution/trial_run.h"
#include "search/sweep_runner.h"
#include "support/cli_store_support.h"
#include "support/store_fixtures.h"

namespace {

using namespace shelter;
using shelter::test::query_scalar;

/// Test double: two runners in this process; the first trial handed out is "lost" (as if its
/// runner died), every other one runs here for real.
class LosesTheFirstTrialRunners : public RemoteRunners {
 public:
  int reserve(const std::function<bool()>& give_up) override {
    std::lock_guard lock(mutex_);
    if (give_up()) return -1;
    for (int r = 0; r < 2; ++r)
      if (!busy_[r]) {
        busy_[r] = true;
        return r;
      }
    return -1;  // both out: this sweep has two jobs, so it never happens
  }
  void unreserve(int runner) override {
    std::lock_guard lock(mutex_);
    busy_[runner] = false;
  }
  RemoteEnd run(int runner, const ClaimedTrial& trial, const std::atomic<bool>* cancel,
                TrialOutcome& outcome, std::string& why) override {
    bool lose = false;
    {
      std::lock_guard lock(mutex_);
      lose = ++handed_ == 1;
    }
    if (lose) {
      why = "runner " + std::to_string(runner) + " vanished";
    } else {
      bool cancelled = false;
      outcome = simulate_trial(trial, {1, cancel, std::nullopt}, cancelled);
    }
    std::lock_guard lock(mutex_);
    busy_[runner] = false;
    return lose ? RemoteEnd::Lost : RemoteEnd::Done;
  }
  int handed() const { return handed_; }

 private:
  std::mutex mutex_;
  bool busy_[2] = {false, false};
  int handed_ = 0;
};

/// Test double: no runner ever comes.
class NoRunners : public RemoteRunners {
 public:
  int reserve(const std::function<bool()>&) override { return -1; }
  void unreserve(int) override {}
  RemoteEnd run(int, const ClaimedTrial&, const std::atomic<bool>*, TrialOutcome&,
                std::string& why) override {
    why = "none";
    return RemoteEnd::Lost;
  }
};

/// The store fixture's four hydrostatic scenes cut to a few time steps each.
ResolvedStudy short_study() {
  ResolvedStudy study = test::synthetic_study(4, "remote");
  for (auto& p : study.points) p.scene["time"]["end"] = 0.002;
  return study;
}

TEST(SweepRemote, ALostRunnersTrialGoesBackToTheQueueAndRunsAgain) {
  const auto db = test::fresh_db("sweep_remote_lost");
  StoreWriter writer(db.string());
  bool created = false;
  const auto id = writer.with([&](StudyStore& s) { return s.open_study(short_study(), created); });
  LosesTheFirstTrialRunners runners;
  SweepOptions options;
  options.jobs = 2;
  options.remote = &runners;
  std::vector<std::string> requeued;
  options.on_event = [&](const SweepEvent& e) {
    if (e.kind == SweepEvent::Kind::TrialRequeued) requeued.push_back(e.message);
  };
  const SweepReport r = run_sweep(writer, id, options);
  EXPECT_EQ(r.counts.complete, 4);
  EXPECT_EQ(r.computed, 4);
  EXPECT_EQ(r.runner_lost, 1);
  EXPECT_EQ(runners.handed(), 5);  // four trials, one of them twice
  ASSERT_EQ(requeued.size(), 1u);
  EXPECT_NE(requeued[0].find("vanished"), std::string::npos);
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE attempts = 2"), "1");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'"), "4");
  EXPECT_EQ(query_scalar(db, "SELECT status FROM studies WHERE id = " + std::to_string(id)),
            "complete");
}

TEST(SweepRemote, WithNoRunnerNothingIsClaimedAndTheStudyStaysQueued) {
  const auto db = test::fresh_db("sweep_remote_none");
  StoreWriter writer(db.string());
  bool created = false;
  const auto id = writer.with(
      [&](StudyStore& s) { return s.open_study(test::synthetic_study(3, "none"), created); });
  NoRunners none;
  SweepOptions options;
  options.jobs = 3;
  options.remote = &none;
  const SweepReport r = run_sweep(writer, id, options);
  EXPECT_EQ(r.computed, 0);
  EXPECT_EQ(r.counts.queued, 3);
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE attempts > 0"), "0");
  EXPECT_EQ(query_scalar(db, "SELECT status FROM studies WHERE id = " + std::to_string(id)),
            "queued");
}

}  // namespace
