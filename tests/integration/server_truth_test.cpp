// The API tells the truth, on real stores and a real server on 127.0.0.1: a study
// whose evaluation throws ends `failed` with the message (the API, `studies show`), is not run
// again at the next start, and runs again only when retried (API and CLI); `best` of an
// optimisation is what `shelter optimize` printed, of a sweep the best trial by its first
// record (or ?best_by); the scene the cost cap judged is the scene that ran (by hash).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <thread>

#include "server_harness.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace shelter::test;

const char* const kBow = "/shelter/hull/bow/length";

httplib::Headers bearer(const std::string& token) {
  return {{"Authorization", "Bearer " + token}};
}

json tiny_bow_study(const std::string& name, int evals) {
  json spec = tiny_optimize_study(name, {{kBow, {{"min", 0.0}, {"max", 0.45}}}});
  spec["max_evals"] = evals;
  return spec;
}

json get_study(httplib::Client& c, long long id, const std::string& query = "") {
  return body_json(c.Get("/api/studies/" + std::to_string(id) + query));
}

TEST(ServerTruth, AStudyWhoseEvaluationThrowsEndsFailedAndRunsAgainOnlyWhenRetried) {
  const fs::path dir = server_work_dir("failed");
  const fs::path db = dir / "s.db";
  std::ofstream(dir / "token") << "tok\n";
  const std::vector<std::string> flags = {"--workers", "1", "--token-file",
                                          (dir / "token").string()};
  long long id = 0;
  {
    // The real server with ThrowingEvaluatorDouble around the solver: evaluation 2 throws.
    ServerProcess doubled(db, flags, dir / "double.log", SHELTER_THROWING_SERVE);
    ASSERT_GT(doubled.port(), 0) << doubled.log();
    httplib::Client c = doubled.client();
    const auto posted = c.Post("/api/studies", bearer("tok"), tiny_bow_study("throws", 4).dump(),
                               "application/json");
    ASSERT_TRUE(posted);
    ASSERT_EQ(posted->status, 201) << posted->body;
    id = body_json(posted)["id"].get<long long>();
    const json failed = wait_for_status(c, id, "failed", 120);
    ASSERT_EQ(failed["status"], "failed") << failed.dump(2) << doubled.log();
    EXPECT_NE(failed["error"].get<std::string>().find("ThrowingEvaluatorDouble: evaluation 2"),
              std::string::npos)
        << failed.dump(2);
    const json listed = body_json(c.Get("/api/studies"));
    EXPECT_EQ(listed["studies"][0]["status"], "failed");
    EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE status = 'running'"), "0");
    // Retried through the API: it runs again (and the double throws again).
    EXPECT_EQ(c.Post("/api/studies/" + std::to_string(id) + "/retry", "", "text/plain")->status,
              401);
    const auto retried =
        c.Post("/api/studies/" + std::to_string(id) + "/retry", bearer("tok"), "", "text/plain");
    ASSERT_TRUE(retried);
    EXPECT_EQ(retried->status, 200) << retried->body;
    EXPECT_EQ(body_json(retried)["status"], "queued");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    std::regex twice("study " + std::to_string(id) + " failed:[^\n]*\n(.|\n)*study " +
                     std::to_string(id) + " failed:");
    while (!std::regex_search(doubled.log(), twice) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_TRUE(std::regex_search(doubled.log(), twice)) << doubled.log();
    EXPECT_EQ(wait_for_status(c, id, "failed", 30)["status"], "failed");
    EXPECT_EQ(WEXITSTATUS(doubled.stop(SIGTERM)), 0) << doubled.log();
  }
  const std::string trials =
      query_scalar(db, "SELECT count(*) || '/' || sum(attempts) FROM trials");
  EXPECT_EQ(trials, "1/1");  // evaluation 1 ran once, then was replayed; 2 never started
  // `studies show` says what the API said.
  const auto shown =
      run_shelter("studies show " + std::to_string(id) + " --db " + db.string(), dir);
  EXPECT_NE(shown.output.find("status    failed: ThrowingEvaluatorDouble: evaluation 2"),
            std::string::npos)
      << shown.output;
  {
    // A restart of the real server does not run it again.
    ServerProcess plain(db, flags, dir / "plain.log");
    ASSERT_GT(plain.port(), 0) << plain.log();
    EXPECT_NE(plain.log().find("0 studies resumed"), std::string::npos) << plain.log();
    httplib::Client c = plain.client();
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    EXPECT_EQ(get_study(c, id)["status"], "failed");
    EXPECT_EQ(query_scalar(db, "SELECT count(*) || '/' || sum(attempts) FROM trials"), trials);
    EXPECT_EQ(WEXITSTATUS(plain.stop(SIGTERM)), 0) << plain.log();
  }
  // `shelter studies retry` queues it; the next start runs it to its end.
  const auto retry =
      run_shelter("studies retry " + std::to_string(id) + " --db " + db.string(), dir);
  ASSERT_EQ(retry.code, 0) << retry.output;
  ServerProcess plain(db, flags, dir / "again.log");
  ASSERT_GT(plain.port(), 0) << plain.log();
  EXPECT_NE(plain.log().find("1 studies resumed"), std::string::npos) << plain.log();
  httplib::Client c = plain.client();
  const json done = wait_for_status(c, id, "complete", 120);
  ASSERT_EQ(done["status"], "complete") << done.dump(2) << plain.log();
  EXPECT_TRUE(done["error"].is_null());
  EXPECT_TRUE(done["best"].is_object()) << done.dump(2);
  EXPECT_EQ(query_scalar(db, "SELECT attempts FROM trials WHERE number = 0"), "1");
  EXPECT_EQ(c.Post("/api/studies/" + std::to_string(id) + "/retry", bearer("tok"), "", "text/plain")
                ->status,
            409);
  fs::remove_all(dir);
}

TEST(ServerTruth, BestIsWhatShelterOptimizePrintedAndASweepsBestTrialByItsFirstRecord) {
  const fs::path dir = server_work_dir("best");
  const fs::path db = dir / "s.db";
  json spec = tiny_bow_study("best", 4);
  spec["constraints"] = {"fx_max <= 1000"};
  std::ofstream(dir / "best.study.json") << spec.dump(2);
  const auto printed = run_shelter(
      "optimize " + (dir / "best.study.json").string() + " --db " + db.string() + " --threads 1",
      dir);
  ASSERT_EQ(printed.code, 0) << printed.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      printed.output, m,
      std::regex(
          R"(best design \(search\): trial (\d+) \(search, dp = ([^ ]+) m\)\n  design     /shelter/hull/bow/length=([^\n]+)\n  objective  ([^\n]+)\n)")))
      << printed.output;
  const int trial = std::stoi(m[1].str());
  const std::string bow = m[3].str(), objective = m[4].str();
  ASSERT_TRUE(std::regex_search(printed.output, m,
                                std::regex(R"(constraint fx_max <= 1000 +margin ([^ ]+) \(met\))")))
      << printed.output;
  const double margin = std::stod(m[1].str());

  ServerProcess server(db, {"--workers", "1"}, dir / "serve.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  const json study = get_study(c, 1);
  ASSERT_EQ(study["status"], "complete") << study.dump(2);
  const json& best = study["best"];
  ASSERT_TRUE(best.is_object()) << study.dump(2);
  char buf[64];
  EXPECT_EQ(best["trial"], trial);
  EXPECT_EQ(best["phase"], "search");
  std::snprintf(buf, sizeof(buf), "%.6g", best["objective"].get<double>());
  EXPECT_EQ(buf, objective);
  std::snprintf(buf, sizeof(buf), "%.6g", best["params"][kBow].get<double>());
  EXPECT_EQ(buf, bow);
  EXPECT_EQ(best["metrics"]["fx_max"], best["objective"]);
  EXPECT_TRUE(best["feasible"].get<bool>());
  ASSERT_EQ(best["constraints"].size(), 1u) << best.dump(2);
  EXPECT_EQ(best["constraints"][0]["constraint"], "fx_max <= 1000");
  EXPECT_NEAR(best["constraints"][0]["margin"].get<double>(), margin, 1e-6 * std::abs(margin));
  EXPECT_TRUE(best["refined"].is_array());
  const json row =
      body_json(c.Get("/api/trials/" + std::to_string(best["trial_id"].get<long long>())));
  EXPECT_EQ(row["trial"], trial);
  EXPECT_EQ(get_study(c, 1, "?best_by=fx_max")["error"], "bad query parameter");

  // A sweep: the best trial by its first recorded metric (front_x_max), lowest by default.
  const auto posted = c.Post(
      "/api/studies",
      tiny_sweep_study("best_sweep", {{"/fluid/artificial_viscosity", {0.01, 0.05, 0.2}}}, 0.02)
          .dump(),
      "application/json");
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 201) << posted->body;
  const long long sid = body_json(posted)["id"].get<long long>();
  ASSERT_EQ(wait_for_status(c, sid, "complete", 120)["status"], "complete") << server.log();
  const json trials = body_json(c.Get("/api/studies/" + std::to_string(sid) + "/trials"))["trials"];
  ASSERT_EQ(trials.size(), 3u);
  auto arg = [&](bool lowest) {
    std::size_t k = 0;
    for (std::size_t i = 1; i < trials.size(); ++i) {
      const double v = trials[i]["metrics"]["front_x_max"], b = trials[k]["metrics"]["front_x_max"];
      if (lowest ? v < b : v > b) k = i;
    }
    return trials[k];
  };
  const json low = get_study(c, sid)["best"];
  EXPECT_EQ(low["by"], "front_x_max");
  EXPECT_EQ(low["direction"], "min");
  EXPECT_EQ(low["trial"], arg(true)["trial"]) << low.dump(2);
  EXPECT_EQ(low["value"], arg(true)["metrics"]["front_x_max"]);
  EXPECT_EQ(low["params"], arg(true)["params"]);
  const json high = get_study(c, sid, "?best_by=front_x_max&best_direction=max")["best"];
  EXPECT_EQ(high["direction"], "max");
  EXPECT_EQ(high["trial"], arg(false)["trial"]) << high.dump(2);
  const auto bad = c.Get("/api/studies/" + std::to_string(sid) + "?best_direction=up");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(body_json(bad)["details"][0]["path"], "?best_direction");
  EXPECT_EQ(WEXITSTATUS(server.stop(SIGTERM)), 0) << server.log();
  fs::remove_all(dir);
}

