#pragma once
/// An optimisation's answer with its numerical uncertainty: the answer and the runners-up run
/// at three or more spacings (the study's `verify`), the objective's and each scored metric's
/// grid convergence index at the finest (grid_convergence.h), their run-to-run scatter there,
/// and whether the answer's margin over the runner-up exceeds the two uncertainties. When it
/// does not, the "best design" is decided by the grid (or by round-off), and the verdict says so.
///
/// The scatter: each design runs once more at the finest spacing with its time step perturbed
/// by kScatterCflFactor. Two runs whose round-off deviations are independent with standard
/// deviation s differ by s sqrt(2) in the mean square, so s = |f' - f| / sqrt(2) and the band at
/// two standard deviations (the coverage of the GCI's Fs = 1.25, Celik et al. 2008) is
/// sqrt(2) |f' - f|. The two bands are independent and add in quadrature (ASME V&V 20-2009,
/// Sec. 1-5: u_num combined from its independent parts by the root sum of squares).
#include <cmath>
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

/// A verified figure at the finest spacing: its grid band, its run-to-run band, combined.
struct VerifiedBand {
  GridUncertainty grid;    ///< the grid convergence band from the three finest spacings
  double scatter = NAN;    ///< the run-to-run band sqrt(2) |f' - f| (NaN: not measured)
  double value = 0;        ///< the finest spacing's value (the grid band's f3)
  double uncertainty = 0;  ///< sqrt(grid^2 + scatter^2); the grid band alone when unmeasured
};

/// The band of a figure from its grid band and, when finite, the scatter run's value.
VerifiedBand verified_band(const GridUncertainty& grid, double scatter_value);

/// One design run at every verify spacing, and once more for the scatter.
struct DesignVerification {
  nlohmann::json params;       ///< the design
  std::vector<int> trials;     ///< its verify trials, coarsest spacing first
  std::vector<double> dp;      ///< the spacings they ran at (m)
  std::vector<double> values;  ///< the objective at each spacing (NaN where none)
  int scatter_trial = -1;      ///< the trial at the finest spacing, time step perturbed (or -1)
  double scatter_value = NAN;  ///< the objective there
  bool ok = false;             ///< every run gave a complete result with the objective
  std::string reason;          ///< why not, when not ok
  VerifiedBand objective;      ///< the objective at the finest spacing, with its band
  std::map<std::string, VerifiedBand> metrics;  ///< the objective's and constraints' metrics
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

/// The verification of `designs` (each a list of evaluation indices, one per verify run by
/// level: the spacings coarsest first, then the scatter run) from the report's evaluations.
/// The grid band uses the three finest spacings.
AnswerVerification verify_answer(const OptimizeSpec& spec, const std::vector<Evaluation>& all,
                                 const std::vector<std::vector<int>>& designs);

/// As stored in the study's result and shown by the CLI, the API's `best` and the web page,
/// with the study's verify spacings.
nlohmann::json verification_json(const AnswerVerification& v, const OptimizeSpec& spec);

/// "12.3 +- 0.4" with the significant digits the uncertainty allows.
std::string value_with_uncertainty(double value, double uncertainty);

}  // namespace shelter
