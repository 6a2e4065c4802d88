#pragma once
/// What `shelter optimize` prints: a line per evaluation and the final report (best design,
/// its metrics and margins to the constraints, the refined result), and the same as JSON.
#include <nlohmann/json.hpp>

#include "optimize_loop.h"

namespace shelter::cli {

/// One line for an evaluation.
void print_evaluation(const Evaluation& e, const OptimizeSpec& spec);

/// The final report on stdout.
void print_report(const OptimizeReport& r, const OptimizeSpec& spec, long long study_id,
                  int replayed);

/// The answer, the best search design, the refined designs and the runs, for the store.
nlohmann::json report_json(const OptimizeReport& r, const OptimizeSpec& spec);

}  // namespace shelter::cli
