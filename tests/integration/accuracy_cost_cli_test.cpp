// `shelter report accuracy-cost` on a real store written by a real `shelter sweep` of a small
// accuracy-cost study: a coarse Martin & Moyce dam break at four spacings and one other
// time-step factor, and a tiny fixed shelter at three spacings. The errors, references, Pareto
// front and recommendations come from those runs; the chart is drawn by
// scripts/plot_accuracy_cost from the CLI's CSV, through gnuplot.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "support/cli_store_support.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using shelter::test::CliResult;

json dam_break_variant(const std::string& name, double dp, const std::string& knob, json value,
                       json extra = json::object()) {
  json o = {{"/resolution/dp", dp},
            {"/domain/max/1", 8 * dp},
            {"/fluid/columns/0/max/1", 8 * dp},
            {"/probes/0/at/1", 4 * dp},
            {"/probes/1/at/1", 4 * dp}};
  o.update(extra);
  return {{"name", name},
          {"base_scene", "dambreak_martin_moyce"},
          {"overrides", o},
          {"labels", {{"case", "dambreak"}, {"knob", knob}, {"value", value}}}};
}

json tiny_shelter_variant(double dp) {
  json o = shelter::test::tiny_optimize_study("x", json::array())["overrides"];
  o["/resolution/dp"] = dp;
  o["/shelter/support"] = "fixed";
  o["/fluid/scheme"] = "wcsph";  // as the shipped study's shelter cases name it
  return {{"name", "tiny shelter dp " + std::to_string(dp)},
          {"base_scene", "paper_stream_fixed_quick"},
          {"overrides", o},
          {"labels", {{"case", "tiny_shelter"}, {"knob", "dp"}, {"value", dp}}}};
}

json small_study() {
  const double h = 0.1143;  // column height of the preset
  json v = json::array();
  for (int n : {8, 10, 12, 14})
    v.push_back(dam_break_variant("dam break H/" + std::to_string(n), h / n, "dp", h / n));
  v.push_back(
      dam_break_variant("dam break H/12 cfl 0.3", h / 12, "cfl", 0.3, {{"/resolution/cfl", 0.3}}));
  for (double dp : {0.045, 0.0375, 0.03}) v.push_back(tiny_shelter_variant(dp));
  return {{"kind", "sweep"}, {"name", "accuracy_cost"}, {"variants", v}};
}

/// `shelter ARGS` with "DIR" replaced by the test's folder.
CliResult shelter_in(const fs::path& dir, std::string args) {
  for (auto at = args.find("DIR"); at != std::string::npos; at = args.find("DIR"))
    args.replace(at, 3, dir.string());
  return shelter::test::run_shelter(args, dir);
}

/// `scripts/plot_accuracy_cost ARGS` (DIR replaced) with the built `shelter`, from the test's
/// folder: exit code and combined output.
CliResult plot_in(const fs::path& dir, std::string args) {
  for (auto at = args.find("DIR"); at != std::string::npos; at = args.find("DIR"))
    args.replace(at, 3, dir.string());
  const fs::path log = dir / "plot.log";
  const std::string cmd = "cd '" + dir.string() + "' && SHELTER='" + SHELTER_BINARY + "' '" +
                          SHELTER_SOURCE_DIR + "/scripts/plot_accuracy_cost' " + args + " > '" +
                          log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, shelter::test::file_text(log)};
}

/// The fields of one CSV line (a field quoted when it holds a comma or a quote).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
      f.back() += line[++i];
    else if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      f.emplace_back();
    else
      f.back() += c;
  }
  return f;
}

