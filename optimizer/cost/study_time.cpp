#include "cost/study_time.h"

#include <algorithm>
#include <vector>

namespace shelter {

namespace {

/// Wall time of trials of these lengths on `jobs` slots, longest first to the freest slot.
double schedule_seconds(std::vector<double> seconds, int jobs) {
  std::sort(seconds.rbegin(), seconds.rend());
  std::vector<double> slot(static_cast<std::size_t>(std::max(1, jobs)), 0.0);
  for (double s : seconds) *std::min_element(slot.begin(), slot.end()) += s;
  return *std::max_element(slot.begin(), slot.end());
}

/// Takes one trial's prediction into the totals' costliest trial and peak memory.
void count_trial(StudyTime& t, const CostPrediction& p) {
  t.peak_mb = std::max(t.peak_mb, p.memory_mb);
  if (p.seconds >= t.trial_s) {
    t.trial_s = p.seconds;
    t.basis = p.basis;
  }
}

}  // namespace

std::set<std::string> complete_scenes(StudyStore& store, const ResolvedStudy& study) {
  std::set<std::string> out;
  for (const auto& p : study.points)
    if (!out.count(p.scene_hash) && store.has_complete(p.scene_hash)) out.insert(p.scene_hash);
  return out;
}

nlohmann::json prediction_json(const StudyTime& t) {
  return {{"predicted_trial_s", t.trial_s},
          {"predicted_study_s", t.expected_wall_s()},
          {"predicted_basis", t.basis}};
}

int evaluations_per_combination(const OptimizeSpec& spec) {
  return (spec.variables.empty() ? 1 : spec.max_evals) * spec.starts;
}

StudyTime predict_sweep_time(const ResolvedStudy& study, const CostModel& model, int threads,
                             int jobs, const std::set<std::string>& stored) {
  StudyTime t;
  std::set<std::string> seen;
  std::vector<double> seconds;
  for (const auto& p : study.points) {
    if (!seen.insert(p.scene_hash).second) continue;
    if (stored.count(p.scene_hash)) {
      ++t.stored;
      continue;
    }
    const CostPrediction c = model.predict(p.parsed, threads);
    count_trial(t, c);
    seconds.push_back(c.seconds);
    t.total_s += c.seconds;
  }
  t.to_run = static_cast<int>(seconds.size());
  t.wall_s = schedule_seconds(std::move(seconds), jobs);
  return t;
}

StudyTime predict_optimize_time(const ResolvedOptimizeStudy& study, const CostModel& model,
                                int threads, int jobs) {
  const OptimizeSpec& spec = study.spec;
  const int per_run = evaluations_per_combination(spec);
  StudyTime t;
  double refine_each = 0;
  // With scenarios a design costs its scenarios' runs: the base scene's cost times their ratio,
  // taken at the search fidelity on the initial design (the base scene itself never runs).
  double scenarios = 1;
  int scenario_count = 1;
  if (!study.scenario_scenes.empty() && !study.initial_scenes.empty()) {
    const double base = model.predict(study.initial_scenes[0].parsed, threads).seconds;
    double sum = 0;
    for (const TrialPoint& p : study.scenario_scenes)
      sum += model.predict(p.parsed, threads).seconds;
    scenarios = base > 0 ? sum / base : static_cast<double>(study.scenario_scenes.size());
    scenario_count = static_cast<int>(study.scenario_scenes.size());
  }
  // initial_scenes holds each combination's search scene, then its refine scene when refining.
  const std::size_t stride = spec.refine_best > 0 ? 2 : 1;
  for (std::size_t i = 0; i < study.initial_scenes.size(); ++i) {
    CostPrediction p = model.predict(study.initial_scenes[i].parsed, threads);
    count_trial(t, p);
    p.seconds *= scenarios;
    if (i % stride == 0)
      t.search_s += per_run * p.seconds;
    else
      refine_each = std::max(refine_each, p.seconds);
  }
  const int side = std::max(1, std::min(jobs, static_cast<int>(spec.runs())));
  const int refine_side = std::max(1, std::min(jobs, spec.refine_best));
  t.wall_s = t.search_s / side + refine_each * ((spec.refine_best + refine_side - 1) / refine_side);
  t.refine_s = refine_each * spec.refine_best;
  // The verify stage: each verified design at every verify run (each spacing, then the scatter
  // run), side by side up to `jobs`. A run whose scene is the search's or the refinement's own
  // (the same resolved scene for the initial design, hence for every design) is a cache hit for
  // the designs that ran there (the verified ones are the refined, then the best searched).
  const std::string search_hash =
      study.initial_scenes.empty() ? std::string() : study.initial_scenes[0].scene_hash;
  const std::string refine_hash = spec.refine_best > 0 && study.initial_scenes.size() > 1
                                      ? study.initial_scenes[1].scene_hash
                                      : std::string();
  std::vector<double> verify_runs;
  for (const TrialPoint& p : study.verify_scenes) {
    if (p.scene_hash == search_hash ||
        (spec.refine_best >= spec.verify_designs && p.scene_hash == refine_hash))
      continue;
    const CostPrediction c = model.predict(p.parsed, threads);
    count_trial(t, c);
    for (int d = 0; d < spec.verify_designs; ++d) verify_runs.push_back(c.seconds * scenarios);
  }
  for (double s : verify_runs) t.verify_s += s;
  const int verify_count = static_cast<int>(verify_runs.size());
  t.wall_s += schedule_seconds(std::move(verify_runs), jobs);
  t.total_s = t.search_s + t.refine_s + t.verify_s;
  t.to_run = scenario_count *
             (per_run * static_cast<int>(spec.combinations()) + spec.refine_best + verify_count);
  t.budget_s = spec.max_wall_s;
  return t;
}

}  // namespace shelter
