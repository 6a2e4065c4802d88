#pragma once
/// The real evaluator of an optimisation study: each design becomes a scene at the phase's
/// fidelity (design_scene, the one resolution path) and a leased trial in the store, written
/// through the process's one writer; a scene already computed is reused (scene hash); a study
/// run again replays its stored trials by number; the rest is simulated, with pruning, on this
/// process's threads or on remote runners. Thread-safe: the loop's rounds evaluate side by side.
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <string>

#include "execution/remote_runners.h"
#include "scene/scene_json.h"
#include "search/design_evaluator.h"
#include "store/search_trials.h"
#include "store/store_writer.h"
#include "study/optimize_resolution.h"

namespace shelter {

/// What the evaluator needs besides the store.
struct SimulationEvaluatorConfig {
  std::int64_t study_id = 0;                     ///< the study the trials belong to
  const ResolvedOptimizeStudy* study = nullptr;  ///< its base scene and fidelities
  std::string owner;                             ///< who holds the trials' leases
  double lease_s = 30;                           ///< lease of a running trial (s)
  std::string prune_metric;                      ///< metric watched for pruning ("" = none)
  int threads = 1;                               ///< OpenMP threads of each run
  const std::atomic<bool>* cancel = nullptr;     ///< stops a running trial (stored cancelled)
  std::optional<std::chrono::steady_clock::time_point> deadline;  ///< same, at this time
  SceneLimits limits;  ///< limits the scenes are validated with
  /// Optional: simulate on these runners (MPI ranks, HTTP workers) instead of this process's
  /// threads; this process still opens, leases and writes every trial.
  RemoteRunners* remote = nullptr;
};

/// Thrown when a trial's result comes back after its lease ran out (the trial was requeued):
/// the result is not stored over the new owner's, and the study cannot go on from it.
class LeaseLostError : public StoreError {
 public:
  /// Builds the error from a message.
  explicit LeaseLostError(const std::string& message) : StoreError(message) {}
};

/// Thrown when a trial needs a remote runner and none is left (every MPI rank was lost): the
/// trial goes back to the queue and running the study again resumes it.
class RunnersGoneError : public StoreError {
 public:
  /// Builds the error from a message.
  explicit RunnersGoneError(const std::string& message) : StoreError(message) {}
};

/// Thrown when a trial of the study is held under a live lease by another owner: another
/// process runs the study now. The study's status is left as that process keeps it.
class StudyHeldError : public StoreError {
 public:
  /// Builds the error from a message.
  explicit StudyHeldError(const std::string& message) : StoreError(message) {}
};

/// Evaluates designs by simulation, one trial each.
class SimulationEvaluator : public DesignEvaluator {
 public:
  /// Writes through `writer`.
  SimulationEvaluator(StoreWriter& writer, SimulationEvaluatorConfig config);
  /// capacity_m3 of the design's hull, from the parsed scene (no simulation).
  std::map<std::string, double> design_metrics(const nlohmann::json& params) override;
  /// The next trial: replayed, skipped, copied from a stored scene, or simulated.
  Evaluation evaluate(const EvaluationRequest& request) override;
  /// Stores the trial's objective and feasibility.
  void judged(const Evaluation& evaluation) override;

  /// Trials replayed from an earlier run of the same study.
  int replayed() const { return replayed_.load(); }
  /// Trials whose remote runner was lost, run again on another.
  int runner_lost() const { return runner_lost_.load(); }

 private:
  template <class F>
  auto store(F&& f) {
    return writer_.with([&](StudyStore& s) {
      SearchTrials o(s);
      return f(s, o);
    });
  }
  std::int64_t open_trial(const NewTrial& t, const std::optional<StoredTrial>& old);
  void finish(std::int64_t id, const TrialOutcome& outcome, int number);
  /// Simulates the trial: its outcome, or nullopt when cancelled (or past the deadline).
  std::optional<TrialOutcome> simulate(const ClaimedTrial& trial, const Scene& scene);
  std::optional<TrialOutcome> simulate_remote(const ClaimedTrial& trial);
  void remember(int number, std::int64_t id);

  StoreWriter& writer_;
  SimulationEvaluatorConfig config_;
  std::atomic<int> replayed_{0};
  std::atomic<int> runner_lost_{0};
  std::mutex ids_mutex_;
  std::map<int, std::int64_t> trial_ids_;  // trial number -> row id, for judged()
};

}  // namespace shelter
