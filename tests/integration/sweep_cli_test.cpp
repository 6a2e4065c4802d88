// `shelter sweep` and `shelter studies` as a user runs them, on real SQLite files: kill and
// resume, cache hits, unstable points, refused study files, CSV export.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/cli_store_support.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using Result = shelter::test::CliResult;
using shelter::test::tiny_sweep_study;

fs::path work_dir(const std::string& name) {
  return shelter::test::fresh_dir("shelter_sweep", name);
}

std::string read_file(const fs::path& f) {
  return shelter::test::file_text(f);
}

Result shelter(const std::string& args, const fs::path& dir) {
  return shelter::test::run_shelter(args, dir);
}

fs::path write_study(const fs::path& dir, const json& study) {
  const fs::path f = dir / (study.value("name", std::string("bad")) + ".study.json");
  std::ofstream(f) << study.dump(2);
  return f;
}

/// The tiny sweep study `name` over the artificial viscosity's `values` (a list or a range),
/// written into dir.
fs::path viscosity_sweep(const fs::path& dir, const std::string& name, const json& values) {
  return write_study(dir, tiny_sweep_study(name, {{"/fluid/artificial_viscosity", values}}));
}

std::vector<std::vector<std::string>> query(const fs::path& db, const std::string& sql) {
  return shelter::test::query_rows(db, sql);
}

std::string scalar(const fs::path& db, const std::string& sql) {
  return shelter::test::query_scalar(db, sql);
}

/// Starts `shelter sweep STUDY --db DB --jobs 1` in the background, output to `log`.
pid_t spawn_sweep(const fs::path& study, const fs::path& db, const fs::path& log) {
  const std::string bin = SHELTER_BINARY, file = study.string(), dbs = db.string(),
                    logs = log.string();
  std::vector<const char*> argv = {bin.c_str(), "sweep", file.c_str(),        "--db", dbs.c_str(),
                                   "--jobs",    "1",     "--threads-per-job", "1",    nullptr};
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, logs.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&io, 1, 2);
  pid_t pid = 0;
  const int rc =
      posix_spawn(&pid, bin.c_str(), &io, nullptr, const_cast<char**>(argv.data()), environ);
  posix_spawn_file_actions_destroy(&io);
  return rc == 0 ? pid : -1;
}

/// Waits (up to 20 s) until `count` trials are complete, then a little into the next one.
void wait_for_complete(const fs::path& db, const std::string& count) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'") < count &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
}

