#pragma once
/// Runs a resolved optimisation study against the store and the solver: opens (or resumes) the
/// study, requeues its stale trials, keeps its leases, evaluates by simulation, stores the
/// outcome in words and the report as JSON; a run that throws ends the study `failed` with
/// the message stored. The entry point for the CLI and the HTTP server.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>

#include "execution/remote_runners.h"
#include "search/nlopt_search.h"
#include "store/store_writer.h"
#include "store/lease_terms.h"
#include "study/optimize_resolution.h"

namespace shelter {

/// How an optimisation study is run.
struct OptimizeRunOptions {
  int threads = 0;                            ///< OpenMP threads per simulation (0 = all)
  /// Evaluations run at once (the runs of the combinations and the refined designs side by
  /// side); the trials and the answer do not depend on it (evaluation_rounds.h).
  int jobs = 1;
  /// Optional: simulate on these remote runners (`jobs` is then how many may be out at once).
  RemoteRunners* remote = nullptr;
  const std::atomic<bool>* cancel = nullptr;  ///< set to stop (the study ends cancelled)
  LeaseTerms lease;                           ///< lease and heartbeat of a running trial
  /// Optional: wraps the simulation evaluator (tests put a named test double around it).
  std::function<std::unique_ptr<DesignEvaluator>(DesignEvaluator& simulation)> wrap_evaluator;
  /// Called once the study is open, before the first evaluation.
  std::function<void(std::int64_t study_id, bool created)> on_open;
  /// Called after each evaluation.
  std::function<void(const Evaluation&, const OptimizeProgress&)> on_evaluation;
};

/// What a run of a study did.
struct OptimizeRun {
  std::int64_t study_id = 0;  ///< the study's row id
  bool created = false;       ///< new (false: resumed or run again)
  int replayed = 0;           ///< trials answered from this study's earlier runs
  int runner_lost = 0;        ///< trials whose remote runner was lost, run again on another
  OptimizeReport report;      ///< the loop's report
};

/// Runs the study to its end, its budget or cancellation. What the run throws (a store error,
/// an evaluator's error) is stored first: the study ends `failed` with the message, its
/// running trials are requeued; then StudyFailedError is thrown with it. StudyHeldError (another
/// process runs the study) leaves the status to that process.
OptimizeRun run_optimize_study(StoreWriter& writer, const ResolvedOptimizeStudy& study,
                               const OptimizeRunOptions& options);

/// The answer, the best search design, the refined designs and the runs, as stored in
/// studies.result_json; each design with its constraint margins (met when >= 0).
nlohmann::json optimize_report_json(const OptimizeReport& report, const OptimizeSpec& spec);

}  // namespace shelter
