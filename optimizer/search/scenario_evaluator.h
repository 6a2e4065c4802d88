#pragma once
/// Every design evaluated on each of the study's scenarios (study/scenario_spec.h): one stored
/// trial per scenario, numbered design x scenarios + scenario so that a design's trials are
/// consecutive, and one evaluation for the loop whose metrics aggregate them. An objective
/// metric takes the study's aggregate (its worst case, mean or weighted mean); a constrained
/// metric its worst case (a design must hold in every scenario); any other metric its largest.
/// Under the worst case pruning stays exact: a scenario whose running max passes the bound
/// decides the design, and its other scenarios are recorded without running.
#include <map>
#include <string>
#include <vector>

#include "search/design_evaluator.h"
#include "study/optimize_spec.h"

namespace shelter {

/// Which way a metric is worse in a study's worst case: +1 larger, -1 smaller, absent: larger.
/// Throws InputError at /aggregate for a metric that the objective and a constraint pull both
/// ways, or that the objective averages and a constraint bounds.
std::map<std::string, int> worst_directions(const OptimizeSpec& spec);

/// One design's metrics from its scenarios' (in the spec's order), and the index of the
/// scenario that set the objective's aggregate (its worst case; the first under a mean).
std::map<std::string, double> aggregate_scenarios(
    const OptimizeSpec& spec, const std::vector<std::map<std::string, double>>& scenarios,
    int* worst = nullptr);

/// The scenarios' evaluator, over the one that runs each trial.
class ScenarioEvaluator : public DesignEvaluator {
 public:
  /// Evaluates through `inner`, which outlives it.
  ScenarioEvaluator(DesignEvaluator& inner, const OptimizeSpec& spec);
  /// The design's own metrics, the same in every scenario.
  std::map<std::string, double> design_metrics(const nlohmann::json& params) override;
  /// The design on each scenario in turn, then their aggregate.
  Evaluation evaluate(const EvaluationRequest& request) override;
  /// Stores the design's objective and feasibility on each of its scenarios' trials.
  void judged(const Evaluation& evaluation) override;

 private:
  DesignEvaluator& inner_;
  const OptimizeSpec& spec_;
};

}  // namespace shelter
