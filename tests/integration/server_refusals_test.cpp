// What `shelter serve` refuses, and that a refused request leaves the store as it was: each
// error class with its status and JSON shape, the bearer token, and static-file paths that
// try to leave web/.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>

#include "server_harness.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace shelter::test;

/// Checks the error shape {"error": text, "details": [{"path", "message"}...]}.
void expect_error(const httplib::Result& r, int status, const std::string& detail_path = "") {
  ASSERT_TRUE(r) << "no reply";
  EXPECT_EQ(r->status, status) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
  const json body = body_json(r);
  ASSERT_TRUE(body.is_object()) << r->body;
  EXPECT_TRUE(body["error"].is_string() && !body["error"].get<std::string>().empty()) << r->body;
  ASSERT_TRUE(body["details"].is_array()) << r->body;
  for (const auto& d : body["details"]) {
    EXPECT_TRUE(d["path"].is_string()) << r->body;
    EXPECT_TRUE(d["message"].is_string()) << r->body;
  }
  if (!detail_path.empty()) {
    bool found = false;
    for (const auto& d : body["details"]) found = found || d["path"] == detail_path;
    EXPECT_TRUE(found) << "no detail at " << detail_path << ": " << r->body;
  }
}

/// The store as it was before the refused requests; each one must leave it so.
struct Unchanged {
  fs::path db;
  std::string before;
  /// The error checks of expect_error, then the store compared with `before`.
  void refused(const httplib::Result& r, int status, const std::string& detail_path = "") const {
    expect_error(r, status, detail_path);
    EXPECT_EQ(store_fingerprint(db), before) << "status " << status << " " << detail_path;
  }
};

httplib::Headers bearer(const std::string& token) {
  return {{"Authorization", "Bearer " + token}};
}