TEST(Sweep, KilledMidSweepThenRerunCompletesEveryPointExactlyOnce) {
  const fs::path dir = work_dir("kill");
  const fs::path db = dir / "s.db";
  const fs::path study = viscosity_sweep(dir, "kill", {{"from", 0.01}, {"to", 0.06}, {"steps", 6}});
  const pid_t pid = spawn_sweep(study, db, dir / "killed.log");
  ASSERT_GT(pid, 0);
  wait_for_complete(db, "2");
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << read_file(dir / "killed.log");
  const std::string done_at_kill =
      scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'");
  EXPECT_GE(done_at_kill, "2");
  EXPECT_LT(done_at_kill, "6") << "the kill came after the sweep ended";

  const Result r = shelter("sweep " + study.string() + " --db " + db.string(), dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(scalar(db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM trials"), "6");
  EXPECT_EQ(scalar(db, "SELECT count(DISTINCT number) FROM trials"), "6");
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'"), "6") << r.output;
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM trials WHERE status = 'running'"), "0");
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM series"), "6");
  EXPECT_EQ(scalar(db, "SELECT count(DISTINCT trial_id) FROM metrics"), "6");
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM studies"), "1");
  fs::remove_all(dir);
}

TEST(Sweep, CtrlCStopsCleanlyAndTheSameCommandResumes) {
  const fs::path dir = work_dir("sigint");
  const fs::path db = dir / "s.db";
  const fs::path study =
      viscosity_sweep(dir, "sigint", {{"from", 0.01}, {"to", 0.06}, {"steps", 6}});
  const pid_t pid = spawn_sweep(study, db, dir / "interrupted.log");
  ASSERT_GT(pid, 0);
  wait_for_complete(db, "2");
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << read_file(dir / "interrupted.log");
  EXPECT_EQ(WEXITSTATUS(status), 130) << read_file(dir / "interrupted.log");
  // Nothing is left running or half-written: the interrupted trial is cancelled or queued.
  EXPECT_EQ(scalar(db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM trials WHERE status = 'running'"), "0");
  const std::string done = scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'");
  EXPECT_LT(done, "6") << "the interrupt came after the sweep ended";
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM series"), done);  // a series only for complete trials

  const Result r = shelter("sweep " + study.string() + " --db " + db.string(), dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM trials"), "6");
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM trials WHERE status = 'complete'"), "6") << r.output;
  EXPECT_EQ(scalar(db, "SELECT count(DISTINCT trial_id) FROM metrics"), "6");
  fs::remove_all(dir);
}

TEST(Sweep, RerunningAFinishedSweepComputesNothing) {
  const fs::path dir = work_dir("rerun");
  const fs::path db = dir / "s.db";
  const fs::path study = viscosity_sweep(dir, "rerun", {0.01, 0.02, 0.03});
  Result r = shelter("sweep " + study.string() + " --db " + db.string(), dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("computed 3, cache hits 0"), std::string::npos) << r.output;
  const auto before = query(db, "SELECT number, finished_at, attempts FROM trials ORDER BY number");
  const auto t0 = std::chrono::steady_clock::now();
  r = shelter("sweep " + study.string() + " --db " + db.string(), dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("computed 0, cache hits 3"), std::string::npos) << r.output;
  EXPECT_LT(seconds, 1.0);
  EXPECT_EQ(query(db, "SELECT number, finished_at, attempts FROM trials ORDER BY number"), before);
  // A second study sharing one scene reuses its stored result.
  const fs::path wider = viscosity_sweep(dir, "wider", {0.03, 0.04});
  r = shelter("sweep " + wider.string() + " --db " + db.string(), dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("computed 1, cache hits 1"), std::string::npos) << r.output;
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM trials WHERE cache_hit = 1"), "1");
  fs::remove_all(dir);
}

TEST(Sweep, AnUnstablePointIsStoredWithItsReasonAndTheSweepGoesOn) {
  const fs::path dir = work_dir("unstable");
  const fs::path db = dir / "s.db";
  json spec = tiny_sweep_study("unstable", {{"/time/end", {0.2, 0.02}}});
  spec["overrides"]["/fluid/sound_speed"] = 1.0;  // far too slow: the density leaves its band
  const fs::path study = write_study(dir, spec);
  const Result r = shelter("sweep " + study.string() + " --db " + db.string() + " --jobs 1", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = query(db, "SELECT number, status, reason FROM trials ORDER BY number");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][1], "unstable");
  EXPECT_NE(rows[0][2].find("weakly compressible"), std::string::npos) << rows[0][2];
  EXPECT_EQ(rows[1][1], "complete");
  EXPECT_EQ(rows[1][2], "NULL");
  fs::remove_all(dir);
}

TEST(Sweep, MalformedStudiesAreRefusedByPathAndWriteNothing) {
  const fs::path dir = work_dir("bad");
  const fs::path db = dir / "s.db";
  const fs::path ok =
      write_study(dir, tiny_sweep_study("ok", {{"/fluid/artificial_viscosity", {0.01}}}, 0.002));
  ASSERT_EQ(shelter("sweep " + ok.string() + " --db " + db.string(), dir).code, 0);
  const std::string bytes = read_file(db);
  const fs::path fresh = dir / "fresh.db";
  const json range = {{"from", 0.0}, {"to", 1.0}, {"steps", 1000}};
  std::vector<std::pair<json, std::string>> cases;
  json unknown = tiny_sweep_study("bad", {{"/fluid/artificial_viscosity", {0.01}}});
  unknown["colour"] = "red";
  cases.push_back({unknown, "error: /colour: unknown key"});
  cases.push_back({tiny_sweep_study("bad", {{"/fluid/no_such_field", {1}}}),
                   "error: /grid/~1fluid~1no_such_field: does not name a field"});
  cases.push_back(
      {tiny_sweep_study("bad", json::object()), "error: /grid: must be a non-empty object"});
  cases.push_back({tiny_sweep_study("bad", {{"/fluid/artificial_viscosity",
                                             {{"from", 0.05}, {"to", 0.01}, {"steps", 3}}}}),
                   "error: /grid/~1fluid~1artificial_viscosity/to: must be greater than from"});
  cases.push_back({tiny_sweep_study("bad", {{"/fluid/artificial_viscosity", range},
                                            {"/fluid/density_diffusion", range}}),
                   "error: /grid: has 1000000 points"});
  cases.push_back({tiny_sweep_study("bad", {{"/resolution/cfl", {0.2, 5.0}}}),
                   "error: /grid/~1resolution~1cfl: point 1"});
  for (const auto& [doc, expected] : cases) {
    const fs::path f = write_study(dir, doc);
    for (const fs::path& target : {db, fresh}) {
      const Result r = shelter("sweep " + f.string() + " --db " + target.string(), dir);
      EXPECT_EQ(r.code, 2) << r.output;
      EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\n"
                                                            << r.output;
    }
    EXPECT_EQ(read_file(db), bytes) << expected;
    EXPECT_FALSE(fs::exists(fresh)) << expected;
    EXPECT_FALSE(fs::exists(db.string() + "-wal")) << expected;
  }
  fs::remove_all(dir);
}

TEST(Sweep, CsvExportHasOneRowPerTrialWithParametersAndMetrics) {
  const fs::path dir = work_dir("export");
  const fs::path study =
      viscosity_sweep(dir, "export", {{"from", 0.01}, {"to", 0.03}, {"step", 0.01}});
  const fs::path db = dir / "s.db";
  ASSERT_EQ(shelter("sweep " + study.string() + " --db " + db.string(), dir).code, 0);
  Result r = shelter("studies export 1 --format csv --db " + db.string(), dir);
  ASSERT_EQ(r.code, 0) << r.output;
  std::istringstream csv(r.output);
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "trial,status,reason,scene_hash,fidelity_dp,cache_hit,wall_s,/fluid/"
            "artificial_viscosity,front_x_max");
  const auto stored = query(
      db,
      "SELECT t.number, t.scene_hash, printf('%!.17g', m.value) FROM trials t JOIN metrics m ON "
      "m.trial_id = t.id AND m.name = 'front_x_max' ORDER BY t.number");
  ASSERT_EQ(stored.size(), 3u);
  const double viscosity[] = {0.01, 0.02, 0.03};
  int n = 0;
  for (std::string line; std::getline(csv, line); ++n) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 9u) << line;
    ASSERT_LT(n, 3);
    EXPECT_EQ(cells[0], std::to_string(n));
    EXPECT_EQ(cells[1], "complete");
    EXPECT_EQ(cells[3], stored[static_cast<std::size_t>(n)][1]);
    EXPECT_EQ(std::stod(cells[7]), viscosity[n]);
    EXPECT_EQ(std::stod(cells[8]), std::stod(stored[static_cast<std::size_t>(n)][2]));
  }
  EXPECT_EQ(n, 3);
  r = shelter("studies export 1 --format json --series --db " + db.string(), dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const json doc = json::parse(r.output);
  ASSERT_EQ(doc["trials"].size(), 3u);
  EXPECT_GE(doc["trials"][0]["series"]["rows"].size(), 5u);
  EXPECT_EQ(doc["trials"][0]["series"]["names"][0], "t");
  EXPECT_EQ(shelter("studies show 7 --db " + db.string(), dir).code, 2);
  fs::remove_all(dir);
}

// A shelter sweep's table and export mark the values computed at a dp / L outside their
// metric's converged range in the accuracy-cost study: at dp 0.03 m on the 0.56 m streamline
// (dp / L 0.054) the peaks, the means and the bore are screening-grade; the geometry and the
// safeguard's share are not graded.
TEST(Sweep, ValuesOutsideTheirConvergedRangeAreMarkedScreeningGrade) {
  const fs::path dir = work_dir("screening");
  json doc = shelter::test::tiny_optimize_study("grade", json::object());
  doc = {{"kind", "sweep"},
         {"name", "grade"},
         {"base_scene", doc["base_scene"]},
         {"overrides", doc["overrides"]},
         {"grid", {{"/fluid/artificial_viscosity", {0.02}}}},
         {"record", {"fx_max", "fx_mean", "capacity_m3"}}};
  const fs::path db = dir / "g.db";
  ASSERT_EQ(shelter("sweep " + write_study(dir, doc).string() + " --db " + db.string(), dir).code,
            0);
  const json exported =
      json::parse(shelter("studies export 1 --format json --db " + db.string(), dir).output);
  const json& trial = exported["trials"][0];
  EXPECT_NEAR(trial["metrics"]["dp_over_length"].get<double>(), 0.03 / 0.56, 1e-12);
  const auto marked = trial["screening"].get<std::vector<std::string>>();
  for (const char* m : {"fx_max", "fx_mean", "support_max", "fx_max_star", "fx_mean_star", "h2"})
    EXPECT_NE(std::find(marked.begin(), marked.end(), m), marked.end()) << m;
  for (const char* m : {"capacity_m3", "a_front_m2", "hull_contact_impulse_ratio"})
    EXPECT_EQ(std::find(marked.begin(), marked.end(), m), marked.end()) << m;
  const Result table = shelter("studies show 1 --table --db " + db.string(), dir);
  ASSERT_EQ(table.code, 0) << table.output;
  char capacity[32];
  std::snprintf(capacity, sizeof(capacity), "%.4g", trial["metrics"]["capacity_m3"].get<double>());
  char fx[32];
  std::snprintf(fx, sizeof(fx), "%.4g~", trial["metrics"]["fx_max"].get<double>());
  EXPECT_NE(table.output.find(fx), std::string::npos) << table.output;
  EXPECT_NE(table.output.find(capacity), std::string::npos) << table.output;
  EXPECT_EQ(table.output.find(std::string(capacity) + "~"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("~ screening-grade"), std::string::npos) << table.output;
  fs::remove_all(dir);
}

// A sweep whose base scene asks for a design tsunami: its column is calibrated once in the
// store before the trials are made, every trial runs it, the point equal to the base reads the
// target within 5%, and a second run of the same study takes the calibration from the store.
// A grid that moves the tsunami is refused before anything runs.
TEST(Sweep, ADesignTsunamiIsCalibratedOnceForTheStudysBaseScene) {
  const fs::path dir = work_dir("tsunami");
  const fs::path db = dir / "s.sqlite";
  json study = {
      {"kind", "sweep"},
      {"name", "tsunami_sweep"},
      {"base_scene", "paper_rect_fixed_quick"},
      {"overrides", {{"/scale/lambda", 50}, {"/tsunami", {{"depth_m", 4.0}, {"speed_mps", 7.0}}}}},
      {"grid", {{"/fluid/artificial_viscosity", {0.02, 0.03}}}},
      {"record", {"h2_error", "u2_error"}}};
  const fs::path file = write_study(dir, study);
  const std::string cmd =
      "sweep " + file.string() + " --db " + db.string() + " --jobs 1 --threads-per-job 2";
  const Result first = shelter(cmd, dir);
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_NE(first.output.find("calibrate 2"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("tsunami   calibrated"), std::string::npos) << first.output;
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM tsunami_calibrations"), "1");
  // Every trial runs the one calibrated column.
  const auto columns = query(db,
                             "SELECT DISTINCT json_extract(scene_json, '$.tsunami.column') "
                             "FROM trials");
  ASSERT_EQ(columns.size(), 1u);
  EXPECT_NE(columns[0][0].find("gate_x_m"), std::string::npos) << columns[0][0];
  const auto errors = query(db,
                            "SELECT m.name, m.value FROM metrics m JOIN trials t ON t.id = "
                            "m.trial_id WHERE t.number = 0 AND m.name IN ('h2_error', "
                            "'u2_error')");
  ASSERT_EQ(errors.size(), 2u);
  for (const auto& row : errors) EXPECT_LT(std::fabs(std::stod(row[1])), 0.05) << row[0];

  const Result again = shelter(cmd, dir);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("from the store"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("0 to run (resumed)"), std::string::npos) << again.output;
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM studies"), "1");

  study["name"] = "tsunami_range";
  study["grid"] = {{"/tsunami/depth_m", {3.0, 4.0}}};
  const Result range =
      shelter("sweep " + write_study(dir, study).string() + " --db " + db.string(), dir);
  EXPECT_EQ(range.code, 2) << range.output;
  EXPECT_NE(range.output.find("/grid/~1tsunami~1depth_m"), std::string::npos) << range.output;
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM studies"), "1");
}

}  // namespace