/// Width and height from a PNG's IHDR chunk (0 x 0 when it is not a PNG).
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& png) {
  if (png.size() < 24 || png.substr(1, 3) != "PNG" || png.substr(12, 4) != "IHDR") return {0, 0};
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(png[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

class AccuracyCostReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(shelter::test::fresh_dir("shelter_accuracy", "small"));
    std::ofstream(*dir_ / "study.json") << small_study().dump(2);
    const CliResult r =
        shelter_in(*dir_, "sweep DIR/study.json --db DIR/ac.db --jobs 1 --threads-per-job 1");
    ASSERT_EQ(r.code, 0) << r.output;
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path* dir_;
};
fs::path* AccuracyCostReport::dir_ = nullptr;

TEST_F(AccuracyCostReport, JsonHasEveryTrialsCostAndItsErrorAgainstItsReference) {
  const CliResult r = shelter_in(*dir_, "report accuracy-cost --db DIR/ac.db --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const json j = json::parse(r.output);
  ASSERT_EQ(j["trials"].size(), 8u);
  for (const auto& t : j["trials"]) {
    EXPECT_EQ(t["status"], "complete") << t.dump();
    EXPECT_GT(t["particles"].get<double>(), 500) << t["variant"];
    EXPECT_GT(t["steps"].get<double>(), 50) << t["variant"];
    EXPECT_GT(t["wall_s"].get<double>(), 0) << t["variant"];
    EXPECT_GT(t["memory_mb"].get<double>(), 0) << t["variant"];
    if (t["case"] == "dambreak") {
      // against the experiment: a coarse collapse is off by a few percent to a few tens
      const double front = t["errors"]["front_rms"].get<double>();
      const double residual = t["errors"]["residual_rms"].get<double>();
      EXPECT_GT(front, 0.001) << t["variant"];
      EXPECT_LT(front, 0.5) << t["variant"];
      EXPECT_GT(residual, 0.001) << t["variant"];
      EXPECT_LT(residual, 0.6) << t["variant"];
    }
  }
  // particles grow and so does the cost as dp falls along the dam break's dp line
  EXPECT_LT(j["trials"][0]["particles"].get<double>(), j["trials"][3]["particles"].get<double>());
  EXPECT_LT(j["trials"][0]["steps"].get<double>(), j["trials"][3]["steps"].get<double>());
  // a larger time-step factor takes fewer steps at the same spacing
  EXPECT_LT(j["trials"][4]["steps"].get<double>(), j["trials"][2]["steps"].get<double>());
  // the shelter's references: one per measure, from its finest spacing or Richardson
  int refs = 0;
  for (const auto& f : j["references"]) {
    ASSERT_EQ(f["case"], "tiny_shelter");
    EXPECT_EQ(f["finest_trial"], 7);
    EXPECT_NEAR(f["finest_dp"].get<double>(), 0.03, 1e-12);
    ++refs;
    for (int n : {5, 6}) {
      const auto& t = j["trials"][n];
      const double v = t["values"][f["measure"].get<std::string>()].get<double>();
      const double ref =
          f["extrapolated"].is_null() ? f["finest"].get<double>() : f["extrapolated"].get<double>();
      EXPECT_NEAR(t["errors"][f["measure"].get<std::string>()].get<double>(),
                  std::abs(v - ref) / std::abs(ref), 1e-12);
    }
    // the finest run's own error is known only through an extrapolation
    EXPECT_EQ(j["trials"][7]["errors"].contains(f["measure"].get<std::string>()),
              !f["extrapolated"].is_null());
  }
  EXPECT_GE(refs, 3);  // fx_max, fx_mean, h2
  // the Pareto front: the cheapest trial with an error is on it, and no trial on it is beaten
  // in both wall time and error by another
  for (const auto& [key, front] : j["pareto"].items()) {
    ASSERT_FALSE(front.empty()) << key;
    const std::string measure = key.substr(key.find('/') + 1);
    for (const auto& n : front)
      for (const auto& u : j["trials"]) {
        if (!u["errors"].contains(measure) || u["errors"][measure].is_null()) continue;
        const auto& t = j["trials"][n.get<int>()];
        EXPECT_FALSE(u["wall_s"] < t["wall_s"] && u["errors"][measure] < t["errors"][measure])
            << key << ": trial " << u["number"] << " dominates " << n;
      }
  }
  int choices = 0;
  for (const auto& c : j["choices"]) {
    ++choices;
    if (c["trial"].is_null()) continue;
    EXPECT_LE(c["error"].get<double>(), c["tolerance"].get<double>()) << c.dump();
  }
  EXPECT_EQ(choices, 3 * (2 + refs));  // screening, search, final per measure
}

TEST_F(AccuracyCostReport, TextTable) {
  const CliResult r = shelter_in(*dir_, "report accuracy-cost --db DIR/ac.db");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("dambreak"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("residual_rms"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Cheapest setting within each tolerance"), std::string::npos);
}

// The CSV the chart is drawn from: one row per case, measure and trial of the case, with the
// JSON's cost, error and Pareto front.
TEST_F(AccuracyCostReport, CsvHasEveryTrialsErrorPerMeasureAsTheJson) {
  const CliResult js = shelter_in(*dir_, "report accuracy-cost --db DIR/ac.db --json");
  ASSERT_EQ(js.code, 0) << js.output;
  const json j = json::parse(js.output);
  const CliResult r = shelter_in(*dir_, "report accuracy-cost --db DIR/ac.db --csv");
  ASSERT_EQ(r.code, 0) << r.output;
  std::istringstream in(r.output);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  ASSERT_EQ(line,
            "case,measure,trial,knob,value,dp_m,particles,steps,wall_s,threads,memory_mb,cached,"
            "status,measured,error,error_vs_finest,on_front,variant,reason");
  const std::vector<std::string> header = csv_fields(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  std::set<std::string> seen;  // "case/measure/trial"
  while (std::getline(in, line)) {
    const std::vector<std::string> f = csv_fields(line);
    ASSERT_EQ(f.size(), header.size()) << line;
    const std::string measure = f[col["measure"]];
    const int n = std::stoi(f[col["trial"]]);
    ASSERT_GE(n, 0);
    ASSERT_LT(n, static_cast<int>(j["trials"].size())) << line;
    const json& t = j["trials"][n];
    EXPECT_EQ(f[col["case"]], t["case"].get<std::string>()) << line;
    EXPECT_EQ(f[col["knob"]], t["knob"].get<std::string>()) << line;
    EXPECT_EQ(f[col["variant"]], t["variant"].get<std::string>()) << line;
    EXPECT_EQ(f[col["status"]], t["status"].get<std::string>()) << line;
    EXPECT_EQ(f[col["reason"]], t["reason"].get<std::string>()) << line;
    EXPECT_EQ(f[col["value"]],
              t["value"].is_string() ? t["value"].get<std::string>() : t["value"].dump())
        << line;
    EXPECT_EQ(f[col["cached"]], t["cached"].get<bool>() ? "1" : "0") << line;
    // the numbers as the JSON has them, to the last bit
    EXPECT_EQ(std::stod(f[col["dp_m"]]), t["dp"].get<double>()) << line;
    EXPECT_EQ(std::stod(f[col["wall_s"]]), t["wall_s"].get<double>()) << line;
    EXPECT_EQ(std::stod(f[col["particles"]]), t["particles"].get<double>()) << line;
    EXPECT_EQ(std::stod(f[col["steps"]]), t["steps"].get<double>()) << line;
    EXPECT_EQ(std::stod(f[col["memory_mb"]]), t["memory_mb"].get<double>()) << line;
    EXPECT_EQ(std::stoi(f[col["threads"]]), t["threads"].get<int>()) << line;
    for (const auto& [column, object] : {std::pair{"measured", "values"},
                                         {"error", "errors"},
                                         {"error_vs_finest", "errors_vs_finest"}}) {
      const json& o = t[object];
      if (o.contains(measure) && !o[measure].is_null())
        EXPECT_EQ(std::stod(f[col[column]]), o[measure].get<double>()) << column << ": " << line;
      else
        EXPECT_EQ(f[col[column]], "") << column << ": " << line;
    }
    const json& front = j["pareto"].at(t["case"].get<std::string>() + "/" + measure);
    const bool on = std::find(front.begin(), front.end(), json(n)) != front.end();
    EXPECT_EQ(f[col["on_front"]], on ? "1" : "0") << line;
    EXPECT_TRUE(seen.insert(f[col["case"]] + "/" + measure + "/" + f[col["trial"]]).second)
        << "twice: " << line;
  }
  std::size_t rows = 0;
  for (const auto& [case_name, measures] : j["measures"].items())
    for (const auto& t : j["trials"])
      if (t["case"] == case_name) rows += measures.size();
  EXPECT_EQ(seen.size(), rows);
  EXPECT_EQ(rows, 5 * 2 + 3 * j["references"].size());  // dam break: residual and front
  // the table or the CSV, not both
  EXPECT_EQ(shelter_in(*dir_, "report accuracy-cost --db DIR/ac.db --csv --json").code, 2);
}

// The chart, drawn by scripts/plot_accuracy_cost through gnuplot: one 520 x 400 panel per case
// and measure, three to a row.
TEST_F(AccuracyCostReport, ScriptDrawsTheChartFromTheCsv) {
  fs::remove(*dir_ / "charts/ac.png");
  const CliResult r = plot_in(*dir_, "--db ac.db --out charts/ac.png");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + (*dir_ / "charts/ac.png").string()), std::string::npos)
      << r.output;
  const std::string png = shelter::test::file_text(*dir_ / "charts/ac.png");
  ASSERT_GT(png.size(), 10000u) << "chart not written";
  const json j =
      json::parse(shelter_in(*dir_, "report accuracy-cost --db DIR/ac.db --json").output);
  std::uint32_t panels = 0;
  for (const auto& [case_name, measures] : j["measures"].items())
    panels += static_cast<std::uint32_t>(measures.size());
  ASSERT_GE(panels, 5u);  // dam break: 2, the shelter: fx_max, fx_mean, h2
  const auto [width, height] = png_size(png);
  EXPECT_EQ(width, 520u * 3);
  EXPECT_EQ(height, 400u * ((panels + 2) / 3));
  // the CLI's refusal comes through
  const CliResult absent = plot_in(*dir_, "--db DIR/ac.db --study nothing --out DIR/no.png");
  EXPECT_EQ(absent.code, 2) << absent.output;
  EXPECT_NE(absent.output.find("no study named nothing"), std::string::npos) << absent.output;
  EXPECT_FALSE(fs::exists(*dir_ / "no.png"));
}

// --estimate before anything runs: fitted to the store's runs when given.
TEST_F(AccuracyCostReport, EstimatesBeforeRunningFittedToTheStoresRuns) {
  CliResult r = shelter_in(*dir_, "run dambreak_martin_moyce --estimate --threads 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("built-in rate"), std::string::npos) << r.output;
  r = shelter_in(*dir_, "run dambreak_martin_moyce --estimate --threads 1 --db DIR/ac.db");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("fitted to 5 stored wcsph/single/none runs on 1 thread"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("memory ~"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(*dir_ / "summary.json"));  // nothing was run
  // a study whose every trial is stored costs nothing more; a new one is predicted
  r = shelter_in(*dir_, "sweep DIR/study.json --db DIR/ac.db --estimate");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("8 stored already, 0 to run"), std::string::npos) << r.output;
  json more = small_study();
  more["name"] = "more";
  more["variants"][0]["overrides"]["/resolution/cfl"] = 0.25;
  std::ofstream(*dir_ / "more.json") << more.dump();
  r = shelter_in(*dir_, "sweep DIR/more.json --db DIR/ac.db --estimate --jobs 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("7 stored already, 1 to run"), std::string::npos) << r.output;
  json opt = shelter::test::tiny_optimize_study(
      "opt", {{"/shelter/hull/bow/length", {{"min", 0.05}, {"max", 0.25}}}});
  opt["verify"] = {{"designs", 2}, {"dp", {0.04, 0.035, 0.03}}};
  std::ofstream(*dir_ / "opt.json") << opt.dump();
  r = shelter_in(*dir_, "optimize DIR/opt.json --estimate --threads 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("estimate: 1 combination(s) x 6 evaluations"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("verify 2 design(s) at 3 spacings and a scatter run: "),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(*dir_ / "opt.db"));
  r = shelter_in(*dir_, "report cost-model --db DIR/ac.db");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("fitted to 8 stored runs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Check (each run predicted from all the others): 8 runs"),
            std::string::npos)
      << r.output;
}

// `studies show ID --table` (the demo's table): a header with the parameters' short names and
// the metrics, a rule, one aligned row per trial.
TEST_F(AccuracyCostReport, StudiesShowTableHasOneAlignedRowPerTrial) {
  const CliResult r = shelter_in(*dir_, "studies show 1 --db DIR/ac.db --table");
  ASSERT_EQ(r.code, 0) << r.output;
  std::istringstream in(r.output);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::size_t header = 0;
  while (header < lines.size() && lines[header].rfind("trial  status", 0) != 0) ++header;
  ASSERT_LT(header + 9, lines.size()) << r.output;
  for (const char* col : {"variant", "case", "knob", "value", "front_x_max"})
    EXPECT_NE(lines[header].find(col), std::string::npos) << col << "\n" << r.output;
  EXPECT_EQ(lines[header + 1].find_first_not_of('-'), std::string::npos);
  for (int i = 0; i < 8; ++i) {
    const std::string& row = lines[header + 2 + i];
    EXPECT_EQ(row.size(), lines[header].size()) << "row " << i << " not aligned:\n" << r.output;
    EXPECT_NE(row.find("complete"), std::string::npos) << row;
  }
  EXPECT_NE(lines[header + 2].find("dam break H/8"), std::string::npos) << lines[header + 2];
}

TEST_F(AccuracyCostReport, StudyWithoutLabelsOrAbsentIsRefusedByName) {
  std::ofstream(*dir_ / "plain.json")
      << json({{"kind", "sweep"},
               {"name", "plain"},
               {"base_scene", "dambreak_martin_moyce"},
               {"overrides", small_study()["variants"][0]["overrides"]},
               {"grid", {{"/resolution/cfl", {0.2}}}}})
             .dump();
  ASSERT_EQ(shelter_in(*dir_, "sweep DIR/plain.json --db DIR/ac.db").code, 0);
  CliResult r = shelter_in(*dir_, "report accuracy-cost --db DIR/ac.db --study plain");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no case/knob labels"), std::string::npos) << r.output;
  r = shelter_in(*dir_, "report accuracy-cost --db DIR/ac.db --study nothing");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no study named nothing"), std::string::npos) << r.output;
}

}  // namespace
