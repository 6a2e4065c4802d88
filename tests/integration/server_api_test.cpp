// `shelter serve` as a client sees it, on a 127.0.0.1 port with a real SQLite file: a sweep
// submitted, followed and read back (the numbers of `shelter studies export`), when studies
// started and finished, 200 concurrent reads while a study runs, a SIGKILL mid-study and a
// restart, a graceful stop.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <barrier>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "server_harness.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace shelter::test;

std::string run_cli(const std::string& args, const fs::path& out) {
  const std::string cmd = std::string(SHELTER_BINARY) + " " + args + " > " + out.string();
  if (std::system(cmd.c_str()) != 0) return "";
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string c; std::getline(in, c, ',');) out.push_back(c);
  return out;
}

TEST(Server, ASubmittedSweepRunsAndItsNumbersEqualTheExport) {
  const fs::path dir = server_work_dir("api");
  const fs::path db = dir / "s.db";
  ServerProcess server(db, {"--workers", "1"}, dir / "serve.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  const auto posted =
      c.Post("/api/studies",
             tiny_sweep_study("api", {{"/fluid/artificial_viscosity", {0.01, 0.02, 0.03}}}).dump(),
             "application/json");
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 201) << posted->body;
  const long long id = body_json(posted)["id"].get<long long>();
  EXPECT_EQ(posted->get_header_value("Location"), "/api/studies/" + std::to_string(id));

  const json study = wait_for_status(c, id, "complete", 120);
  ASSERT_EQ(study["status"], "complete") << study.dump(2) << server.log();
  EXPECT_EQ(study["progress"]["total"], 3);
  EXPECT_EQ(study["progress"]["complete"], 3);
  EXPECT_EQ(study["progress"]["fraction"], 1.0);
  EXPECT_EQ(study["parameters"], json({"/fluid/artificial_viscosity"}));
  const json listed = body_json(c.Get("/api/studies"));
  ASSERT_EQ(listed["studies"].size(), 1u);
  EXPECT_EQ(listed["studies"][0]["status"], "complete");

  const json trials = body_json(c.Get("/api/studies/" + std::to_string(id) + "/trials"))["trials"];
  ASSERT_EQ(trials.size(), 3u);
  const json exported = json::parse(
      run_cli("studies export " + std::to_string(id) + " --format json --db " + db.string(),
              dir / "export.json"));
  ASSERT_EQ(exported["trials"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    json api = trials[i];
    EXPECT_EQ(api["study_id"], id);
    api.erase("id");
    api.erase("study_id");
    EXPECT_EQ(api, exported["trials"][i]) << "trial " << i;
    EXPECT_GT(exported["trials"][i]["metrics"]["front_x_max"].get<double>(), 0.05);
  }
  const json after = body_json(c.Get("/api/studies/" + std::to_string(id) + "/trials?after=0"));
  ASSERT_EQ(after["trials"].size(), 2u);
  EXPECT_EQ(after["trials"][0]["trial"], 1);
  EXPECT_EQ(body_json(c.Get("/api/studies/" + std::to_string(id) +
                            "/trials?status=complete,failed"))["trials"]
                .size(),
            3u);
  EXPECT_EQ(
      body_json(c.Get("/api/studies/" + std::to_string(id) + "/trials?status=failed"))["trials"]
          .size(),
      0u);

  const long long tid = trials[1]["id"].get<long long>();
  const json trial = body_json(c.Get("/api/trials/" + std::to_string(tid)));
  EXPECT_EQ(trial["metrics"], exported["trials"][1]["metrics"]);
  ASSERT_TRUE(trial["summary"].is_object()) << trial.dump();
  EXPECT_EQ(trial["summary"]["status"], "ok");
  EXPECT_EQ(trial["summary"]["scene_hash"], exported["trials"][1]["scene_hash"]);
  // the resolved scene it ran: every default filled in, this trial's grid value in it
  ASSERT_TRUE(trial["scene"].is_object()) << trial.dump();
  EXPECT_EQ(trial["scene"]["fluid"]["artificial_viscosity"],
            trials[1]["params"]["/fluid/artificial_viscosity"]);
  EXPECT_TRUE(trial["scene"]["resolution"].contains("h_over_dp"));
  // The cost estimate that gates submissions is within a factor of two of what the run
  // took; the solver's particle estimate errs high (1.6x here: a thin periodic slab).
  const json estimate = body_json(posted)["estimate"];
  const double particles = trial["summary"]["particles"]["fluid"].get<double>() +
                           trial["summary"]["particles"]["wall"].get<double>();
  const double steps = trial["summary"]["steps"].get<double>();
  EXPECT_GE(estimate["particles"].get<double>(), particles) << estimate.dump();
  EXPECT_LT(estimate["particles"].get<double>(), 2.0 * particles) << estimate.dump();
  std::printf("[ cost ] estimate %s; ran %.0f particles, %.0f steps\n", estimate.dump().c_str(),
              particles, steps);
  EXPECT_GT(estimate["steps"].get<double>(), 0.5 * steps) << estimate.dump();
  EXPECT_LT(estimate["steps"].get<double>(), 2.0 * steps) << estimate.dump();

  // The whole series as CSV: the rows `studies export --series` gives for this trial.
  const auto all = lines_of(run_cli(
      "studies export " + std::to_string(id) + " --series --db " + db.string(), dir / "s.csv"));
  ASSERT_GT(all.size(), 1u);
  std::vector<std::string> expected = {all[0]};
  for (const auto& line : all)
    if (line.rfind("1,", 0) == 0) expected.push_back(line);
  const auto csv = c.Get("/api/trials/" + std::to_string(tid) + "/series.csv");
  ASSERT_TRUE(csv);
  EXPECT_EQ(csv->get_header_value("Content-Type"), "text/csv");
  const auto api_lines = lines_of(csv->body);
  EXPECT_EQ(api_lines, expected);
  ASSERT_GE(api_lines.size(), 4u);

  // Named columns as JSON: the same doubles as the CSV cells, "t" always included.
  const json series =
      body_json(c.Get("/api/trials/" + std::to_string(tid) + "/series?names=front_x"));
  EXPECT_EQ(series["names"], json({"t", "front_x"}));
  const auto header = cells_of(api_lines[0]);
  const auto col = std::find(header.begin(), header.end(), "front_x") - header.begin();
  ASSERT_LT(static_cast<std::size_t>(col), header.size());
  ASSERT_EQ(series["series"]["front_x"].size(), api_lines.size() - 1);
  for (std::size_t r = 1; r < api_lines.size(); ++r) {
    const auto cells = cells_of(api_lines[r]);
    EXPECT_EQ(series["series"]["t"][r - 1].get<double>(), std::stod(cells[1]));
    EXPECT_EQ(series["series"]["front_x"][r - 1].get<double>(),
              std::stod(cells[static_cast<std::size_t>(col)]));
  }
  // The same spec again is the stored study: 200, nothing queued or written.
  const std::string rows = query_scalar(db, "SELECT count(*) || '/' || sum(attempts) FROM trials");
  const auto again =
      c.Post("/api/studies",
             tiny_sweep_study("api", {{"/fluid/artificial_viscosity", {0.01, 0.02, 0.03}}}).dump(),
             "application/json");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200) << again->body;
  EXPECT_EQ(body_json(again)["id"], id);
  EXPECT_EQ(body_json(again)["created"], false);
  EXPECT_EQ(body_json(again)["status"], "complete");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) || '/' || sum(attempts) FROM trials"), rows);
  EXPECT_EQ(rows, "3/3");
  const json health = body_json(c.Get("/api/health"));
  EXPECT_EQ(health["queue_length"], 0);
  EXPECT_EQ(health["workers"], 1);
  EXPECT_EQ(health["workers_busy"], 0);
  EXPECT_EQ(WEXITSTATUS(server.stop(SIGTERM)), 0) << server.log();
  fs::remove_all(dir);
}

