#include "execution/guarded_run.h"

#include <cmath>
#include <cstdio>

#include "execution/running_max.h"
#include "run/simulation.h"

namespace shelter {

GuardedRun run_guarded(const Scene& scene, int threads, const std::atomic<bool>* cancel,
                       std::optional<std::chrono::steady_clock::time_point> deadline,
                       const std::optional<PruneRule>& prune) {
  using Clock = std::chrono::steady_clock;
  RunOptions options;
  options.threads = threads;
  options.cancel = cancel;
  const auto t0 = Clock::now();
  GuardedRun out;
  Simulation sim(scene, options);
  std::optional<RunningMax> watch;
  if (prune) watch.emplace(prune->metric, sim.state().series_names);
  std::size_t rows_seen = sim.state().series.size();
  while (!sim.done()) {
    sim.step();
    if ((cancel && cancel->load()) || (deadline && Clock::now() >= *deadline)) {
      out.cancelled = true;
      out.result = sim.finish(RunStatus::Cancelled, "cancelled");
      return out;
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    if (wall > scene.time.max_wall_s) {
      out.result = sim.finish(RunStatus::Timeout,
                              "wall-time budget of " + std::to_string(scene.time.max_wall_s) +
                                  " s spent at t = " + std::to_string(sim.state().t) + " s");
      return out;
    }
    if (!watch || sim.state().series.size() == rows_seen) continue;
    rows_seen = sim.state().series.size();
    const double bound = watch->update(sim.state().series);
    if (bound > prune->above) {
      char reason[200];
      std::snprintf(reason, sizeof(reason), "pruned at t = %.4g s: %s already %.6g > %.6g",
                    sim.state().t, prune->metric.c_str(), bound, prune->above);
      out.pruned = true;
      out.bound = bound;
      out.result = sim.finish(RunStatus::Cancelled, reason);
      return out;
    }
  }
  out.result = sim.finish();
  return out;
}

}  // namespace shelter
