#include "execution/trial_run.h"

#include "execution/guarded_run.h"
#include "io/run_output.h"
#include "run/simulation.h"
#include "scene/scene_json.h"
#include "study/scene_resolution.h"

namespace shelter {

TrialOutcome outcome_from_result(const RunResult& r, const Scene& scene) {
  TrialOutcome o;
  o.wall_s = r.wall_s;
  // A run out of its wall budget has no result: the trial failed, with the timeout its reason.
  o.status = r.status == RunStatus::Ok          ? TrialState::Complete
             : r.status == RunStatus::Unstable  ? TrialState::Unstable
             : r.status == RunStatus::Cancelled ? TrialState::Cancelled
                                                : TrialState::Failed;
  o.reason = r.status == RunStatus::Timeout ? "timeout: " + r.reason : r.reason;
  o.metrics = r.metrics;
  o.series_names = r.series_names;
  o.series = r.series;
  o.summary_json = summary_json(r, scene).dump();
  return o;
}

TrialOutcome simulate_trial(const ClaimedTrial& trial, const Scene& scene,
                            const TrialRunLimits& limits, bool& cancelled) {
  if (trial.prune || limits.deadline) {
    const GuardedRun run =
        run_guarded(scene, limits.threads, limits.cancel, limits.deadline, trial.prune);
    cancelled = run.cancelled;
    TrialOutcome o = outcome_from_result(run.result, scene);
    if (run.pruned) {  // the partial series stays
      o.status = TrialState::Pruned;
      o.metrics = {{pruned_bound_metric(trial.prune->metric), run.bound}};
    }
    return o;
  }
  RunOptions opt;
  opt.threads = limits.threads;
  opt.cancel = limits.cancel;
  const RunResult r = run_scene(scene, opt);
  cancelled = r.status == RunStatus::Cancelled;
  return outcome_from_result(r, scene);
}

TrialOutcome simulate_trial(const ClaimedTrial& trial, const TrialRunLimits& limits,
                            bool& cancelled) {
  TrialOutcome o;
  cancelled = false;
  try {
    return simulate_trial(trial, stored_scene(trial.scene), limits, cancelled);
  } catch (const InputError& e) {
    o.status = TrialState::Failed;
    o.reason = "invalid scene: " + std::string(e.what());
  } catch (const std::exception& e) {
    o.status = TrialState::Failed;
    o.reason = e.what();
  }
  return o;
}

}  // namespace shelter
