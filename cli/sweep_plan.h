#pragma once
/// `shelter sweep STUDY --dry-run | --estimate`: the trials a study would make, without running.
#include <set>
#include <string>

#include "cost/cost_model.h"
#include "study/study_resolution.h"

namespace shelter::cli {

/// What --estimate adds to the plan: the model, how trials would run, what is stored already.
struct SweepPlanCost {
  const CostModel* model = nullptr;  ///< predicts each trial's seconds and memory
  int threads_per_job = 1;           ///< threads of each trial
  int jobs = 1;                      ///< trials at once
  std::set<std::string> stored;      ///< scene hashes complete in the store (cost nothing)
};

/// Predicted wall time of the study's trials not yet stored on cost.jobs slots (s).
double predicted_sweep_seconds(const ResolvedStudy& study, const SweepPlanCost& cost);

/// Prints each grid point with its scene hash, resolution and estimated size and steps, marks
/// points whose scene repeats an earlier one (a cache hit, not a second run), and the totals;
/// with `cost`, each trial's predicted wall time and memory and the study's wall time.
void print_sweep_plan(const ResolvedStudy& study, const SweepPlanCost* cost = nullptr);

}  // namespace shelter::cli
