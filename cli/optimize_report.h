#pragma once
/// What `shelter optimize` prints: a line per evaluation and the final report (best design,
/// its metrics and margins to the constraints, the refined result).
#include "search/nlopt_search.h"

namespace shelter::cli {

/// One line for an evaluation.
void print_evaluation(const Evaluation& e, const OptimizeSpec& spec);

/// The final report on stdout.
void print_report(const OptimizeReport& r, const OptimizeSpec& spec, long long study_id,
                  int replayed);

}  // namespace shelter::cli
