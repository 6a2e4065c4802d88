#include "execution/guarded_run.h"

#include <cmath>
#include <cstdio>

#include "execution/running_max.h"
#include "run/simulation.h"

namespace shelter {

GuardedRun run_guarded(const Scene& scene, int threads, const std::atomic<bool>* cancel,
                       std::optional<std::chrono::steady_clock::time_point> deadline,
                       const std::optional<PruneRule>& prune) {
  GuardedRun out;
  std::optional<RunningMax> watch;  // made at the first step, when the series has its columns
  RunOptions options;
  options.threads = threads;
  options.cancel = cancel;
  options.deadline = deadline;
  if (prune)
    options.stop_after_step = [&](const SimState& st) -> std::optional<std::string> {
      if (!watch) watch.emplace(prune->metric, st.series_names);
      const double bound = watch->update(st.series);
      if (!(bound > prune->above)) return std::nullopt;
      char reason[200];
      std::snprintf(reason, sizeof(reason), "pruned at t = %.4g s: %s already %.6g > %.6g", st.t,
                    prune->metric.c_str(), bound, prune->above);
      out.bound = bound;
      return std::string(reason);
    };
  LoopEnd ended = LoopEnd::kEnd;
  out.result = run_scene(scene, options, &ended);
  out.cancelled = ended == LoopEnd::kCancelled;
  out.pruned = ended == LoopEnd::kStopHook;
  return out;
}

}  // namespace shelter
