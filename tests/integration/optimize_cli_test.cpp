// `shelter optimize` as a user runs it, on real SQLite files and real simulations of a tiny
// fixed-shelter scene (about 700 fluid particles, 0.35 s simulated, 1-2 s a trial on one
// thread): trials and best design stored, design constraints checked before a simulation,
// pruning that leaves the best unchanged, determinism for a seed, forced stops, bad specs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>
#include <vector>

#include "study/optimize_spec.h"
#include "support/cli_store_support.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using shelter::test::query_rows;
using shelter::test::query_scalar;

const char* const kBow = "/shelter/hull/bow/length";

json tiny_study(const std::string& name, json variables) {
  return shelter::test::tiny_optimize_study(name, std::move(variables));
}

fs::path write_study(const fs::path& dir, const json& study) {
  const fs::path f = dir / (study.value("name", std::string("bad")) + ".study.json");
  std::ofstream(f) << study.dump(2);
  return f;
}

shelter::test::CliResult optimize(const fs::path& study, const fs::path& db, const fs::path& dir) {
  return shelter::test::run_shelter(
      "optimize " + study.string() + " --db " + db.string() + " --threads 1", dir);
}

TEST(Optimize, ARealTinyStudyStoresEveryEvaluationAndABestDesign) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "real");
  const fs::path db = dir / "o.db";
  const fs::path study =
      write_study(dir, tiny_study("bow", {{kBow, {{"min", 0.0}, {"max", 0.45}}}}));
  const auto r = optimize(study, db, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const int trials = std::stoi(query_scalar(db, "SELECT count(*) FROM trials"));
  EXPECT_GE(trials, 3);
  EXPECT_LE(trials, 6);
  EXPECT_EQ(query_scalar(db,
                         "SELECT count(*) FROM trials WHERE status = 'complete' AND "
                         "phase = 'search' AND feasible = 1"),
            std::to_string(trials));
  EXPECT_EQ(query_scalar(db, "SELECT count(DISTINCT number) FROM trials"), std::to_string(trials));
  // The stored answer is the trial with the smallest fx_max.
  const std::string best =
      query_scalar(db,
                   "SELECT t.number FROM trials t JOIN metrics m ON m.trial_id = t.id AND m.name = "
                   "'fx_max' ORDER BY m.value LIMIT 1");
  EXPECT_EQ(query_scalar(db, "SELECT json_extract(result_json, '$.answer.trial') FROM studies"),
            best);
  EXPECT_EQ(query_scalar(db, "SELECT status FROM studies"), "complete");
  EXPECT_NE(query_scalar(db, "SELECT status_text FROM studies").find("run 1: "), std::string::npos);
  EXPECT_NE(r.output.find("best design (search): trial " + best), std::string::npos) << r.output;

  // Run again: every trial replayed from the store, none simulated, none added.
  const auto again = optimize(study, db, dir);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials"), std::to_string(trials));
  EXPECT_TRUE(std::regex_search(again.output, std::regex(": 0 simulated, [0-9]+ cache hits, " +
                                                         std::to_string(trials) + " replayed")))
      << again.output;
  fs::remove_all(dir);
}

