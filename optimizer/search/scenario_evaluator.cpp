#include "search/scenario_evaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/scene_error.h"
#include "study/optimize_resolution.h"

namespace shelter {

std::map<std::string, int> worst_directions(const OptimizeSpec& spec) {
  std::map<std::string, int> objective, constraint;
  std::vector<InputProblem> problems;
  for (const auto& t : spec.objective) objective[t.metric] = t.weight < 0 ? -1 : 1;
  for (const auto& c : spec.constraints) {
    const int d = c.upper ? 1 : -1;
    if (constraint.count(c.metric) && constraint[c.metric] != d)
      problems.push_back({"/aggregate", c.metric + " is bounded from above and below: its worst "
                                                   "case over the scenarios is not one value"});
    constraint[c.metric] = d;
  }
  for (const auto& [m, d] : constraint) {
    if (!objective.count(m)) continue;
    if (spec.aggregate.kind != "max")
      problems.push_back({"/aggregate", m + " is the objective's " + spec.aggregate.kind +
                                            " over the scenarios and a constraint's worst case: "
                                            "one metric cannot be both"});
    else if (objective[m] != d)
      problems.push_back({"/aggregate", m + " is minimised and bounded from below (or the other "
                                            "way): its worst case over the scenarios is not one "
                                            "value"});
  }
  if (!problems.empty()) throw InputError(problems);
  std::map<std::string, int> out = objective;
  for (const auto& [m, d] : constraint) out[m] = d;
  return out;
}

std::map<std::string, double> aggregate_scenarios(
    const OptimizeSpec& spec, const std::vector<std::map<std::string, double>>& scenarios,
    int* worst) {
  const auto direction = worst_directions(spec);
  std::map<std::string, bool> in_objective;
  for (const auto& t : spec.objective) in_objective[t.metric] = true;
  std::map<std::string, double> out;
  if (worst) *worst = 0;
  if (scenarios.empty()) return out;
  for (const auto& [name, first] : scenarios.front()) {
    bool everywhere = true;
    for (const auto& s : scenarios) everywhere = everywhere && s.count(name);
    if (!everywhere) continue;
    const bool averaged = in_objective.count(name) && spec.aggregate.kind != "max";
    if (averaged) {
      double sum = 0;
      for (std::size_t k = 0; k < scenarios.size(); ++k) {
        const double w = spec.aggregate.kind == "weights"
                             ? spec.aggregate.weights.at(spec.scenarios[k].name)
                             : 1.0 / static_cast<double>(scenarios.size());
        sum += w * scenarios[k].at(name);
      }
      out[name] = sum;
      continue;
    }
    const auto it = direction.find(name);
    const int d = it == direction.end() ? 1 : it->second;
    std::size_t pick = 0;
    for (std::size_t k = 1; k < scenarios.size(); ++k)
      if (d * scenarios[k].at(name) > d * scenarios[pick].at(name)) pick = k;
    out[name] = scenarios[pick].at(name);
    if (worst && spec.aggregate.kind == "max" && !spec.objective.empty() &&
        name == spec.objective.front().metric)
      *worst = static_cast<int>(pick);
  }
  return out;
}

ScenarioEvaluator::ScenarioEvaluator(DesignEvaluator& inner, const OptimizeSpec& spec)
    : inner_(inner), spec_(spec) {
  worst_directions(spec_);  // a study whose worst case is not one value is refused up front
}

std::map<std::string, double> ScenarioEvaluator::design_metrics(const nlohmann::json& params) {
  return inner_.design_metrics(params);
}

Evaluation ScenarioEvaluator::evaluate(const EvaluationRequest& req) {
  const int n = static_cast<int>(spec_.scenarios.size());
  std::vector<Evaluation> each;
  std::string stop;  // why the design's remaining scenarios are recorded without running
  for (int k = 0; k < n; ++k) {
    const Scenario& sc = spec_.scenarios[static_cast<std::size_t>(k)];
    EvaluationRequest sub = req;
    sub.trial = req.trial * n + k;
    sub.params = with_scenario(req.params, sc);
    if (spec_.aggregate.kind != "max") sub.prune_above.reset();  // a mean is not bounded by one
    if (sub.skip_reason.empty()) sub.skip_reason = stop;
    Evaluation e = inner_.evaluate(sub);
    if (e.status == TrialState::Cancelled) {  // stopped: the rest runs when the study resumes
      e.trial = sub.trial;
      e.params = req.params;
      return e;
    }
    if (stop.empty() && e.status != TrialState::Complete)
      stop = "scenario \"" + sc.name + "\" ended " + state_name(e.status) +
             (e.reason.empty() ? "" : " (" + e.reason + ")") + ": the design is decided by it";
    each.push_back(std::move(e));
  }
  Evaluation out = each.front();
  out.params = req.params;
  out.simulated = out.cached = false;
  out.wall_s = 0;
  bool all_cached = true;
  for (const auto& e : each) {
    out.simulated = out.simulated || e.simulated;
    all_cached = all_cached && e.cached;
    out.wall_s += e.wall_s;
  }
  out.cached = all_cached;
  for (std::size_t k = 0; k < each.size(); ++k)
    if (each[k].status != TrialState::Complete) {  // the first scenario that decided it
      out.status = each[k].status;
      out.reason = "scenario \"" + spec_.scenarios[k].name + "\": " + each[k].reason;
      out.metrics = each[k].metrics;
      out.pruned_bound = each[k].pruned_bound;
      out.trial = each[k].trial;
      return out;
    }
  std::vector<std::map<std::string, double>> metrics;
  for (const auto& e : each) metrics.push_back(e.metrics);
  int worst = 0;
  out.metrics = aggregate_scenarios(spec_, metrics, &worst);
  out.metrics["scenario_worst"] = worst;
  out.trial = each[static_cast<std::size_t>(worst)].trial;
  return out;
}

void ScenarioEvaluator::judged(const Evaluation& e) {
  const int n = static_cast<int>(spec_.scenarios.size());
  const int design = e.trial / n;
  for (int k = 0; k < n; ++k) {
    Evaluation one = e;
    one.trial = design * n + k;
    inner_.judged(one);
  }
}

}  // namespace shelter
