#pragma once
/// One claimed trial simulated on this process's threads, and what its run leaves in the
/// store: the one place where a run's result becomes a trial's outcome, for the sweep's
/// threads, the search's evaluator, MPI ranks and HTTP workers alike.
#include <atomic>
#include <chrono>
#include <optional>

#include "run/run_result.h"
#include "scene/scene.h"
#include "store/study_store.h"

namespace shelter {

/// The outcome a run result leaves in the store (cancelled when it was stopped).
TrialOutcome outcome_from_result(const RunResult& r, const Scene& scene);

/// What may stop a trial's run before its end, and the threads it runs on.
struct TrialRunLimits {
  int threads = 1;                            ///< OpenMP threads of the run
  const std::atomic<bool>* cancel = nullptr;  ///< set to stop the run (it ends cancelled)
  /// A wall-clock time past which the run is stopped as if cancelled.
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

/// Simulates `scene`, the validated scene of `trial`, and returns what it leaves in the store
/// (status, reason, metrics, series, summary); `cancelled` tells whether the limits stopped it.
/// With the trial's prune rule, a run stopped by it comes back pruned with its bound
/// (pruned_bound_metric) and its partial series.
TrialOutcome simulate_trial(const ClaimedTrial& trial, const Scene& scene,
                            const TrialRunLimits& limits, bool& cancelled);

/// The same for a trial received as it is stored or sent (its scene as JSON): a scene that does
/// not read back, or a run that throws, is a failed outcome with the reason, never an error.
TrialOutcome simulate_trial(const ClaimedTrial& trial, const TrialRunLimits& limits,
                            bool& cancelled);

}  // namespace shelter
