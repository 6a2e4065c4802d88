#pragma once
/// An optimisation's answer with its numerical uncertainty: the answer and the runners-up run
/// at three or more spacings (the study's `verify`), the objective's and each scored metric's
/// grid convergence index at the finest (grid_convergence.h), and whether the answer's margin
/// over the runner-up exceeds the two uncertainties. When it does not, the "best design" is
/// decided by the grid, and the verdict says so.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "search/design_evaluator.h"
#include "search/grid_convergence.h"
#include "study/optimize_spec.h"

namespace shelter {

/// The verdict when the first two designs' bands do not overlap.
inline constexpr const char* kVerdictDistinguishable = "distinguishable";
/// The verdict when they do: the ranking is decided by the grid.
inline constexpr const char* kVerdictWithinGridError = "within the grid error";

/// One design run at every verify spacing.
struct DesignVerification {
  nlohmann::json params;       ///< the design
  std::vector<int> trials;     ///< its verify trials, coarsest spacing first
  std::vector<double> dp;      ///< the spacings they ran at (m)
  std::vector<double> values;  ///< the objective at each spacing (NaN where none)
  bool ok = false;             ///< every spacing gave a complete result with the objective
  std::string reason;          ///< why not, when not ok
  GridUncertainty objective;   ///< the objective at the finest spacing, with its band
  std::map<std::string, GridUncertainty> metrics;  ///< the objective's and constraints' metrics
};

/// The verify stage's outcome.
struct AnswerVerification {
  std::vector<DesignVerification> designs;  ///< the answer first, then the runners-up
  std::string verdict;     ///< kVerdictDistinguishable, kVerdictWithinGridError, or why neither
  double margin = 0;       ///< |objective(runner-up) - objective(answer)| at the finest spacing
  double combined = 0;     ///< the two designs' uncertainties added
  bool order_kept = true;  ///< the answer is still below the runner-up at the finest spacing
  std::string text;        ///< the verdict in a sentence
};

/// The verification of `designs` (each a list of evaluation indices, one per verify spacing,
/// coarsest first) from the report's evaluations. The band uses the three finest spacings.
AnswerVerification verify_answer(const OptimizeSpec& spec, const std::vector<Evaluation>& all,
                                 const std::vector<std::vector<int>>& designs);

/// As stored in the study's result and shown by the CLI, the API's `best` and the web page,
/// with the study's verify spacings.
nlohmann::json verification_json(const AnswerVerification& v, const OptimizeSpec& spec);

/// "12.3 +- 0.4" with the significant digits the uncertainty allows.
std::string value_with_uncertainty(double value, double uncertainty);

}  // namespace shelter