// The design codes' loads are metrics like any other: every trial stores them, made of its own
// bore (h2) and hull, the export has them as columns, and a study may constrain the simulated
// peak's ratio to one.
TEST(Optimize, EveryTrialCarriesTheDesignCodesLoadsAndAStudyMayConstrainTheRatio) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "codes");
  const fs::path db = dir / "c.db";
  json doc = tiny_study("codes", {{kBow, {{"min", 0.0}, {"max", 0.45}}}});
  doc["max_evals"] = 2;
  doc["constraints"] = {"fx_max_to_code_japan_a3 <= 5"};
  const auto r = optimize(write_study(dir, doc), db, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = query_rows(
      db,
      "SELECT (SELECT value FROM metrics WHERE trial_id = t.id AND name = 'h2'), "
      "(SELECT value FROM metrics WHERE trial_id = t.id AND name = 'code_japan_a3_N'), "
      "(SELECT value FROM metrics WHERE trial_id = t.id AND name = 'fx_max'), "
      "(SELECT value FROM metrics WHERE trial_id = t.id AND name = 'fx_max_to_code_japan_a3'), "
      "json_extract(t.scene_json, '$.shelter.hull.breadth'), "
      "json_extract(t.scene_json, '$.shelter.hull.height') FROM trials t WHERE t.status = "
      "'complete'");
  ASSERT_GE(rows.size(), 2u);
  for (const auto& row : rows) {
    const double h2 = std::stod(row[0]), japan = std::stod(row[1]), fx_max = std::stod(row[2]);
    const double b = std::stod(row[4]), height = std::stod(row[5]);
    const double top = std::min(3 * h2, height);
    EXPECT_NEAR(japan, 1000 * 9.81 * b * (3 * h2 * top - 0.5 * top * top), 1e-6 * japan);
    EXPECT_NEAR(std::stod(row[3]), fx_max / japan, 1e-6);
  }
  const auto csv =
      shelter::test::run_shelter("studies export 1 --format csv --db " + db.string(), dir);
  ASSERT_EQ(csv.code, 0) << csv.output;
  const std::string header = csv.output.substr(0, csv.output.find('\n'));
  for (const char* column : {"code_asce7_drag_N", "code_fema_p646_surge_N", "code_japan_a3_N",
                             "fx_max_to_code_asce7_drag"})
    EXPECT_NE(header.find(column), std::string::npos) << column << " in " << header;
  fs::remove_all(dir);
}

TEST(Optimize, ADesignConstraintViolatedAtTheStartIsNotSimulated) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "capacity");
  const fs::path db = dir / "o.db";
  json doc = tiny_study("capacity", {{kBow, {{"min", 0.0}, {"max", 0.45}, {"initial", 0.45}}}});
  doc["constraints"] = {"capacity_m3 >= 0.0034"};  // the streamline bow of 0.45 L holds 0.00333
  doc["max_evals"] = 5;
  const auto r = optimize(write_study(dir, doc), db, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto first =
      query_rows(db, "SELECT status, reason, summary_json FROM trials WHERE number = 0");
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0][0], "pruned");
  EXPECT_NE(first[0][1].find("capacity_m3 >= 0.0034 violated"), std::string::npos) << first[0][1];
  EXPECT_EQ(first[0][2], "NULL");  // no run summary: nothing ran
  // Every design below the capacity was skipped without a series; every other one ran.
  const auto rows = query_rows(
      db,
      "SELECT t.status, m.value, (SELECT count(*) FROM series s WHERE s.trial_id = t.id) "
      "FROM trials t JOIN metrics m ON m.trial_id = t.id AND m.name = 'capacity_m3'");
  ASSERT_EQ(rows.size(), std::stoul(query_scalar(db, "SELECT count(*) FROM trials")));
  int ran = 0;
  for (const auto& row : rows) {
    const bool enough = std::stod(row[1]) >= 0.0034;
    EXPECT_EQ(row[0], enough ? "complete" : "pruned") << row[1];
    EXPECT_EQ(row[2], enough ? "1" : "0") << row[1];
    ran += enough;
  }
  EXPECT_GE(ran, 1);
  EXPECT_GE(
      std::stod(query_scalar(
          db, "SELECT json_extract(result_json, '$.answer.metrics.capacity_m3') FROM studies")),
      0.0034);
  fs::remove_all(dir);
}