TEST(ServerRefusals, EveryErrorClassHasItsStatusAndShapeAndWritesNothing) {
  const fs::path dir = server_work_dir("errors");
  const fs::path db = dir / "s.db";
  std::ofstream(dir / "token") << "s3cret\n";
  ServerProcess server(db,
                       {"--workers", "1", "--max-queue", "1", "--max-cost", "5e7", "--token-file",
                        (dir / "token").string()},
                       dir / "serve.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  const auto auth = bearer("s3cret");
  const json ok = tiny_sweep_study("ok", {{"/fluid/artificial_viscosity", {0.01}}}, 0.002);
  auto r = c.Post("/api/studies", auth, ok.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  ASSERT_EQ(wait_for_status(c, 1, "complete", 60)["status"], "complete");
  const Unchanged store{db, store_fingerprint(db)};
  ASSERT_NE(store.before.find("complete"), std::string::npos);

  // 400: not JSON; every problem of an invalid spec, each by its path; an optimisation.
  store.refused(c.Post("/api/studies", auth, "{not json", "application/json"), 400, "");
  json bad = tiny_sweep_study(
      "bad", {{"/fluid/artificial_viscosity", {{"from", 0.05}, {"to", 0.01}, {"steps", 3}}},
              {"/fluid/no_such_field", {1}}});
  bad["colour"] = "red";
  r = c.Post("/api/studies", auth, bad.dump(), "application/json");
  store.refused(r, 400, "/grid/~1fluid~1artificial_viscosity/to");
  store.refused(r, 400, "/colour");
  EXPECT_GE(body_json(r)["details"].size(), 2u) << r->body;
  json missing = json::object();
  missing["kind"] = "sweep";
  r = c.Post("/api/studies", auth, missing.dump(), "application/json");
  store.refused(r, 400, "/name");
  store.refused(r, 400, "/base_scene");
  store.refused(r, 400, "/grid");
  json optimise = ok;  // a sweep's document sent as an optimisation: checked as one
  optimise["kind"] = "optimize";
  store.refused(c.Post("/api/studies", auth, optimise.dump(), "application/json"), 400,
                "/variables");
  json unknown = ok;
  unknown["kind"] = "anneal";
  store.refused(c.Post("/api/studies", auth, unknown.dump(), "application/json"), 400, "/kind");
  json by_path = ok;
  by_path["base_scene"] = "../../etc/passwd";
  store.refused(c.Post("/api/studies", auth, by_path.dump(), "application/json"), 400,
                "/base_scene");
  // A design tsunami whose column is not calibrated: the server runs no calibration, and says
  // how to make one rather than run Ritter's first guess as if it were the asked bore.
  const json tsunami = {
      {"kind", "sweep"},
      {"name", "tsunami"},
      {"base_scene", "paper_rect_fixed_quick"},
      {"overrides", {{"/scale/lambda", 50}, {"/tsunami", {{"depth_m", 4.0}, {"speed_mps", 7.0}}}}},
      {"grid", {{"/fluid/artificial_viscosity", {0.02}}}}};
  r = c.Post("/api/studies", auth, tsunami.dump(), "application/json");
  store.refused(r, 400, "/base_scene");
  EXPECT_NE(r->body.find("not calibrated"), std::string::npos) << r->body;
  store.refused(c.Get("/api/studies/1/trials?after=x"), 400, "?after");
  store.refused(c.Get("/api/studies/1/trials?status=done"), 400, "?status");
  store.refused(c.Get("/api/trials/1/series?names=no_such"), 400, "?names");

  // 401: a mutating request without the token, or with a wrong one.
  store.refused(c.Post("/api/studies", ok.dump(), "application/json"), 401);
  store.refused(c.Post("/api/studies", bearer("wrong"), ok.dump(), "application/json"), 401);

  // 404: unknown ids and endpoints.
  store.refused(c.Get("/api/studies/99"), 404);
  store.refused(c.Get("/api/studies/abc"), 404);
  store.refused(c.Get("/api/studies/99999999999999999999999"), 404);
  store.refused(c.Get("/api/studies/99/trials"), 404);
  store.refused(c.Post("/api/studies/99/cancel", auth, "", "text/plain"), 404);
  store.refused(c.Get("/api/trials/99"), 404);
  store.refused(c.Get("/api/trials/99/series"), 404);
  store.refused(c.Get("/api/trials/99/series.csv"), 404);
  store.refused(c.Get("/api/nothing"), 404);

  // 405: a known path with a method it does not take.
  r = c.Delete("/api/studies/1", auth);
  store.refused(r, 405);
  EXPECT_EQ(r->get_header_value("Allow"), "GET");
  store.refused(c.Put("/api/studies", auth, ok.dump(), "application/json"), 405);
  store.refused(c.Post("/api/health", auth, "", "text/plain"), 405);
  store.refused(c.Get("/api/studies/1/cancel"), 405);

  // 413: a body over the 1 MiB default.
  store.refused(c.Post("/api/studies", auth, std::string((1 << 20) + 10, ' '), "application/json"),
                413);

  // 422: a trial whose estimated cost (particles x steps) is over the cap.
  const json costly =
      tiny_sweep_study("costly", {{"/fluid/artificial_viscosity", {0.01, 0.02}}}, 1.0);
  r = c.Post("/api/studies", auth, costly.dump(), "application/json");
  store.refused(r, 422, "/grid");
  EXPECT_EQ(body_json(r)["details"].size(), 2u) << r->body;
  // Also one whose cost is low but whose particle count alone is over the cap of 5 million.
  const json fine = tiny_sweep_study("fine", {{"/resolution/dp", {0.0003}}}, 1e-6);
  store.refused(c.Post("/api/studies", auth, fine.dump(), "application/json"), 422, "/grid");

  // 429: one study running and one waiting fill a queue of one.
  const json slow =
      tiny_sweep_study("slow", {{"/fluid/artificial_viscosity", {0.01, 0.02, 0.03}}}, 0.03);
  r = c.Post("/api/studies", auth, slow.dump(), "application/json");
  ASSERT_EQ(r->status, 201) << r->body;
  const long long slow_id = body_json(r)["id"].get<long long>();
  ASSERT_EQ(wait_for_status(c, slow_id, "running", 30)["status"], "running");
  const json waiting = tiny_sweep_study("waiting", {{"/fluid/artificial_viscosity", {0.05}}});
  r = c.Post("/api/studies", auth, waiting.dump(), "application/json");
  ASSERT_EQ(r->status, 201) << r->body;
  const long long waiting_id = body_json(r)["id"].get<long long>();
  EXPECT_EQ(body_json(c.Get("/api/health"))["queue_length"], 1);
  const json third = tiny_sweep_study("third", {{"/fluid/artificial_viscosity", {0.06}}});
  r = c.Post("/api/studies", auth, third.dump(), "application/json");
  expect_error(r, 429);
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM studies WHERE name = 'third'"), "0");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM studies"), "3");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials"), "5");
  EXPECT_EQ(body_json(c.Get("/api/health"))["queue_length"], 1);

  // Cancelling: the waiting study at once, the running one as its trial ends.
  r = c.Post("/api/studies/" + std::to_string(waiting_id) + "/cancel", auth, "", "text/plain");
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(body_json(r)["status"], "cancelled");
  r = c.Post("/api/studies/" + std::to_string(slow_id) + "/cancel", auth, "", "text/plain");
  ASSERT_EQ(r->status, 202) << r->body;
  EXPECT_EQ(wait_for_status(c, slow_id, "cancelled", 30)["status"], "cancelled");
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE status IN ('queued', 'running')"),
            "0");
  expect_error(c.Post("/api/studies/1/cancel", auth, "", "text/plain"), 409);
  fs::remove_all(dir);
}

