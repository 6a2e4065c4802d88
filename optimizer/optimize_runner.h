#pragma once
/// Runs a resolved optimisation study against the store and the solver: opens (or resumes) the
/// study, evaluates by simulation, stores the outcome in words and the report as JSON. The
/// entry point for the CLI and, later, the HTTP server.
#include <atomic>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>

#include "optimize_loop.h"
#include "optimize_study.h"
#include "study_store.h"

namespace shelter {

/// How an optimisation study is run.
struct OptimizeRunOptions {
  int threads = 0;                            ///< OpenMP threads per simulation (0 = all)
  const std::atomic<bool>* cancel = nullptr;  ///< set to stop (the study ends cancelled)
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
  OptimizeReport report;      ///< the loop's report
};

/// Runs the study to its end, its budget or cancellation; throws StoreError.
OptimizeRun run_optimize_study(StudyStore& store, const ResolvedOptimizeStudy& study,
                               const OptimizeRunOptions& options);

/// The answer, the best search design, the refined designs and the runs, as stored in
/// studies.result_json.
nlohmann::json optimize_report_json(const OptimizeReport& report);

}  // namespace shelter
