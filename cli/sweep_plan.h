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

/// Prints each grid point with its scene hash, resolution and estimated size and steps, marks
/// points whose scene repeats an earlier one (a cache hit, not a second run), and the totals;
/// with `cost`, each trial's predicted wall time and memory and the study's (study_time.h).
void print_sweep_plan(const ResolvedStudy& study, const SweepPlanCost* cost = nullptr);

}  // namespace shelter::cli