TEST(ServerTruth, TheSceneTheCostCapJudgedIsTheSceneThatRan) {
  const fs::path dir = server_work_dir("judged");
  const fs::path db = dir / "s.db";
  ServerProcess server(db, {"--workers", "1"}, dir / "serve.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  // An optimisation: the cost cap judges its first design, the trial NLopt asks for first.
  const auto opt =
      c.Post("/api/studies", tiny_bow_study("judged_opt", 2).dump(), "application/json");
  ASSERT_TRUE(opt);
  ASSERT_EQ(opt->status, 201) << opt->body;
  const long long oid = body_json(opt)["id"].get<long long>();
  const std::string judged = body_json(opt)["estimate"]["scene_hash"];
  EXPECT_EQ(judged.size(), 64u) << opt->body;
  // A sweep: the costliest of its points (the finest dp) is judged.
  const auto sweep =
      c.Post("/api/studies",
             tiny_sweep_study("judged_sweep", {{"/resolution/dp", {0.005, 0.0045}}}).dump(),
             "application/json");
  ASSERT_TRUE(sweep);
  ASSERT_EQ(sweep->status, 201) << sweep->body;
  const long long sid = body_json(sweep)["id"].get<long long>();
  const std::string judged_sweep = body_json(sweep)["estimate"]["scene_hash"];
  ASSERT_EQ(wait_for_status(c, oid, "complete", 120)["status"], "complete") << server.log();
  ASSERT_EQ(wait_for_status(c, sid, "complete", 120)["status"], "complete") << server.log();
  for (const auto& [id, hash, number] :
       {std::tuple{oid, judged, 0}, std::tuple{sid, judged_sweep, 1}}) {
    const json trials =
        body_json(c.Get("/api/studies/" + std::to_string(id) + "/trials"))["trials"];
    ASSERT_GT(trials.size(), static_cast<std::size_t>(number));
    const json& t = trials[static_cast<std::size_t>(number)];
    EXPECT_EQ(t["scene_hash"], hash) << t.dump(2);
    const json ran = body_json(c.Get("/api/trials/" + std::to_string(t["id"].get<long long>())));
    EXPECT_EQ(ran["summary"]["scene_hash"], hash) << "study " << id;
  }
  EXPECT_EQ(WEXITSTATUS(server.stop(SIGTERM)), 0) << server.log();
  fs::remove_all(dir);
}

}  // namespace