TEST(Optimize, PruningStopsWorseRunsEarlyAndLeavesTheBestUnchanged) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "prune");
  // Three shapes, the best first: the rectangular bow (0.0) and the short one then exceed
  // the streamline's fx_max while the bore hits them.
  const json shapes = {{kBow, {{"choices", {0.45, 0.0, 0.1}}}}};
  json plain = tiny_study("plain", shapes), pruned = tiny_study("pruned", shapes);
  pruned["pruning"] = {{"factor", 1.0}};
  const fs::path db_plain = dir / "plain.db", db_pruned = dir / "pruned.db";
  ASSERT_EQ(optimize(write_study(dir, plain), db_plain, dir).code, 0);
  const auto r = optimize(write_study(dir, pruned), db_pruned, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(query_scalar(db_plain, "SELECT count(*) FROM trials WHERE status = 'complete'"), "3");
  const int n_pruned =
      std::stoi(query_scalar(db_pruned, "SELECT count(*) FROM trials WHERE status = 'pruned'"));
  EXPECT_GE(n_pruned, 1) << r.output;
  const std::string answer =
      "SELECT json_extract(result_json, '$.answer.trial'), "
      "json_extract(result_json, '$.answer.objective') FROM studies";
  EXPECT_EQ(query_rows(db_plain, answer), query_rows(db_pruned, answer));
  // Each pruned run stopped early (fewer series rows than its full run), at a running max
  // above the best and never above the full run's fx_max (the bound is exact).
  const auto rows =
      query_rows(db_pruned,
                 "SELECT t.number, s.row_count, m.value FROM trials t JOIN series s ON "
                 "s.trial_id = t.id JOIN metrics m ON m.trial_id = t.id AND m.name = "
                 "'fx_max_so_far' WHERE t.status = 'pruned'");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(n_pruned));
  const double best = std::stod(query_rows(db_plain, answer).at(0).at(1));
  for (const auto& row : rows) {
    const std::string where = " WHERE t.number = " + row[0];
    const auto full =
        query_rows(db_plain,
                   "SELECT s.row_count, m.value FROM trials t JOIN series s ON s.trial_id = t.id "
                   "JOIN metrics m ON m.trial_id = t.id AND m.name = 'fx_max'" +
                       where);
    ASSERT_EQ(full.size(), 1u);
    EXPECT_LT(std::stoi(row[1]), std::stoi(full[0][0]));
    EXPECT_GT(std::stod(row[2]), best);
    EXPECT_LE(std::stod(row[2]), std::stod(full[0][1]) * (1 + 1e-12));
  }
  fs::remove_all(dir);
}

TEST(Optimize, AnUnstableTrialIsStoredWithItsReasonPenalisedAndTheStudyGoesOn) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "unstable");
  const fs::path db = dir / "o.db";
  // A sound speed of 1 m/s lets the density leave its band at once; 5 m/s and more run.
  json doc = tiny_study("unstable",
                        {{"/fluid/sound_speed", {{"min", 1.0}, {"max", 30.0}, {"initial", 1.0}}}});
  doc["max_evals"] = 4;
  doc["overrides"]["/fluid/scheme"] = "wcsph";  // isph has no sound speed to take too low
  // Above every valid fx_max of this scene (18 N at 8.25 m/s): with the default penalty of 10
  // the unstable start looked better than the valid designs and the search went back to it.
  doc["penalty"] = 100.0;
  const auto r = optimize(write_study(dir, doc), db, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows =
      query_rows(db, "SELECT status, reason, objective, feasible FROM trials ORDER BY number");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0][0], "unstable");
  EXPECT_NE(rows[0][1].find("weakly compressible"), std::string::npos) << rows[0][1];
  EXPECT_EQ(rows[0][3], "0");
  // No valid value before it: the study's penalty, times 1 + its distance to the centre.
  EXPECT_DOUBLE_EQ(std::stod(rows[0][2]), 100.0 * 1.5);
  int complete = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) complete += rows[i][0] == "complete";
  EXPECT_GE(complete, 2);
  EXPECT_NE(query_scalar(db, "SELECT json_extract(result_json, '$.answer.trial') FROM studies"),
            "0");
  fs::remove_all(dir);
}