TEST(ServerRefusals, MutatingRequestsNeedTheTokenAndReadsDoNot) {
  const fs::path dir = server_work_dir("token");
  const fs::path db = dir / "s.db";
  std::ofstream(dir / "token") << "  t0ken-42  \n";
  ServerProcess server(db, {"--token-file", (dir / "token").string()}, dir / "serve.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  const json spec = tiny_sweep_study("tok", {{"/fluid/artificial_viscosity", {0.01, 0.02}}}, 0.002);
  for (const auto& headers : {httplib::Headers{}, bearer("wrong"), bearer("t0ken-4"),
                              bearer("t0ken-42x"), httplib::Headers{{"Authorization", "t0ken-42"}},
                              httplib::Headers{{"Authorization", "Basic t0ken-42"}}}) {
    expect_error(c.Post("/api/studies", headers, spec.dump(), "application/json"), 401);
    EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM studies"), "0");
  }
  const auto r = c.Post("/api/studies", bearer("t0ken-42"), spec.dump(), "application/json");
  ASSERT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM studies"), "1");
  ASSERT_EQ(wait_for_status(c, 1, "complete", 60)["status"], "complete");
  // Reads need no token, and a wrong one does not stop them.
  for (const auto& headers : {httplib::Headers{}, bearer("wrong")}) {
    EXPECT_EQ(c.Get("/api/health", headers)->status, 200);
    EXPECT_EQ(c.Get("/api/studies", headers)->status, 200);
    EXPECT_EQ(c.Get("/api/studies/1/trials", headers)->status, 200);
    EXPECT_EQ(c.Get("/api/trials/1", headers)->status, 200);
    EXPECT_EQ(c.Get("/", headers)->status, 200);
  }
  EXPECT_EQ(body_json(c.Get("/api/health"))["token_required"], true);
  // Cancel is a mutating request too: refused without the token, 409 with it (finished).
  expect_error(c.Post("/api/studies/1/cancel", "", "text/plain"), 401);
  expect_error(c.Post("/api/studies/1/cancel", bearer("t0ken-42"), "", "text/plain"), 409);
  fs::remove_all(dir);
}

TEST(ServerRefusals, StaticPathsNeverReachAFileOutsideWeb) {
  const fs::path dir = server_work_dir("static");
  const fs::path web = dir / "web";
  fs::create_directories(web / "sub");
  std::ofstream(web / "index.html") << "<p>shelter index</p>";
  std::ofstream(web / "sub" / "page.js") << "const page = 1;";
  std::ofstream(dir / "secret.txt") << "TOP-SECRET";
  fs::create_symlink(dir / "secret.txt", web / "leak.txt");
  fs::create_directory_symlink(dir, web / "up");
  ServerProcess server(dir / "s.db", {"--web-dir", web.string()}, dir / "serve.log");
  ASSERT_GT(server.port(), 0) << server.log();
  std::string body;
  EXPECT_EQ(raw_get(server.port(), "/", body), 200);
  EXPECT_EQ(body, "<p>shelter index</p>");
  EXPECT_EQ(raw_get(server.port(), "/sub/page.js", body), 200);
  EXPECT_EQ(body, "const page = 1;");
  const std::string secret = (dir / "secret.txt").string();
  const std::vector<std::string> targets = {"/../secret.txt",
                                            "/sub/../../secret.txt",
                                            "/%2e%2e/secret.txt",
                                            "/%2E%2E/secret.txt",
                                            "/..%2fsecret.txt",
                                            "/%2e%2e%2fsecret.txt",
                                            "/sub/%2e%2e/%2e%2e/secret.txt",
                                            "/..%5csecret.txt",
                                            "/%252e%252e/secret.txt",
                                            "/./../secret.txt",
                                            "//" + secret,
                                            "/" + secret,
                                            "/%2f" + secret.substr(1),
                                            "/leak.txt",
                                            "/up/secret.txt",
                                            "/index.html%00.js",
                                            "/etc/passwd",
                                            "/.."};
  for (const std::string& target : targets) {
    const int status = raw_get(server.port(), target, body);
    EXPECT_TRUE(status == 404 || status == 400) << target << " -> " << status;
    EXPECT_EQ(body.find("TOP-SECRET"), std::string::npos) << target;
  }
  fs::remove_all(dir);
}

}  // namespace

