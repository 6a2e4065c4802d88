#include "study_best.h"

#include <cmath>

#include "api_error.h"

namespace shelter {

using nlohmann::json;

namespace {

const TrialRecord* trial_number(const std::vector<TrialRecord>& trials, int number) {
  for (const auto& t : trials)
    if (t.number == number) return &t;
  return nullptr;
}

/// The optimisation's answer as stored in result_json, with its trial's row id.
json optimisation_best(const StudyRecord& s, const std::vector<TrialRecord>& trials) {
  if (!s.result.is_object() || !s.result.contains("answer")) return nullptr;
  json best = s.result["answer"];
  const TrialRecord* t = trial_number(trials, best.value("trial", -1));
  best["trial_id"] = t ? json(t->id) : json(nullptr);
  best["refined"] = s.result.value("refined", json::array());
  // The answer's numerical uncertainty when the study verified it: the objective's band at the
  // finest verify spacing, and whether the margin over the runner-up exceeds the bands.
  if (s.result.contains("verification")) best["verification"] = s.result["verification"];
  best["study_status"] = s.result.value("status", "");
  return best;
}

json sweep_best(const std::vector<TrialRecord>& trials, const BestQuery& q) {
  const TrialRecord* best = nullptr;
  for (const auto& t : trials) {
    if (t.status != TrialState::Complete) continue;
    const auto it = t.metrics.find(q.metric);
    if (it == t.metrics.end() || !std::isfinite(it->second)) continue;
    const double v = it->second, b = best ? best->metrics.at(q.metric) : 0;
    if (!best || (q.direction == "min" ? v < b : v > b)) best = &t;
  }
  if (!best) return nullptr;
  return {{"by", q.metric},          {"direction", q.direction},
          {"trial", best->number},   {"trial_id", best->id},
          {"params", best->params},  {"value", best->metrics.at(q.metric)},
          {"metrics", best->metrics}};
}

}  // namespace

BestQuery best_query(const StudyRecord& s, const std::string& best_by,
                     const std::string& direction) {
  std::vector<InputProblem> problems;
  BestQuery q;
  if (s.kind == "optimize" && !best_by.empty())
    problems.push_back({"?best_by",
                        "an optimisation's best is its answer (its objective); "
                        "best_by is for sweeps"});
  q.metric = best_by.empty() && !s.record.empty() ? s.record.front() : best_by;
  if (!direction.empty()) q.direction = direction;
  if (q.direction != "min" && q.direction != "max")
    problems.push_back({"?best_direction", "must be min or max, not \"" + direction + "\""});
  if (!problems.empty()) throw ApiError(400, "bad query parameter", problems);
  return q;
}

json study_best(const StudyRecord& s, const std::vector<TrialRecord>& trials, const BestQuery& q) {
  if (s.kind == "optimize") return optimisation_best(s, trials);
  if (q.metric.empty()) return nullptr;
  return sweep_best(trials, q);
}

}  // namespace shelter