TEST(Optimize, TheSameSeedGivesTheSameTrialSequence) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "seed");
  json doc = tiny_study("isres", {{kBow, {{"min", 0.0}, {"max", 0.45}}}});
  doc["algorithm"] = "GN_ISRES";  // stochastic: the seed decides the designs
  doc["max_evals"] = 3;
  doc["seed"] = 11;
  const fs::path a = dir / "a.db", b = dir / "b.db", c = dir / "c.db";
  const fs::path study = write_study(dir, doc);
  ASSERT_EQ(optimize(study, a, dir).code, 0);
  ASSERT_EQ(optimize(study, b, dir).code, 0);
  doc["seed"] = 12;
  ASSERT_EQ(optimize(write_study(dir, doc), c, dir).code, 0);
  const std::string seq =
      "SELECT number, phase, params_json, scene_hash, status, objective FROM trials ORDER BY "
      "number";
  const auto rows_a = query_rows(a, seq);
  ASSERT_EQ(rows_a.size(), 3u);
  EXPECT_EQ(rows_a, query_rows(b, seq));
  const std::string designs = "SELECT params_json FROM trials ORDER BY number";
  EXPECT_NE(query_rows(a, designs), query_rows(c, designs));
  fs::remove_all(dir);
}

TEST(Optimize, SideBySideEvaluationsStoreTheSameTrialsAndAnswerAsOneAtATime) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "jobs");
  json doc = tiny_study("jobs", {{kBow, {{"choices", {0.45, 0.1}}}},
                                 {"/shelter/hull/stern/length", {{"min", 0.0}, {"max", 0.45}}}});
  doc["max_evals"] = 3;
  doc["pruning"] = {{"factor", 1.2}};
  doc["refine"] = {{"best", 1}, {"dp", 0.025}, {"dp_body", 0.015}};
  const fs::path study = write_study(dir, doc);
  const fs::path one = dir / "one.db", side = dir / "side.db";
  ASSERT_EQ(optimize(study, one, dir).code, 0);
  const auto r = shelter::test::run_shelter(
      "optimize " + study.string() + " --db " + side.string() + " --threads 1 --jobs 2", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("evaluations 2 at once, 1 thread(s) each"), std::string::npos)
      << r.output;
  const std::string seq =
      "SELECT number, phase, run_index, params_json, scene_hash, status, objective, feasible "
      "FROM trials ORDER BY number";
  const auto rows = query_rows(one, seq);
  ASSERT_EQ(rows.size(), 7u);  // two runs of 3, one refined
  EXPECT_EQ(rows, query_rows(side, seq));
  EXPECT_EQ(rows[0][2], "0");  // round 0: both combinations, in run order
  EXPECT_EQ(rows[1][2], "1");
  const std::string answer = "SELECT json_extract(result_json, '$.answer') FROM studies";
  EXPECT_EQ(query_scalar(one, answer), query_scalar(side, answer));
  // Side by side for real: the two trials of a round overlap in time.
  EXPECT_EQ(query_scalar(side,
                         "SELECT count(*) FROM trials a JOIN trials b ON a.number = 0 AND "
                         "b.number = 1 WHERE b.started_at < a.finished_at AND "
                         "a.started_at < b.finished_at"),
            "1");
  EXPECT_EQ(query_scalar(one,
                         "SELECT count(*) FROM trials a JOIN trials b ON a.number = 0 AND "
                         "b.number = 1 WHERE b.started_at < a.finished_at AND "
                         "a.started_at < b.finished_at"),
            "0");
  fs::remove_all(dir);
}

