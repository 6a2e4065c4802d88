#pragma once
/// What `shelter optimize` prints: a line per evaluation and the final report (best design,
/// its metrics and margins to the constraints, the refined result).
#include "search/nlopt_search.h"

namespace shelter::cli {

/// One line for an evaluation.
void print_evaluation(const Evaluation& e, const OptimizeSpec& spec);

/// The verify stage as stored (verification_json): each design's objective by spacing, its
/// band and its metrics' bands, and the verdict.
void print_verification(const nlohmann::json& verification);

/// A stored optimisation result's answer (with its uncertainty when verified) and verification.
void print_stored_answer(const nlohmann::json& result);

/// The final report on stdout.
void print_report(const OptimizeReport& r, const OptimizeSpec& spec, long long study_id,
                  int replayed);

}  // namespace shelter::cli
