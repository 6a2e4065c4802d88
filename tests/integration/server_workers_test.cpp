// Workers over HTTP: three real `shelter worker` processes against one real
// `shelter serve --remote-slots 3` on loopback finish a study; one SIGKILLed mid-trial loses
// nothing (its trial returns to the queue when its lease runs out and runs again elsewhere);
// a wrong token gets 401 and a result for a trial the caller does not hold gets 409, and
// neither changes the store.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "server_harness.h"
#include "support/cli_store_support.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace shelter::test;

/// A `shelter worker` process; SIGKILLed by the destructor when still running.
class WorkerProcess {
 public:
  WorkerProcess(int port, const fs::path& token, const fs::path& log) : log_(log) {
    std::vector<std::string> words = {SHELTER_BINARY, "worker",
                                      "--server",     "http://127.0.0.1:" + std::to_string(port),
                                      "--token-file", token.string(),
                                      "--threads",    "1",
                                      "--idle-exit",  "4"};
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t io;
    posix_spawn_file_actions_init(&io);
    posix_spawn_file_actions_addopen(&io, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&io, 1, 2);
    if (posix_spawn(&pid_, words[0].c_str(), &io, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&io);
  }
  ~WorkerProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;
  /// Sends `signal` and waits; the wait status.
  int stop(int signal) {
    int status = 0;
    kill(pid_, signal);
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return status;
  }
  /// Waits for the exit (up to `timeout_s`); the exit code, -1 when still running.
  int wait_exit(double timeout_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return -1;
  }
  std::string log() const {
    std::ifstream in(log_);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

 private:
  pid_t pid_ = -1;
  fs::path log_;
};

fs::path token_file(const fs::path& dir) {
  const fs::path f = dir / "token";
  std::ofstream(f) << "s3cret-workers\n";
  return f;
}

TEST(ServerWorkers, ThreeWorkersFinishAStudyAndAKilledOneLosesNothing) {
  const fs::path dir = server_work_dir("workers");
  const fs::path db = dir / "s.db";
  const fs::path token = token_file(dir);
  ServerProcess server(
      db,
      {"--remote-slots", "3", "--token-file", token.string(), "--lease-s", "2", "--grace-s", "0"},
      dir / "server.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  c.set_bearer_token_auth("s3cret-workers");
  // Six trials of about 1.5 s on one thread.
  const json study = tiny_sweep_study(
      "workers", {{"/fluid/artificial_viscosity", {0.01, 0.02, 0.03, 0.04, 0.05, 0.06}}}, 0.04);
  const long long id = submit_study(c, study);
  ASSERT_GT(id, 0) << server.log();
  // With no worker yet, nothing is claimed: the store says no trial is running.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(count_trials(db, "status = 'running'"), "0");
  WorkerProcess a(server.port(), token, dir / "a.log");
  WorkerProcess b(server.port(), token, dir / "b.log");
  WorkerProcess k(server.port(), token, dir / "k.log");
  // Kill one worker as soon as it says it runs a trial (about 1.5 s before it would end).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         k.log().find(": running on") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_NE(k.log().find(": running on"), std::string::npos) << k.log() << server.log();
  ASSERT_TRUE(WIFSIGNALED(k.stop(SIGKILL)));
  EXPECT_EQ(k.log().find(": complete in"), std::string::npos) << k.log();
  EXPECT_EQ(wait_for_status(c, id, "complete", 120)["status"], "complete") << server.log();
  // Every trial ends once and complete; only the killed worker's trial was handed out twice,
  // and no result came back to a lost lease.
  EXPECT_EQ(count_trials(db, "status = 'complete'"), "6");
  EXPECT_EQ(count_trials(db, "attempts = 2"), "1") << server.log();
  EXPECT_EQ(count_trials(db, "attempts = 1"), "5");
  EXPECT_EQ(count_trials(db, "lease_lost > 0"), "0");
  EXPECT_EQ(
      query_scalar(db, "SELECT count(*) FROM metrics WHERE name = 'front_x_max' AND value > 0"),
      "6");
  // The surviving workers ran every trial but those the killed one finished, and exit when
  // idle.
  EXPECT_EQ(a.wait_exit(30), 0) << a.log();
  EXPECT_EQ(b.wait_exit(30), 0) << b.log();
  const auto lines = [](const std::string& log) {
    std::size_t n = 0;
    for (std::size_t p = log.find(": complete in"); p != std::string::npos;
         p = log.find(": complete in", p + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(lines(a.log()) + lines(b.log()), 6u) << a.log() << b.log();
  EXPECT_GE(lines(a.log()), 1u);
  EXPECT_GE(lines(b.log()), 1u);
}

/// An optimisation run by one process into `alone`, then submitted to a server that hands its
/// trials to two HTTP workers and writes `db`: the server's final study and the workers' logs.
struct OnTwoWorkers {
  json study;                ///< GET /api/studies/{id} once complete (null when it never was)
  std::string a_log, b_log;  ///< what each worker printed
};

OnTwoWorkers alone_then_on_two_workers(const fs::path& dir, const json& study,
                                       const fs::path& alone, const fs::path& db) {
  const fs::path token = token_file(dir);
  const fs::path file = dir / "opt.study.json";
  std::ofstream(file) << study.dump(2);
  const CliResult one =
      run_shelter("optimize " + file.string() + " --db " + alone.string() + " --threads 1", dir);
  EXPECT_EQ(one.code, 0) << one.output;
  ServerProcess server(db,
                       {"--remote-slots", "2", "--token-file", token.string(), "--grace-s", "0"},
                       dir / "server.log");
  EXPECT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  c.set_bearer_token_auth("s3cret-workers");
  WorkerProcess a(server.port(), token, dir / "a.log");
  WorkerProcess b(server.port(), token, dir / "b.log");
  const long long id = submit_study(c, study);
  EXPECT_GT(id, 0) << server.log();
  OnTwoWorkers out;
  if (id > 0) out.study = wait_for_status(c, id, "complete", 120);
  EXPECT_TRUE(out.study.is_object() && out.study.value("status", std::string()) == "complete")
      << server.log();
  out.a_log = a.log();
  out.b_log = b.log();
  return out;
}

const char* const kTrialSequence =
    "SELECT number, phase, run_index, params_json, scene_hash, status, objective, feasible "
    "FROM trials ORDER BY number";
const char* const kAnswer = "SELECT json_extract(result_json, '$.answer') FROM studies";

TEST(ServerWorkers, TwoWorkersRunAnOptimisationsCombinationsAndGiveTheAnswerOfOneProcess) {
  const fs::path dir = server_work_dir("workers_opt");
  const fs::path db = dir / "s.db", alone = dir / "alone.db";
  json study = tiny_optimize_study("workers_opt",
                                   {{"/shelter/hull/bow/length", {{"choices", {0.45, 0.1}}}},
                                    {"/shelter/hull/stern/length", {{"min", 0.0}, {"max", 0.45}}}});
  study["max_evals"] = 3;
  study["pruning"] = {{"factor", 1.2}};
  study["refine"] = {{"best", 1}, {"dp", 0.025}, {"dp_body", 0.015}};
  const OnTwoWorkers run = alone_then_on_two_workers(dir, study, alone, db);
  const auto rows = query_rows(alone, kTrialSequence);
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(query_rows(db, kTrialSequence), rows);
  EXPECT_EQ(query_scalar(db, kAnswer), query_scalar(alone, kAnswer));
  // Both workers ran trials (the round's two combinations side by side), and nothing else did.
  EXPECT_NE(run.a_log.find(": complete in"), std::string::npos) << run.a_log;
  EXPECT_NE(run.b_log.find(": complete in"), std::string::npos) << run.b_log;
  EXPECT_EQ(count_trials(db, "attempts = 1"), "7");
}

// A scenario study (two bores) submitted to the API and run by two HTTP workers: the same
// trials, scenario by scenario, and the same worst-case answer as one process alone; the API's
// `best` names the worst scenario.
TEST(ServerWorkers, TwoWorkersRunAScenarioStudyAndGiveTheAnswerOfOneProcess) {
  const fs::path dir = server_work_dir("workers_bores");
  const fs::path db = dir / "s.db", alone = dir / "alone.db";
  json study = tiny_optimize_study("workers_bores",
                                   {{"/shelter/hull/bow/length", {{"choices", {0.45, 0.1}}}},
                                    {"/shelter/hull/stern/length", {{"min", 0.0}, {"max", 0.45}}}});
  study["max_evals"] = 2;
  study["scenarios"] = {{{"name", "weak"}, {"overrides", {{"/fluid/columns/0/max/2", 0.15}}}},
                        {{"name", "strong"}, {"overrides", {{"/fluid/columns/0/max/2", 0.2}}}}};
  const OnTwoWorkers run = alone_then_on_two_workers(dir, study, alone, db);
  const auto rows = query_rows(alone, kTrialSequence);
  ASSERT_EQ(rows.size(), 8u);  // 2 choices x 2 evaluations x 2 scenarios
  EXPECT_EQ(query_rows(db, kTrialSequence), rows);
  EXPECT_EQ(query_scalar(db, kAnswer), query_scalar(alone, kAnswer));
  EXPECT_EQ(run.study["best"]["worst_scenario"],
            json::parse(query_scalar(alone, kAnswer))["worst_scenario"]);
  EXPECT_NE(run.a_log.find(": complete in"), std::string::npos) << run.a_log;
  EXPECT_NE(run.b_log.find(": complete in"), std::string::npos) << run.b_log;
}

TEST(ServerWorkers, AWrongTokenOrAForeignTrialIsRefusedAndChangesNothing) {
  const fs::path dir = server_work_dir("workers_refused");
  const fs::path db = dir / "s.db";
  const fs::path token = token_file(dir);
  ServerProcess server(db, {"--remote-slots", "1", "--token-file", token.string()},
                       dir / "server.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  c.set_bearer_token_auth("s3cret-workers");
  const long long id =
      submit_study(c, tiny_sweep_study("refused", {{"/fluid/artificial_viscosity", {0.02}}}));
  ASSERT_GT(id, 0) << server.log();
  const json claim_body = {{"worker", "test"}, {"wait_s", 10}};
  // A wrong token: 401, nothing handed out.
  httplib::Client wrong = server.client();
  wrong.set_bearer_token_auth("not-the-token");
  const auto refused = wrong.Post("/api/workers/claim", claim_body.dump(), "application/json");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 401);
  EXPECT_EQ(count_trials(db, "status = 'running'"), "0");
  // The right token: this test is the worker and holds the one trial.
  const auto claimed = c.Post("/api/workers/claim", claim_body.dump(), "application/json");
  ASSERT_TRUE(claimed);
  ASSERT_EQ(claimed->status, 200) << claimed->body;
  const json given = body_json(claimed);
  const long long trial = given.at("trial").get<long long>();
  const std::string lease = given.at("lease").get<std::string>();
  EXPECT_EQ(given.at("scene").at("fluid").at("artificial_viscosity"), 0.02);
  EXPECT_EQ(count_trials(db, "status = 'running'"), "1");
  const std::string before = store_fingerprint(db);
  const json outcome = {{"status", "complete"},  {"reason", ""},
                        {"wall_s", 0.5},         {"metrics", {{"fx_max", 12.5}}},
                        {"series_names", {"t"}}, {"series", {{0.0}, {0.01}}},
                        {"summary", nullptr}};
  const auto post = [&](httplib::Client& client, long long t, const std::string& key,
                        const json& out) {
    const auto r = client.Post("/api/workers/trials/" + std::to_string(t) + "/result",
                               json{{"lease", key}, {"outcome", out}}.dump(), "application/json");
    return r ? r->status : 0;
  };
  EXPECT_EQ(post(wrong, trial, lease, outcome), 401);           // its lease, a wrong token
  EXPECT_EQ(post(c, trial + 1, lease, outcome), 409);           // a trial it does not hold
  EXPECT_EQ(post(c, trial, "0123456789abcdef", outcome), 409);  // another lease
  const auto beat = c.Post("/api/workers/trials/" + std::to_string(trial) + "/heartbeat",
                           json{{"lease", "nope"}}.dump(), "application/json");
  ASSERT_TRUE(beat);
  EXPECT_EQ(beat->status, 409);
  json bad = outcome;
  bad["status"] = "great";
  const auto malformed =
      c.Post("/api/workers/trials/" + std::to_string(trial) + "/result",
             json{{"lease", lease}, {"outcome", bad}}.dump(), "application/json");
  ASSERT_TRUE(malformed);
  EXPECT_EQ(malformed->status, 400);
  EXPECT_NE(malformed->body.find("/outcome/status"), std::string::npos) << malformed->body;
  EXPECT_EQ(store_fingerprint(db), before);  // none of those changed anything
  // The holder's result is stored, once.
  EXPECT_EQ(post(c, trial, lease, outcome), 200);
  EXPECT_EQ(wait_for_status(c, id, "complete", 20)["status"], "complete") << server.log();
  EXPECT_EQ(query_scalar(db, "SELECT value FROM metrics WHERE name = 'fx_max' AND trial_id = " +
                                 std::to_string(trial)),
            "12.5");
  EXPECT_EQ(post(c, trial, lease, outcome), 409);  // a second post is not held any more
}

TEST(ServerWorkers, ASignalledWorkerHandsItsTrialBackAtOnce) {
  const fs::path dir = server_work_dir("workers_signal");
  const fs::path db = dir / "s.db";
  const fs::path token = token_file(dir);
  // A 60 s lease: the trial can only come back this soon because the worker hands it back.
  ServerProcess server(db,
                       {"--remote-slots", "1", "--token-file", token.string(), "--lease-s", "60"},
                       dir / "server.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  c.set_bearer_token_auth("s3cret-workers");
  const long long id =
      submit_study(c, tiny_sweep_study("signal", {{"/fluid/artificial_viscosity", {0.02}}}, 0.04));
  ASSERT_GT(id, 0) << server.log();
  WorkerProcess first(server.port(), token, dir / "first.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         first.log().find(": running on") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const auto stopped = std::chrono::steady_clock::now();
  const int status = first.stop(SIGTERM);
  ASSERT_TRUE(WIFEXITED(status)) << first.log();
  EXPECT_EQ(WEXITSTATUS(status), 130) << first.log();
  EXPECT_NE(first.log().find("handed back to the server's queue"), std::string::npos)
      << first.log();
  WorkerProcess second(server.port(), token, dir / "second.log");
  EXPECT_EQ(wait_for_status(c, id, "complete", 30)["status"], "complete") << server.log();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count(),
            30.0);
  EXPECT_EQ(count_trials(db, "attempts = 2 AND status = 'complete'"), "1");
}

TEST(ServerWorkers, AServerWithoutRemoteSlotsOrTokenTakesNoWorkers) {
  const fs::path dir = server_work_dir("workers_none");
  const fs::path token = token_file(dir);
  ServerProcess plain(dir / "s.db", {"--token-file", token.string()}, dir / "plain.log");
  ASSERT_GT(plain.port(), 0) << plain.log();
  httplib::Client c = plain.client();
  c.set_bearer_token_auth("s3cret-workers");
  const auto r = c.Post("/api/workers/claim", json{{"worker", "w"}}.dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 409);
  EXPECT_NE(r->body.find("--remote-slots"), std::string::npos) << r->body;
  // --remote-slots without a token is refused at start, by name.
  const CliResult refused =
      run_shelter("serve --db " + (dir / "t.db").string() + " --port 0 --remote-slots 2", dir);
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.output.find("--remote-slots: needs --token-file"), std::string::npos)
      << refused.output;
}

}  // namespace
