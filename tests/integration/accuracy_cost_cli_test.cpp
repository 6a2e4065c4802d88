// `shelter report accuracy-cost` (issue 14) on a real store written by a real `shelter sweep` of
// a small accuracy-cost study: a coarse Martin & Moyce dam break at four spacings and one other
// time-step factor, and a tiny fixed shelter at three spacings. The errors, references, Pareto
// front and recommendations come from those runs, the chart from gnuplot.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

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

TEST_F(AccuracyCostReport, TextTableAndChart) {
  fs::remove(*dir_ / "ac.png");
  const CliResult r = shelter_in(*dir_, "report accuracy-cost --db DIR/ac.db --png DIR/ac.png");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("dambreak"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("residual_rms"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Cheapest setting within each tolerance"), std::string::npos);
  const std::string png = shelter::test::file_text(*dir_ / "ac.png");
  ASSERT_GT(png.size(), 10000u) << "chart not written";
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

// --estimate (issue 14 part 2) before anything runs: fitted to the store's runs when given.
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
  std::ofstream(*dir_ / "opt.json")
      << shelter::test::tiny_optimize_study(
             "opt", {{"/shelter/hull/bow/length", {{"min", 0.05}, {"max", 0.25}}}})
             .dump();
  r = shelter_in(*dir_, "optimize DIR/opt.json --estimate --threads 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("estimate: 1 combination(s) x 6 evaluations"), std::string::npos)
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
