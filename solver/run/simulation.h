#pragma once
/// Runs one scene: builds particles and the pipeline, steps, samples the series, and returns
/// a RunResult. Never throws for numerical trouble: an unstable run ends with status
/// `unstable` and its reason.
#include <chrono>
#include <memory>

#include "core/sim_state.h"
#include "run/pipeline.h"
#include "run/run_options.h"
#include "run/run_result.h"
#include "scene/scene.h"

namespace shelter {

/// A simulation that can be advanced one step at a time (run_scene drives it to the end).
class Simulation {
 public:
  /// Builds particles and the pipeline, evaluates the forces at t = 0 and samples the series.
  Simulation(const Scene& scene, const RunOptions& options);
  /// Advances one time step (the first step also picks the initial dt).
  void step();
  /// True once the end time is reached or the run went unstable.
  bool done() const;
  /// Current state (particles, time, counters).
  const SimState& state() const { return state_; }
  /// Ends the run with the given status (Ok unless unstable) and collects the result.
  RunResult finish(RunStatus status = RunStatus::Ok, const std::string& reason = "");

 private:
  const Scene& scene_;
  const RunOptions& options_;
  RunContext context_;
  SimState state_;
  Pipeline pipeline_;
  double next_output_ = 0;
  double dt_min_ = 1e300, dt_max_ = 0;
  std::chrono::steady_clock::time_point t_start_, t_loop_;
};

/// What ended a run's step loop.
enum class LoopEnd {
  kEnd,        ///< the end time, or an instability
  kCancelled,  ///< the cancel flag or the deadline
  kTimeout,    ///< the scene's wall-time budget
  kStopHook,   ///< RunOptions::stop_after_step
};

/// Simulates a validated scene to its end time. After each step, in this order: the progress
/// callback, the cancel flag and the deadline (status cancelled, reason "cancelled"), the
/// scene's wall-time budget (status timeout) and the stop hook (status cancelled, its reason);
/// an instability in that step still makes the status unstable. `ended`, when given, says
/// which of them ended the loop.
RunResult run_scene(const Scene& scene, const RunOptions& options = {}, LoopEnd* ended = nullptr);

/// The effects a scene would build and the ones it would skip, without running it.
RunResult plan_scene(const Scene& scene, const RunOptions& options = {});

/// Threads a run uses for `requested` (0 = all cores).
int resolve_threads(int requested);

}  // namespace shelter