// The verify stage on real simulations: the two designs at three spacings (the finest the
// search's own, so those two are cache hits) and once more with the time step perturbed, the
// answer's band in the store made of the stored values, the verdict consistent with them, and
// both the CLI's report and `studies show` saying it.
TEST(Optimize, AVerifiedAnswerCarriesItsGridUncertaintyInTheStoreAndTheCli) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "verify");
  const fs::path db = dir / "v.db";
  json doc = tiny_study("verified", {{kBow, {{"choices", {0.45, 0.1}}}}});
  doc["verify"] = {{"designs", 2}, {"dp", {0.04, 0.035, 0.03}}};
  const fs::path study = write_study(dir, doc);
  const auto r = optimize(study, db, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE phase = 'verify'"), "8");
  EXPECT_EQ(query_scalar(db,
                         "SELECT count(*) FROM trials WHERE phase = 'verify' AND "
                         "fidelity_dp = 0.03 AND cache_hit = 1"),
            "2");
  auto stored = [&db](int trial, const std::string& what) {
    return query_scalar(db, "SELECT " + what +
                                " FROM trials t LEFT JOIN metrics m ON m.trial_id = t.id AND "
                                "m.name = 'fx_max' WHERE t.number = " +
                                std::to_string(trial));
  };
  const json result = json::parse(query_scalar(db, "SELECT result_json FROM studies"));
  const json& v = result["verification"];
  ASSERT_EQ(v["designs"].size(), 2u) << v.dump(2);
  EXPECT_TRUE(v["scatter"].get<bool>());
  std::vector<double> finest;
  for (int d = 0; d < 2; ++d) {
    const json& design = v["designs"][d];
    ASSERT_TRUE(design["ok"].get<bool>()) << design.dump();
    ASSERT_EQ(design["trials"].size(), 3u);
    const int fine_trial = design["trials"][2].get<int>();
    const int scatter_trial = design["scatter_run"]["trial"].get<int>();
    // The finest value is that trial's fx_max; the scatter run is the same design at the same
    // spacing, its Courant number alone scaled.
    const double f = std::stod(stored(fine_trial, "m.value"));
    const double f_scatter = std::stod(stored(scatter_trial, "m.value"));
    finest.push_back(f);
    EXPECT_NEAR(design["objective"]["value"].get<double>(), f, 1e-9);
    EXPECT_EQ(design["params"][kBow].dump(),
              stored(fine_trial, "json_extract(t.params_json, '$./shelter/hull/bow/length')"));
    EXPECT_EQ(stored(scatter_trial, "t.fidelity_dp"), "0.03");
    EXPECT_NEAR(std::stod(stored(scatter_trial, "json_extract(t.scene_json, '$.resolution.cfl')")),
                std::stod(stored(fine_trial, "json_extract(t.scene_json, '$.resolution.cfl')")) *
                    shelter::kScatterCflFactor,
                1e-12);
    const json& o = design["objective"];
    EXPECT_NEAR(o["scatter"].get<double>(), std::sqrt(2.0) * std::fabs(f_scatter - f), 1e-9);
    EXPECT_NEAR(o["uncertainty"].get<double>(),
                std::hypot(o["grid_uncertainty"].get<double>(), o["scatter"].get<double>()), 1e-9);
    EXPECT_GE(o["grid_uncertainty"].get<double>(), 0.0);
  }
  EXPECT_LE(finest[0], finest[1]);  // the answer the lower
  const double margin = v["margin"].get<double>(), combined = v["combined"].get<double>();
  EXPECT_NEAR(margin, finest[1] - finest[0], 1e-9);
  EXPECT_EQ(v["verdict"], margin > combined ? "distinguishable" : "within the grid error");
  EXPECT_EQ(result["answer"]["uncertainty"], v["designs"][0]["objective"]["uncertainty"]);
  EXPECT_EQ(result["answer"]["verdict"], v["verdict"]);
  EXPECT_NE(r.output.find("verdict: " + v["verdict"].get<std::string>()), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("scatter run: "), std::string::npos) << r.output;
  const std::string band = v["designs"][0]["objective"]["text"].get<std::string>();
  EXPECT_NE(band.find(" +- "), std::string::npos) << band;
  const auto shown = shelter::test::run_shelter("studies show 1 --db " + db.string(), dir);
  ASSERT_EQ(shown.code, 0) << shown.output;
  EXPECT_NE(shown.output.find("verified " + band), std::string::npos) << shown.output;
  EXPECT_NE(shown.output.find("verdict: "), std::string::npos) << shown.output;
  fs::remove_all(dir);
}

