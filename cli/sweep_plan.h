#pragma once
/// `shelter sweep STUDY --dry-run`: the trials a study would make, without a store or a run.
#include "study_points.h"

namespace shelter::cli {

/// Prints each grid point with its scene hash, resolution and estimated size and steps, marks
/// points whose scene repeats an earlier one (a cache hit, not a second run), and the totals.
void print_sweep_plan(const ResolvedStudy& study);

}  // namespace shelter::cli