TEST(Server, ASubmittedOptimisationRunsEveryEvaluationAsATrial) {
  const fs::path dir = server_work_dir("optimize");
  const fs::path db = dir / "s.db";
  ServerProcess server(db, {"--workers", "1"}, dir / "serve.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  // Four evaluations of bow length on the tiny streamline scene.
  json spec =
      tiny_optimize_study("served", {{"/shelter/hull/bow/length", {{"min", 0.0}, {"max", 0.45}}}});
  spec["max_evals"] = 4;
  // The answer and the runner-up at three spacings, the finest the search's own (cache hits),
  // and each once more for its run-to-run scatter.
  spec["verify"] = {{"designs", 2}, {"dp", {0.04, 0.035, 0.03}}};
  const long long id = submit_study(c, spec);
  ASSERT_GT(id, 0) << server.log();
  const json study = wait_for_status(c, id, "complete", 240);
  ASSERT_EQ(study["status"], "complete") << study.dump(2) << server.log();
  const auto trials = c.Get(("/api/studies/" + std::to_string(id) + "/trials").c_str());
  ASSERT_TRUE(trials);
  ASSERT_EQ(trials->status, 200);
  const json list = body_json(trials);
  const json& rows = list.is_array() ? list : list["trials"];
  int verify = 0;
  for (const auto& t : rows) verify += t["phase"] == "verify";
  EXPECT_EQ(verify, 8);
  EXPECT_GE(rows.size(), 2u + 8u);
  EXPECT_LE(rows.size(), 4u + 8u);
  for (const auto& t : rows) EXPECT_EQ(t["status"], "complete") << t.dump();
  // The answer as the API gives it carries its band and the verdict on its margin.
  const json& v = study["best"]["verification"];
  ASSERT_EQ(v["designs"].size(), 2u) << study["best"].dump(2);
  EXPECT_EQ(v["verdict"], v["margin"].get<double>() > v["combined"].get<double>()
                              ? "distinguishable"
                              : "within the grid error");
  EXPECT_EQ(study["best"]["uncertainty"], v["designs"][0]["objective"]["uncertainty"]);
  EXPECT_EQ(study["best"]["verified_objective"], v["designs"][0]["objective"]["value"]);
  for (const auto& d : v["designs"]) {
    const json& o = d["objective"];
    ASSERT_TRUE(o["scatter"].is_number()) << d.dump();
    EXPECT_NEAR(o["uncertainty"].get<double>(),
                std::hypot(o["grid_uncertainty"].get<double>(), o["scatter"].get<double>()), 1e-9);
  }
  // The same numbers as the CLI's export of the same file.
  const json exported = json::parse(
      run_cli("studies export " + std::to_string(id) + " --format json --db " + db.string(),
              dir / "export.json"));
  EXPECT_EQ(exported["trials"].size(), rows.size()) << exported.dump().substr(0, 400);
  fs::remove_all(dir);
}

double unix_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// One worker, three studies submitted together: the first runs (its finish time null until it
// has ended), the second waits behind it, the third is cancelled before it starts.
TEST(Server, AStudyCarriesWhenItStartedAndFinishesOnlyOnceItHasEnded) {
  const fs::path dir = server_work_dir("times");
  const fs::path db = dir / "s.db";
  ServerProcess server(db, {"--workers", "1"}, dir / "serve.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  const double t0 = unix_seconds();
  const long long first = submit_study(
      c, tiny_sweep_study("first", {{"/fluid/artificial_viscosity", {0.01, 0.02, 0.03}}}, 0.03));
  const long long second =
      submit_study(c, tiny_sweep_study("second", {{"/fluid/artificial_viscosity", {0.01}}}, 0.02));
  const long long third =
      submit_study(c, tiny_sweep_study("third", {{"/fluid/artificial_viscosity", {0.04}}}, 0.02));
  ASSERT_GT(first, 0);
  ASSERT_GT(second, 0);
  ASSERT_GT(third, 0);
  const auto view = [&](long long id) {
    return body_json(c.Get("/api/studies/" + std::to_string(id)));
  };

  // Waiting behind the first: created, not started, not finished.
  const json waiting = view(third);
  ASSERT_EQ(waiting["status"], "queued") << waiting.dump();
  EXPECT_GE(waiting["created_at"].get<double>(), t0 - 1);
  EXPECT_LE(waiting["created_at"].get<double>(), unix_seconds());
  EXPECT_TRUE(waiting["started_at"].is_null()) << waiting.dump();
  EXPECT_TRUE(waiting["finished_at"].is_null()) << waiting.dump();
  // Cancelled before any trial ran: it finished then, and never started.
  const double cancel_at = unix_seconds();
  const auto cancelled =
      c.Post("/api/studies/" + std::to_string(third) + "/cancel", "", "text/plain");
  ASSERT_TRUE(cancelled);
  ASSERT_EQ(cancelled->status, 200) << cancelled->body;
  const json ended = view(third);
  EXPECT_EQ(ended["status"], "cancelled");
  EXPECT_TRUE(ended["started_at"].is_null()) << ended.dump();
  ASSERT_TRUE(ended["finished_at"].is_number()) << ended.dump();
  EXPECT_GE(ended["finished_at"].get<double>(), cancel_at);
  EXPECT_LE(ended["finished_at"].get<double>(), unix_seconds());

  // While the first runs, no read has a finish; once its first trial is claimed, every read has
  // that same start (the study is `running` a moment before it claims one).
  int running_reads = 0;
  json done, start;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    done = view(first);
    if (done["status"] == "complete") break;
    EXPECT_TRUE(done["finished_at"].is_null()) << done.dump();
    if (!start.is_null()) {
      EXPECT_EQ(done["started_at"], start) << done.dump();
    }
    if (done["started_at"].is_number()) {
      start = done["started_at"];
      if (done["status"] == "running") ++running_reads;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double t_end = unix_seconds();
  ASSERT_EQ(done["status"], "complete") << done.dump() << server.log();
  EXPECT_GT(running_reads, 0) << "the study ended before a read saw it running";
  if (!start.is_null()) {
    EXPECT_EQ(done["started_at"], start);
  }
  ASSERT_TRUE(done["started_at"].is_number()) << done.dump();
  ASSERT_TRUE(done["finished_at"].is_number()) << done.dump();
  const double created = done["created_at"].get<double>(),
               started = done["started_at"].get<double>(),
               finished = done["finished_at"].get<double>();
  EXPECT_LE(t0 - 1, created);
  EXPECT_LE(created, started);
  EXPECT_LE(started, finished);
  EXPECT_LE(finished, t_end);
  // One worker runs the trials one after another between the first start and the last end: the
  // duration is at least their summed run times, little more, and at most the time the test
  // waited.
  const json trials = body_json(c.Get("/api/studies/" + std::to_string(first) + "/trials"));
  ASSERT_EQ(trials["trials"].size(), 3u) << trials.dump();
  double run_s = 0;
  for (const auto& t : trials["trials"]) run_s += t["wall_s"].get<double>();
  EXPECT_GT(run_s, 0.1);
  EXPECT_GE(finished - started, run_s - 0.01);
  EXPECT_LE(finished - started, run_s + 2.0);  // claiming and storing 3 trials: well under 2 s
  EXPECT_LE(finished - started, t_end - t0);
  std::printf("[ times ] 3 trials ran %.2f s in all; the study took %.2f s from its first start\n",
              run_s, finished - started);
  // The list carries the same times.
  const json listed = body_json(c.Get("/api/studies"));
  ASSERT_EQ(listed["studies"].size(), 3u);
  EXPECT_EQ(listed["studies"][0]["started_at"], done["started_at"]);
  EXPECT_EQ(listed["studies"][0]["finished_at"], done["finished_at"]);
  EXPECT_EQ(listed["studies"][2]["finished_at"], ended["finished_at"]);

  // The second waited for the one worker: it started after the first had finished.
  const json after = wait_for_status(c, second, "complete", 60);
  ASSERT_EQ(after["status"], "complete") << after.dump() << server.log();
  EXPECT_GE(after["started_at"].get<double>(), finished);
  EXPECT_GE(after["finished_at"].get<double>(), after["started_at"].get<double>());
  EXPECT_EQ(WEXITSTATUS(server.stop(SIGTERM)), 0) << server.log();
  fs::remove_all(dir);
}

TEST(Server, TwoHundredConcurrentReadsWhileAStudyRunsAllSucceed) {
  const fs::path dir = server_work_dir("load");
  const fs::path db = dir / "s.db";
  ServerProcess server(db, {"--workers", "1", "--http-threads", "8"}, dir / "serve.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  const long long id = submit_study(
      c,
      tiny_sweep_study("load", {{"/fluid/artificial_viscosity", {0.01, 0.02, 0.03, 0.04}}}, 0.05));
  ASSERT_GT(id, 0);
  ASSERT_EQ(wait_for_status(c, id, "running", 30)["status"], "running");
  const std::vector<std::string> paths = {"/api/health", "/api/studies",
                                          "/api/studies/" + std::to_string(id),
                                          "/api/studies/" + std::to_string(id) + "/trials"};
  constexpr int kRequests = 200;
  std::vector<double> latency_ms(kRequests, -1);
  std::vector<int> status(kRequests, 0);
  std::barrier start(kRequests);
  std::vector<std::thread> clients;
  for (int i = 0; i < kRequests; ++i)
    clients.emplace_back([&, i] {
      httplib::Client one = server.client();
      start.arrive_and_wait();
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = one.Get(paths[static_cast<std::size_t>(i) % paths.size()]);
      latency_ms[static_cast<std::size_t>(i)] =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      status[static_cast<std::size_t>(i)] = r ? r->status : -1;
    });
  for (auto& t : clients) t.join();
  EXPECT_EQ(std::count(status.begin(), status.end(), 200), kRequests);
  const json during = body_json(c.Get("/api/studies/" + std::to_string(id)));
  EXPECT_NE(during["status"], "complete") << "the study ended before the reads: no load";
  std::sort(latency_ms.begin(), latency_ms.end());
  const double p50 = latency_ms[kRequests / 2], p99 = latency_ms[kRequests * 99 / 100];
  std::printf(
      "[ perf ] %d concurrent GETs while a study runs: p50 %.1f ms, p99 %.1f ms, "
      "max %.1f ms\n",
      kRequests, p50, p99, latency_ms.back());
  RecordProperty("p50_ms", std::to_string(p50));
  RecordProperty("p99_ms", std::to_string(p99));
  EXPECT_EQ(body_json(c.Post("/api/studies/" + std::to_string(id) + "/cancel", "", "text/plain"))
                .value("id", 0LL),
            id);
  EXPECT_EQ(WEXITSTATUS(server.stop(SIGTERM)), 0) << server.log();
  fs::remove_all(dir);
}

TEST(Server, KilledMidStudyThenRestartedFinishesEveryTrialExactlyOnce) {
  const fs::path dir = server_work_dir("kill");
  const fs::path db = dir / "s.db";
  const json spec = tiny_sweep_study(
      "kill", {{"/fluid/artificial_viscosity", {{"from", 0.01}, {"to", 0.06}, {"steps", 6}}}});
  long long id = 0;
  {
    ServerProcess server(db, {"--workers", "1"}, dir / "first.log");
    ASSERT_GT(server.port(), 0) << server.log();
    httplib::Client c = server.client();
    id = submit_study(c, spec);
    ASSERT_GT(id, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (query_scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'") < "2" &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(150));  // into the next trial
    const int status = server.stop(SIGKILL);
    ASSERT_TRUE(WIFSIGNALED(status)) << server.log();
  }
  const std::string done_at_kill =
      query_scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'");
  EXPECT_GE(done_at_kill, "2");
  EXPECT_LT(done_at_kill, "6") << "the kill came after the study ended";
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE status = 'running'"), "1");

  ServerProcess again(db, {"--workers", "1"}, dir / "second.log");
  ASSERT_GT(again.port(), 0) << again.log();
  EXPECT_NE(again.log().find("1 studies resumed"), std::string::npos) << again.log();
  httplib::Client c = again.client();
  const json study = wait_for_status(c, id, "complete", 120);
  ASSERT_EQ(study["status"], "complete") << study.dump(2) << again.log();
  EXPECT_EQ(query_scalar(db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM studies"), "1");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials"), "6");
  EXPECT_EQ(query_scalar(db, "SELECT count(DISTINCT number) FROM trials"), "6");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'"), "6");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM series"), "6");
  EXPECT_EQ(query_scalar(db, "SELECT count(DISTINCT trial_id) FROM metrics"), "6");
  // Only the trial the kill interrupted ran twice; no finished trial ran again.
  EXPECT_EQ(query_scalar(db, "SELECT sum(attempts) FROM trials"), "7");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE attempts = 2"), "1");
  EXPECT_EQ(WEXITSTATUS(again.stop(SIGTERM)), 0) << again.log();
  fs::remove_all(dir);
}

TEST(Server, SigtermLetsTheRunningTrialFinishAndRequeuesTheRest) {
  const fs::path dir = server_work_dir("term");
  const fs::path db = dir / "s.db";
  const json spec =
      tiny_sweep_study("term", {{"/fluid/artificial_viscosity", {0.01, 0.02, 0.03, 0.04}}}, 0.02);
  long long id = 0;
  {
    ServerProcess server(db, {"--workers", "1", "--grace-s", "60"}, dir / "first.log");
    ASSERT_GT(server.port(), 0) << server.log();
    httplib::Client c = server.client();
    id = submit_study(c, spec);
    ASSERT_GT(id, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (query_scalar(db, "SELECT count(*) FROM trials WHERE status = 'running'") != "1" &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const int status = server.stop(SIGTERM);
    ASSERT_TRUE(WIFEXITED(status)) << server.log();
    EXPECT_EQ(WEXITSTATUS(status), 0) << server.log();
  }
  // The running trial finished within the grace period; nothing is left running or
  // cancelled, and what did not start is queued for the next start.
  const std::string complete =
      query_scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'");
  EXPECT_GE(complete, "1");
  EXPECT_LT(complete, "4");
  EXPECT_EQ(query_scalar(db,
                         "SELECT count(*) FROM trials WHERE status IN ('running', "
                         "'cancelled')"),
            "0");
  EXPECT_EQ(query_scalar(db, "SELECT sum(attempts) FROM trials"), complete);
  ServerProcess again(db, {"--workers", "1"}, dir / "second.log");
  ASSERT_GT(again.port(), 0) << again.log();
  httplib::Client c = again.client();
  EXPECT_EQ(wait_for_status(c, id, "complete", 120)["status"], "complete") << again.log();
  EXPECT_EQ(query_scalar(db, "SELECT sum(attempts) FROM trials"), "4");
  fs::remove_all(dir);
}

}  // namespace