TEST(Optimize, MaxWallIsAForcedStopReportedInTheStudyStatus) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "wall");
  const fs::path db = dir / "o.db";
  json doc = tiny_study("wall", {{kBow, {{"min", 0.0}, {"max", 0.45}}}});
  // Less than one trial: the tiny study's 0.35 s ran in about 0.5 s before ISPH's fast path and
  // in less since, so its trial simulates 3 s here (the budget cancels it long before).
  doc["overrides"]["/time/end"] = 3.0;
  doc["max_wall_s"] = 0.5;
  const auto r = optimize(write_study(dir, doc), db, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(query_scalar(db, "SELECT status FROM studies"), "out of time");
  EXPECT_NE(query_scalar(db, "SELECT status_text FROM studies")
                .find("max_wall_s reached (NLopt forced stop)"),
            std::string::npos);
  EXPECT_EQ(query_scalar(db, "SELECT group_concat(status) FROM trials"), "cancelled");
  fs::remove_all(dir);
}

TEST(Optimize, InterruptedThenRerunReplaysAndFinishes) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "sigint");
  const fs::path db = dir / "o.db";
  json doc = tiny_study("sigint", {{kBow, {{"min", 0.0}, {"max", 0.45}}}});
  doc["max_evals"] = 4;
  const fs::path study = write_study(dir, doc);
  const std::string log = (dir / "interrupted.log").string();
  const std::string bin = SHELTER_BINARY, file = study.string(), dbs = db.string();
  std::vector<const char*> argv = {bin.c_str(), "optimize",  file.c_str(), "--db",
                                   dbs.c_str(), "--threads", "1",          nullptr};
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&io, 1, 2);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, bin.c_str(), &io, nullptr, const_cast<char**>(argv.data()), environ),
            0);
  posix_spawn_file_actions_destroy(&io);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (query_scalar(db, "SELECT count(*) FROM trials WHERE status = 'running' AND number = 1") !=
             "1" &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << shelter::test::file_text(log);
  EXPECT_EQ(WEXITSTATUS(status), 130) << shelter::test::file_text(log);
  EXPECT_EQ(query_scalar(db, "SELECT status FROM studies"), "cancelled");
  EXPECT_NE(
      query_scalar(db, "SELECT status_text FROM studies").find("cancelled (NLopt forced stop)"),
      std::string::npos);
  EXPECT_EQ(query_scalar(db, "SELECT status FROM trials WHERE number = 1"), "cancelled");

  const auto r = optimize(study, db, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("1 replayed"), std::string::npos) << r.output;
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'"), "4");
  EXPECT_EQ(query_scalar(db, "SELECT status FROM studies"), "complete");
  fs::remove_all(dir);
}

