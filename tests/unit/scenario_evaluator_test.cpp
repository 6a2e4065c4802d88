// Designs evaluated over a study's scenarios (search/scenario_evaluator.h, study/scenario_spec.h):
// the aggregate of each metric by hand, the trials each design becomes, exact pruning under the
// worst case, and the study files a scenario study refuses.
#include "search/scenario_evaluator.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene/scene_error.h"
#include "study/optimize_resolution.h"
#include "support/cli_store_support.h"
#include "support/test_support.h"

namespace shelter {
namespace {

using nlohmann::json;

/// Two scenarios, a weak and a strong bore, minimising support_max under a capacity and a
/// heave bound.
OptimizeSpec two_bores(const json& aggregate = nullptr) {
  json doc = test::tiny_optimize_study(
      "bores", {{"/shelter/hull/bow/length", {{"min", 0.0}, {"max", 0.2}}}});
  doc["objective"] = "support_max";
  doc["constraints"] = {"capacity_m3 >= 0.001", "az_max_g <= 0.2"};
  doc["scenarios"] = {{{"name", "weak"}, {"overrides", {{"/fluid/columns/0/max/2", 0.13}}}},
                      {{"name", "strong"}, {"overrides", {{"/fluid/columns/0/max/2", 0.2}}}}};
  if (!aggregate.is_null()) doc["aggregate"] = aggregate;
  return parse_optimize_spec(doc);
}

TEST(ScenarioAggregate, EachMetricTakesItsWorstCaseMeanOrWeightsByHand) {
  const std::vector<std::map<std::string, double>> bores = {
      {{"support_max", 10}, {"capacity_m3", 0.003}, {"az_max_g", 0.15}, {"h2", 0.06}},
      {{"support_max", 25}, {"capacity_m3", 0.002}, {"az_max_g", 0.05}, {"h2", 0.09}}};
  int worst = -1;
  auto m = aggregate_scenarios(two_bores(), bores, &worst);
  EXPECT_DOUBLE_EQ(m.at("support_max"), 25);     // the objective: its largest
  EXPECT_DOUBLE_EQ(m.at("capacity_m3"), 0.002);  // bounded from below: its smallest
  EXPECT_DOUBLE_EQ(m.at("az_max_g"), 0.15);      // bounded from above: its largest
  EXPECT_DOUBLE_EQ(m.at("h2"), 0.09);            // any other: its largest
  EXPECT_EQ(worst, 1);
  m = aggregate_scenarios(two_bores("mean"), bores, &worst);
  EXPECT_DOUBLE_EQ(m.at("support_max"), 17.5);  // (10 + 25) / 2
  EXPECT_DOUBLE_EQ(m.at("az_max_g"), 0.15);     // a constraint stays the worst case
  m = aggregate_scenarios(two_bores({{"weights", {{"weak", 3}, {"strong", 1}}}}), bores);
  EXPECT_DOUBLE_EQ(m.at("support_max"), 0.75 * 10 + 0.25 * 25);
  // A metric missing in one scenario is not aggregated.
  auto partial = bores;
  partial[0].erase("h2");
  EXPECT_EQ(aggregate_scenarios(two_bores(), partial).count("h2"), 0u);
}

/// Test double of the per-trial evaluator: support_max = 100 x bow length x the scenario's
/// column height, az_max_g = 0.1; it records each request, honours prune_above and skip_reason.
struct BoreDouble : DesignEvaluator {
  std::vector<EvaluationRequest> requests;
  std::vector<int> judged_trials;
  std::map<std::string, double> design_metrics(const json&) override {
    return {{"capacity_m3", 0.003}};
  }
  Evaluation evaluate(const EvaluationRequest& r) override {
    requests.push_back(r);
    Evaluation e;
    e.trial = r.trial;
    e.params = r.params;
    e.phase = r.phase;
    if (!r.skip_reason.empty()) {
      e.status = TrialState::Pruned;
      e.reason = r.skip_reason;
      e.metrics = r.design_metrics;
      return e;
    }
    const double load = 100 * r.params.at("/shelter/hull/bow/length").get<double>() *
                        r.params.at("/fluid/columns/0/max/2").get<double>();
    if (r.prune_above && load > *r.prune_above) {
      e.status = TrialState::Pruned;
      e.reason = "running max above the bound";
      e.pruned_bound = load;
      return e;
    }
    e.status = TrialState::Complete;
    e.simulated = true;
    e.wall_s = 1;
    e.metrics = {{"support_max", load}, {"az_max_g", 0.1}, {"capacity_m3", 0.003}};
    return e;
  }
  void judged(const Evaluation& e) override { judged_trials.push_back(e.trial); }
};

TEST(ScenarioEvaluator, ADesignIsOneTrialPerScenarioAndItsWorstCaseIsTheEvaluation) {
  const OptimizeSpec spec = two_bores();
  BoreDouble inner;
  ScenarioEvaluator scenarios(inner, spec);
  EvaluationRequest req;
  req.trial = 3;
  req.params = {{"/shelter/hull/bow/length", 0.1}};
  const Evaluation e = scenarios.evaluate(req);
  ASSERT_EQ(inner.requests.size(), 2u);
  EXPECT_EQ(inner.requests[0].trial, 6);  // design 3 of a two-scenario study: trials 6 and 7
  EXPECT_EQ(inner.requests[1].trial, 7);
  EXPECT_EQ(inner.requests[0].params.at("scenario"), "weak");
  EXPECT_DOUBLE_EQ(inner.requests[1].params.at("/fluid/columns/0/max/2").get<double>(), 0.2);
  EXPECT_EQ(e.status, TrialState::Complete);
  EXPECT_DOUBLE_EQ(e.metrics.at("support_max"), 100 * 0.1 * 0.2);  // the strong bore's
  EXPECT_DOUBLE_EQ(e.metrics.at("scenario_worst"), 1);
  EXPECT_EQ(e.trial, 7);            // the trial that set the worst case
  EXPECT_EQ(e.params, req.params);  // the loop sees its design
  EXPECT_DOUBLE_EQ(e.wall_s, 2);
  scenarios.judged(e);
  EXPECT_EQ(inner.judged_trials, (std::vector<int>{6, 7}));
}

TEST(ScenarioEvaluator, UnderTheWorstCaseTheFirstScenarioAboveTheBoundDecidesAndTheRestDoNotRun) {
  BoreDouble inner;
  const OptimizeSpec spec = two_bores();
  ScenarioEvaluator scenarios(inner, spec);
  EvaluationRequest req;
  req.trial = 0;
  req.params = {{"/shelter/hull/bow/length", 0.1}};
  req.prune_above = 1.0;  // the weak bore gives 1.3 > 1.0
  const Evaluation e = scenarios.evaluate(req);
  EXPECT_EQ(e.status, TrialState::Pruned);
  EXPECT_DOUBLE_EQ(e.pruned_bound, 1.3);
  EXPECT_EQ(e.trial, 0);
  ASSERT_EQ(inner.requests.size(), 2u);
  EXPECT_FALSE(inner.requests[1].skip_reason.empty());  // recorded, not simulated
  EXPECT_NE(inner.requests[1].skip_reason.find("weak"), std::string::npos);
  // Under a mean one scenario bounds nothing: no bound is passed down, both run.
  BoreDouble mean_inner;
  const OptimizeSpec mean_spec = two_bores("mean");
  ScenarioEvaluator mean(mean_inner, mean_spec);
  const Evaluation m = mean.evaluate(req);
  EXPECT_EQ(m.status, TrialState::Complete);
  EXPECT_FALSE(mean_inner.requests[0].prune_above.has_value());
  EXPECT_DOUBLE_EQ(m.metrics.at("support_max"), (1.3 + 2.0) / 2);
}

bool refused_at(const json& doc, const std::string& path) {
  try {
    parse_optimize_spec(doc);
  } catch (const InputError& e) {
    for (const auto& p : e.problems())
      if (p.path == path) return true;
  }
  return false;
}

TEST(ScenarioSpec, MalformedScenariosAreRefusedByPath) {
  json doc = test::tiny_optimize_study(
      "bad", {{"/shelter/hull/bow/length", {{"min", 0.0}, {"max", 0.2}}}});
  const json weak = {{"name", "weak"}, {"overrides", {{"/fluid/columns/0/max/2", 0.13}}}};
  doc["scenarios"] = {weak};
  EXPECT_TRUE(refused_at(doc, "/scenarios"));  // one scenario is the base scene
  doc["scenarios"] = {weak, weak};
  EXPECT_TRUE(refused_at(doc, "/scenarios/1/name"));
  doc["scenarios"] = {weak, {{"name", "empty"}, {"overrides", json::object()}}};
  EXPECT_TRUE(refused_at(doc, "/scenarios/1/overrides"));
  doc["scenarios"] = {weak, {{"name", "strong"}, {"overrides", {{"/fluid/columns/0/max/2", 0.2}}}}};
  doc["aggregate"] = {{"weights", {{"weak", 1}}}};
  EXPECT_TRUE(refused_at(doc, "/aggregate/weights"));
  doc["aggregate"] = {{"weights", {{"weak", 1}, {"strong", -1}}}};
  EXPECT_TRUE(refused_at(doc, "/aggregate/weights/strong"));
  doc["aggregate"] = "median";
  EXPECT_TRUE(refused_at(doc, "/aggregate"));
  doc["aggregate"] = "mean";
  EXPECT_NO_THROW(parse_optimize_spec(doc));
  // A scenario may not fix a design variable, and must make a scene with the initial design.
  const SceneLoader load = [](const std::string& name) { return test::scene_json(name); };
  json fixes = doc;
  fixes["scenarios"][1]["overrides"] = {{"/shelter/hull/bow/length", 0.1}};
  try {
    resolve_optimize_study(parse_optimize_spec(fixes), load);
    ADD_FAILURE() << "a scenario fixing a variable must be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().at(0).path, "/scenarios/1/overrides/~1shelter~1hull~1bow~1length");
  }
  json tall = doc;
  tall["scenarios"][1]["overrides"] = {{"/resolution/dp", -1.0}};
  try {
    resolve_optimize_study(parse_optimize_spec(tall), load);
    ADD_FAILURE() << "a scenario that makes no scene must be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().at(0).path, "/scenarios/1/overrides/~1resolution~1dp");
  }
  // The objective averaged and the same metric bounded: one value cannot be both.
  json both = doc;
  both["objective"] = "az_max_g";
  both["constraints"] = {"az_max_g <= 0.2"};
  EXPECT_THROW(worst_directions(parse_optimize_spec(both)), InputError);
}

// The shipped robust study resolves: both bores make scenes, the strong one in its raised
// channel, and each design costs both runs.
TEST(ScenarioSpec, TheShippedRobustStudyResolvesOnBothBores) {
  const SceneLoader load = [](const std::string& name) { return test::scene_json(name); };
  const json doc =
      read_json_file(std::string(SHELTER_SCENES_DIR) + "/../robust_streamline.study.json");
  const ResolvedOptimizeStudy study = resolve_optimize_study(parse_optimize_spec(doc), load);
  ASSERT_EQ(study.scenario_scenes.size(), 2u);
  EXPECT_EQ(study.spec.aggregate.kind, "max");
  const Scene& weak = study.scenario_scenes[0].parsed;
  const Scene& strong = study.scenario_scenes[1].parsed;
  EXPECT_NEAR(weak.fluid.columns[0].max[2], 0.13, 1e-12);
  EXPECT_NEAR(strong.fluid.columns[0].max[2], 0.32, 1e-12);
  EXPECT_NEAR(strong.domain.box.max[2], 0.36, 1e-12);
  EXPECT_EQ(study.scenario_scenes[0].params.at("scenario"), "bore_59mm");
  EXPECT_NE(study.scenario_scenes[0].scene_hash, study.scenario_scenes[1].scene_hash);
}

}  // namespace
}  // namespace shelter
