#pragma once
/// What a whole study would cost before it runs, from the cost model's prediction of each
/// trial: the one prediction that `shelter sweep|optimize --estimate`, the progress bar and
/// the API's estimate all show, so the CLI and the server give the same figure for the same
/// study and store.
///
/// A sweep counts each distinct scene once (a repeated scene is a cache hit) and not at all
/// when the store holds it complete; its trials go longest first to the freest of `jobs`
/// slots. An optimisation counts every NLopt run's evaluations at the cost of its
/// combination's initial design at the search fidelity, then the refined designs at the refine
/// fidelity, then the verified designs at each verify spacing; the runs go side by side up to
/// `jobs` at once, and the study's max_wall_s stops it.
#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "cost/cost_model.h"
#include "store/study_store.h"
#include "study/optimize_resolution.h"
#include "study/study_resolution.h"

namespace shelter {

/// A study's predicted wall time and memory.
struct StudyTime {
  double trial_s = 0;              ///< the costliest trial to run (s)
  std::string basis;               ///< on what the costliest trial's rate rests
  double total_s = 0;              ///< every trial to run, one after another (s)
  double wall_s = 0;               ///< with `jobs` at once, to the end (s)
  std::optional<double> budget_s;  ///< the study's own wall budget, when it has one (s)
  double peak_mb = 0;              ///< memory of the largest trial (MB)
  int to_run = 0;                  ///< trials to run (a sweep: distinct scenes not stored)
  int stored = 0;                  ///< a sweep's distinct scenes complete in the store already
  double search_s = 0;             ///< an optimisation's search evaluations, one after another (s)
  double refine_s = 0;             ///< its refined designs, one after another (s)
  double verify_s = 0;  ///< its verified designs at every verify spacing, one after another (s)

  /// The wall time the study is expected to take: to its end, or to its budget.
  double expected_wall_s() const { return budget_s ? std::min(wall_s, *budget_s) : wall_s; }
};

/// A sweep on `jobs` slots of `threads` threads each; `stored` holds the scene hashes the
/// store has complete.
StudyTime predict_sweep_time(const ResolvedStudy& study, const CostModel& model, int threads,
                             int jobs, const std::set<std::string>& stored);

/// The distinct scenes of a sweep that `store` holds complete (they cost nothing).
std::set<std::string> complete_scenes(StudyStore& store, const ResolvedStudy& study);

/// An optimisation with `jobs` evaluations at once, each on `threads` threads.
StudyTime predict_optimize_time(const ResolvedOptimizeStudy& study, const CostModel& model,
                                int threads, int jobs);

/// The prediction as `--estimate --json` and the API's estimate give it: predicted_trial_s,
/// predicted_study_s (expected_wall_s) and predicted_basis.
nlohmann::json prediction_json(const StudyTime& t);

/// Evaluations of one NLopt run of the study (its max_evals, or 1 without continuous
/// variables) times its starts.
int evaluations_per_combination(const OptimizeSpec& spec);

}  // namespace shelter