// Designs that hold over a range of bores: each evaluation is one trial per scenario (a weak
// and a strong bore), consecutive and linked by the design's params; the study minimises the
// worst case, so the answer's fx_max is its strong bore's, and the estimate counts both runs.
TEST(Optimize, AScenarioStudyRunsEachDesignOnEveryScenarioAndAnswersItsWorstCase) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "scenarios");
  const fs::path db = dir / "o.db";
  json doc = tiny_study("bores", {{kBow, {{"min", 0.0}, {"max", 0.45}}}});
  doc["max_evals"] = 4;
  const fs::path plain = write_study(dir, doc);
  doc["name"] = "bores_scenarios";
  doc["scenarios"] = {{{"name", "weak"}, {"overrides", {{"/fluid/columns/0/max/2", 0.15}}}},
                      {{"name", "strong"}, {"overrides", {{"/fluid/columns/0/max/2", 0.2}}}}};
  const fs::path study = write_study(dir, doc);
  const auto predicted = [&](const fs::path& f) {
    const auto r = shelter::test::run_shelter(
        "optimize " + f.string() + " --estimate --json --threads 1", dir);
    EXPECT_EQ(r.code, 0) << r.output;
    return json::parse(r.output)["predicted_study_s"].get<double>();
  };
  const double ratio = predicted(study) / predicted(plain);
  EXPECT_GT(ratio, 1.4);  // the strong bore is the base scene's own, the weak one cheaper
  EXPECT_LE(ratio, 2.0);
  const auto r = optimize(study, db, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = query_rows(db,
                               "SELECT t.number, json_extract(t.params_json, '$.scenario'), "
                               "json_extract(t.params_json, '$.\"/shelter/hull/bow/length\"'), "
                               "m.value FROM trials t JOIN metrics m ON m.trial_id = t.id AND "
                               "m.name = 'fx_max' ORDER BY t.number");
  ASSERT_GE(rows.size(), 4u);
  ASSERT_EQ(rows.size() % 2, 0u);
  double answer_fx = 1e300;
  for (std::size_t i = 0; i < rows.size(); i += 2) {
    EXPECT_EQ(std::stoi(rows[i][0]), static_cast<int>(i));
    EXPECT_EQ(rows[i][1], "weak");
    EXPECT_EQ(rows[i + 1][1], "strong");
    EXPECT_EQ(rows[i][2], rows[i + 1][2]);  // one design, two bores
    answer_fx = std::min(answer_fx, std::max(std::stod(rows[i][3]), std::stod(rows[i + 1][3])));
  }
  const json result = json::parse(query_scalar(db, "SELECT result_json FROM studies"));
  const json& answer = result["answer"];
  EXPECT_NEAR(answer["metrics"]["fx_max"].get<double>(), answer_fx, 1e-9 * answer_fx);
  const std::string worst = answer["worst_scenario"].get<std::string>();
  EXPECT_EQ(query_scalar(db,
                         "SELECT json_extract(params_json, '$.scenario') FROM trials WHERE "
                         "number = " +
                             std::to_string(answer["trial"].get<int>())),
            worst);
  // Every trial of a design carries the design's objective.
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE objective IS NULL"), "0");
  const auto again = optimize(study, db, dir);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(std::regex_search(
      again.output,
      std::regex(": 0 simulated, [0-9]+ cache hits, " + std::to_string(rows.size()) + " replayed")))
      << again.output;
  fs::remove_all(dir);
}

TEST(Optimize, MalformedStudiesAreRefusedByPathAndWriteNothing) {
  const fs::path dir = shelter::test::fresh_dir("shelter_opt", "bad");
  const fs::path db = dir / "o.db";
  const json bow = {{kBow, {{"min", 0.0}, {"max", 0.45}}}};
  std::vector<std::pair<json, std::string>> cases;
  json c = tiny_study("bad", bow);
  c["objective"] = "fx_maxx";
  cases.push_back({c, "error: /objective: unknown metric \"fx_maxx\""});
  cases.push_back({tiny_study("bad", {{"/shelter/hull/nose", {{"min", 0}, {"max", 1}}}}),
                   "error: /variables/~1shelter~1hull~1nose: does not name a field"});
  c = tiny_study("bad", bow);
  c["objective"] = "support_max_star";
  c["pruning"] = {{"factor", 1.5}};
  cases.push_back({c, "error: /pruning: needs an objective of one max-type metric"});
  c = tiny_study("bad", bow);
  c["constraints"] = {"roll_max_deg < 3"};
  cases.push_back({c, "error: /constraints/0: must read"});
  c = tiny_study("bad", {{kBow, {{"min", 0.0}, {"max", 0.45}, {"initial", 0.9}}}});
  cases.push_back({c, "error: /variables/~1shelter~1hull~1bow~1length/initial: must lie within"});
  c = tiny_study("bad", bow);
  c["fidelity"] = {{"dp", 0.5}};
  cases.push_back({c, "error: /fidelity: the initial design"});
  for (const auto& [doc, expected] : cases) {
    const auto r = optimize(write_study(dir, doc), db, dir);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\n"
                                                          << r.output;
    EXPECT_FALSE(fs::exists(db)) << expected;
  }
  // A sweep refuses an optimisation study and says which command runs it.
  const auto r = shelter::test::run_shelter(
      "sweep " + write_study(dir, tiny_study("opt", bow)).string() + " --db " + db.string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("error: /kind: is \"optimize\": run it with `shelter optimize`"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(db));
  fs::remove_all(dir);
}

}  // namespace
