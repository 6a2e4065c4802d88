// One store, one writer, one lease model, seen from outside: a sweep and an
// optimisation on two workers of one `shelter serve`, over one SQLite file, with 1 s leases
// (renewed every 0.25 s) and trials longer than a lease; the server is SIGKILLed mid-run so
// that the next start requeues what the dead process held. Every trial of both studies ends
// exactly once, only the trials the kill interrupted run twice, no live trial is requeued
// (no result comes back to a lost lease), the server holds one connection to the file, the
// file is sound and nothing was ever locked.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <set>
#include <thread>

#include "server_harness.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace shelter::test;

TEST(ServerLeases, ASweepAndAnOptimisationOnTwoWorkersEndEveryTrialExactlyOnce) {
  const fs::path dir = server_work_dir("leases");
  const fs::path db = dir / "s.db";
  const std::vector<std::string> flags = {"--workers", "2", "--lease-s", "1", "--grace-s", "0"};
  // A sweep of 5 trials of about 1.5 s (longer than a lease) and an optimisation of 5.
  const json sweep = tiny_sweep_study(
      "leases_sweep", {{"/fluid/artificial_viscosity", {0.01, 0.02, 0.03, 0.04, 0.05}}}, 0.04);
  json optimisation = tiny_optimize_study(
      "leases_opt", {{"/shelter/hull/bow/length", {{"min", 0.0}, {"max", 0.45}}}});
  optimisation["max_evals"] = 5;
  long long sweep_id = 0, opt_id = 0;
  std::set<std::string> killed;  // trial ids running when the server died
  {
    ServerProcess server(db, flags, dir / "first.log");
    ASSERT_GT(server.port(), 0) << server.log();
    httplib::Client c = server.client();
    sweep_id = submit_study(c, sweep);
    opt_id = submit_study(c, optimisation);
    ASSERT_GT(sweep_id, 0) << server.log();
    ASSERT_GT(opt_id, 0) << server.log();
    // Run past a few lease periods with both studies holding a running trial, then kill.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    const std::string both_running =
        "SELECT count(DISTINCT study_id) FROM trials WHERE status = 'running'";
    while (
        std::chrono::steady_clock::now() < deadline &&
        !(count_trials(db, "status = 'complete' AND study_id = " + std::to_string(opt_id)) >= "2" &&
          query_scalar(db, both_running) == "2"))
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_EQ(query_scalar(db, both_running), "2") << server.log();
    // One writer: with both workers running a trial and requests being answered, the server
    // holds one connection to the file (one descriptor on it; the WAL and SHM are apart).
    ASSERT_TRUE(c.Get("/api/studies/" + std::to_string(sweep_id)));
    EXPECT_EQ(open_descriptors(server.pid(), db), 1);
    ASSERT_TRUE(WIFSIGNALED(server.stop(SIGKILL)));
    for (const auto& row : query_rows(db, "SELECT id FROM trials WHERE status = 'running'"))
      killed.insert(row[0]);
    EXPECT_EQ(count_trials(db, "lease_lost > 0"), "0") << server.log();
    EXPECT_EQ(server.log().find("database is locked"), std::string::npos) << server.log();
  }
  ASSERT_GE(killed.size(), 1u);  // at least one trial is left to requeue
  ServerProcess again(db, flags, dir / "second.log");
  ASSERT_GT(again.port(), 0) << again.log();
  EXPECT_NE(again.log().find("2 studies resumed"), std::string::npos) << again.log();
  httplib::Client c = again.client();
  EXPECT_EQ(wait_for_status(c, sweep_id, "complete", 180)["status"], "complete") << again.log();
  EXPECT_EQ(wait_for_status(c, opt_id, "complete", 180)["status"], "complete") << again.log();
  EXPECT_EQ(again.log().find("database is locked"), std::string::npos) << again.log();
  EXPECT_EQ(again.log().find("failed"), std::string::npos) << again.log();
  EXPECT_EQ(WEXITSTATUS(again.stop(SIGTERM)), 0) << again.log();

  EXPECT_EQ(query_scalar(db, "PRAGMA integrity_check"), "ok");
  for (const long long id : {sweep_id, opt_id}) {
    const std::string of = "study_id = " + std::to_string(id);
    // Exactly once: one row per number, every row final, one result each.
    EXPECT_EQ(query_scalar(db, "SELECT count(*) - count(DISTINCT number) FROM trials WHERE " + of),
              "0");
    EXPECT_EQ(
        count_trials(db, of + " AND status NOT IN ('complete', 'unstable', 'failed', 'pruned')"),
        "0");
    EXPECT_EQ(query_scalar(db,
                           "SELECT count(*) FROM series s JOIN trials t ON t.id = "
                           "s.trial_id WHERE t." +
                               of),
              count_trials(db, of + " AND status = 'complete'"));
  }
  EXPECT_EQ(count_trials(db, "study_id = " + std::to_string(sweep_id)), "5");
  // No result came back to a lost lease: nothing live was requeued. Only the two trials the
  // kill interrupted were claimed twice (the optimisation's one again as the same design).
  EXPECT_EQ(count_trials(db, "lease_lost > 0"), "0");
  for (const auto& row : query_rows(db, "SELECT id, attempts, study_id FROM trials"))
    EXPECT_EQ(row[1], killed.count(row[0]) ? "2" : "1")
        << "trial " << row[0] << " of study " << row[2];
  fs::remove_all(dir);
}

}  // namespace