// The cost model in the API: every submission's answer carries the predicted
// seconds, fitted to the runs the server's store holds; --max-seconds refuses a study whose
// trial is predicted above it (422 with the estimate) and accepts one below; until a trial of
// a study has run, its ETA is the model's.
namespace {

TEST(ServerRefusals, PredictedSecondsComeFromTheStoresRunsAndCapTrials) {
  const fs::path dir = server_work_dir("seconds");
  const fs::path db = dir / "s.db";
  double wall1 = 0;
  {
    ServerProcess first(db, {"--workers", "1"}, dir / "serve1.log");
    ASSERT_GT(first.port(), 0) << first.log();
    httplib::Client c = first.client();
    const json one = tiny_sweep_study("one", {{"/fluid/artificial_viscosity", {0.01}}}, 0.01);
    auto r = c.Post("/api/studies", one.dump(), "application/json");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 201) << r->body;
    const json e = body_json(r)["estimate"];
    EXPECT_GT(e["predicted_trial_s"].get<double>(), 0) << r->body;
    EXPECT_NE(e["predicted_basis"].get<std::string>().find("built-in"), std::string::npos)
        << "an empty store has no runs to fit: " << r->body;
    ASSERT_EQ(wait_for_status(c, 1, "complete", 60)["status"], "complete");
    const json trials = body_json(c.Get("/api/studies/1/trials"));
    wall1 = trials["trials"][0]["wall_s"].get<double>();
    ASSERT_GT(wall1, 0) << trials.dump();
    first.stop(SIGTERM);
  }
  // The model now rests on that one run: a trial 40x as long is predicted 40x its wall time.
  char cap[32];
  std::snprintf(cap, sizeof(cap), "%.6g", 20 * wall1);
  ServerProcess server(db, {"--workers", "1", "--max-seconds", cap}, dir / "serve2.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  const std::string before = store_fingerprint(db);
  const json too_long = tiny_sweep_study("long", {{"/fluid/artificial_viscosity", {0.01}}}, 0.4);
  auto r = c.Post("/api/studies", too_long.dump(), "application/json");
  expect_error(r, 422, "/grid");
  const json refused = body_json(r);

  EXPECT_NEAR(refused["estimate"]["predicted_trial_s"].get<double>(), 40 * wall1, 2 * wall1)
      << r->body;
  EXPECT_NE(refused["estimate"]["predicted_basis"].get<std::string>().find("fitted to 1 stored"),
            std::string::npos)
      << r->body;
  EXPECT_NE(refused["error"].get<std::string>().find("s predicted"), std::string::npos) << r->body;
  EXPECT_EQ(store_fingerprint(db), before) << "a refused study wrote to the store";

  const json shorter =
      tiny_sweep_study("shorter", {{"/fluid/artificial_viscosity", {0.01, 0.02}}}, 0.15);
  r = c.Post("/api/studies", shorter.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json e = body_json(r)["estimate"];
  EXPECT_NEAR(e["predicted_trial_s"].get<double>(), 15 * wall1, wall1) << r->body;
  EXPECT_NEAR(e["predicted_study_s"].get<double>(), 30 * wall1, 2 * wall1) << r->body;
  const long long id = body_json(r)["id"].get<long long>();
  const json v = body_json(c.Get("/api/studies/" + std::to_string(id)));
  if (v["progress"]["finished"] == 0) {  // nothing of it has run yet: the model's ETA
    EXPECT_EQ(v["progress"]["eta_basis"], "predicted") << v.dump();
    EXPECT_GT(v["progress"]["eta_s"].get<double>(), 0) << v.dump();
  }
  ASSERT_EQ(wait_for_status(c, id, "complete", 120)["status"], "complete");
  const json done = body_json(c.Get("/api/studies/" + std::to_string(id)));
  EXPECT_TRUE(done["progress"]["eta_s"].is_null()) << done.dump();
}

// One prediction of a study's wall time (cost/study_time.h): `shelter sweep|optimize
// --estimate --json` and the API's estimate give the same numbers for the same study and
// store, to the last bit, with a scene already stored (it costs nothing) and the rate fitted to
// the store's run.
TEST(ServerRefusals, TheCliAndTheApiPredictTheSameWallTimeForAStudy) {
  const fs::path db = server_work_dir("same_prediction") / "s.db";
  const fs::path dir = db.parent_path();
  ServerProcess server(db, {"--workers", "1", "--threads-per-trial", "1"}, dir / "serve.log");
  ASSERT_GT(server.port(), 0) << server.log();
  httplib::Client c = server.client();
  const long long one =
      submit_study(c, tiny_sweep_study("one", {{"/fluid/artificial_viscosity", {0.01}}}));
  ASSERT_GT(one, 0);
  ASSERT_EQ(wait_for_status(c, one, "complete", 60)["status"], "complete") << server.log();

  const json sweep =
      tiny_sweep_study("three", {{"/fluid/artificial_viscosity", {0.01, 0.02, 0.03}}});
  const json optimize =
      tiny_optimize_study("bow", {{"/shelter/hull/bow/length", {{"min", 0.0}, {"max", 0.45}}}});
  for (const json& study : {sweep, optimize}) {
    const fs::path file = dir / (study["name"].get<std::string>() + ".study.json");
    std::ofstream(file) << study.dump();
    const std::string how = study["kind"] == "optimize"
                                ? "optimize " + file.string() + " --jobs 1 --threads 1"
                                : "sweep " + file.string() + " --jobs 1 --threads-per-job 1";
    const CliResult cli = run_shelter(how + " --db " + db.string() + " --estimate --json", dir);
    ASSERT_EQ(cli.code, 0) << cli.output;
    const json from_cli = json::parse(cli.output, nullptr, false);
    ASSERT_TRUE(from_cli.is_object()) << cli.output;
    const auto r = c.Post("/api/studies/estimate", study.dump(), "application/json");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    const json from_api = body_json(r)["estimate"];
    for (const char* key : {"predicted_study_s", "predicted_trial_s", "predicted_basis"})
      EXPECT_EQ(from_cli[key], from_api[key]) << study["name"] << " " << key << "\n"
                                              << cli.output << "\n"
                                              << r->body;
    EXPECT_GT(from_api["predicted_study_s"].get<double>(), 0) << r->body;
  }
  // The sweep's stored scene costs nothing: two trials to run, at the rate of the store's one
  // run of that class.
  const CliResult plan = run_shelter("sweep " + (dir / "three.study.json").string() + " --db " +
                                         db.string() + " --estimate --jobs 1",
                                     dir);
  EXPECT_NE(plan.output.find("1 stored already, 2 to run"), std::string::npos) << plan.output;
  EXPECT_NE(plan.output.find("fitted to 1 stored"), std::string::npos) << plan.output;
}

}  // namespace
