#pragma once
/// One simulation stepped under watch: cancellation, a wall-clock deadline, the scene's own
/// wall budget, and pruning on the running maximum of a max-type metric.
#include <atomic>
#include <chrono>
#include <optional>
#include <string>

#include "study/prune_rule.h"
#include "run/run_result.h"
#include "scene/scene.h"

namespace shelter {

/// How a watched run ended.
struct GuardedRun {
  RunResult result;        ///< the result (partial when stopped early)
  bool pruned = false;     ///< stopped by the prune rule
  bool cancelled = false;  ///< stopped by the cancel flag or the deadline
  double bound = NAN;      ///< pruned: the running max of the metric at the stop
};

/// Runs `scene` on `threads` threads to its end unless stopped.
GuardedRun run_guarded(const Scene& scene, int threads, const std::atomic<bool>* cancel,
                       std::optional<std::chrono::steady_clock::time_point> deadline,
                       const std::optional<PruneRule>& prune);

}  // namespace shelter
