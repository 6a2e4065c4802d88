#pragma once
/// The paper report: the seed's five statements (Ardianti et al. 2017: abstract,
/// §5, Figs. 11-15, 22-24) checked against the seed cases stored in a study store, each with
/// our numbers, their resolution and a verdict (paper_checks.h gives the rules).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "reports/paper_checks.h"
#include "reports/paper_trials.h"

namespace shelter {

/// What the report compares.
struct PaperReportOptions {
  double dp = 0.02;                             ///< the statements' resolution (the seed's L/25)
  double fine_dp = 0.015;                       ///< the finer resolution of the convergence checks
  std::vector<double> columns = {0.2, 0.1333};  ///< water column heights (two bore heights)
};

/// One seed statement and its checks.
struct PaperStatement {
  int id = 0;                               ///< 1-5, as numbered in docs/paper-reproduction.md
  std::string claim;                        ///< the seed's claim in short
  std::string source;                       ///< where the seed makes it
  std::vector<Check> checks;                ///< at the report's dp, then any at the fine dp
  Verdict verdict = Verdict::Inconclusive;  ///< from the checks at the report's dp
  std::optional<Verdict> fine_verdict;      ///< from the checks at the fine dp, when any
};

/// One metric of a fixed seed shape at every resolution stored.
struct ResolutionRow {
  std::string shape;                             ///< seed shape
  double column = 0;                             ///< water column height (m)
  std::string metric;                            ///< metric name
  std::vector<std::pair<double, double>> by_dp;  ///< (dp, value), coarsest first
  std::optional<double> change_pct;              ///< finest against the report's dp, when both
};

/// The whole report.
struct PaperReport {
  PaperReportOptions options;              ///< what was compared
  int trials = 0;                          ///< seed-case trials found in the store
  std::vector<PaperStatement> statements;  ///< the five statements
  std::vector<ResolutionRow> resolution;   ///< convergence of the fixed cases
};

/// Largest change (%) between resolutions that the resolution table calls steady.
constexpr double kSteadyChangePct = 10.0;

/// Checks the five statements against the stored trials.
PaperReport build_paper_report(const PaperTrials& trials, const PaperReportOptions& options);

/// The report as JSON (the `--json` output).
nlohmann::json paper_report_json(const PaperReport& report);

}  // namespace shelter
