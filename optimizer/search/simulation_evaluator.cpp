#include "search/simulation_evaluator.h"

#include <condition_variable>
#include <thread>

#include "execution/trial_run.h"
#include "execution/trial_wire.h"
#include "scene/hull_geometry.h"
#include "store/lease_keeper.h"

namespace shelter {

using nlohmann::json;

namespace {

/// A flag for a remote run, which sees only a flag: set once `cancel` is set or `deadline`
/// passes, looked at every 50 ms on its own thread.
class StopFlag {
 public:
  StopFlag(const std::atomic<bool>* cancel,
           std::optional<std::chrono::steady_clock::time_point> deadline)
      : watch_([this, cancel, deadline] {
          std::unique_lock lock(mutex_);
          while (!done_) {
            if ((cancel && cancel->load()) ||
                (deadline && std::chrono::steady_clock::now() >= *deadline))
              flag_ = true;
            wake_.wait_for(lock, std::chrono::milliseconds(50));
          }
        }) {}
  StopFlag(const StopFlag&) = delete;
  StopFlag& operator=(const StopFlag&) = delete;
  ~StopFlag() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    watch_.join();
  }
  const std::atomic<bool>* flag() const { return &flag_; }

 private:
  std::atomic<bool> flag_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread watch_;  // last: started once the rest is built
};

}  // namespace

SimulationEvaluator::SimulationEvaluator(StoreWriter& writer, SimulationEvaluatorConfig config)
    : writer_(writer), config_(std::move(config)) {}

std::map<std::string, double> SimulationEvaluator::design_metrics(const json& params) {
  const Scene scene = design_scene(*config_.study, params, "search", config_.limits).scene;
  if (!scene.shelter) return {};
  return {{"capacity_m3", HullGeometry(scene.shelter->hull).volume()}};
}

std::int64_t SimulationEvaluator::open_trial(const NewTrial& t,
                                             const std::optional<StoredTrial>& old) {
  const double now = lease_clock_now();
  return store([&](StudyStore&, SearchTrials& o) -> std::int64_t {
    if (old && old->scene_hash == t.scene_hash) {  // the same design, requeued: claim it again
      if (o.restart_trial(old->id, config_.owner, now, config_.lease_s)) return old->id;
      throw StudyHeldError("trial " + std::to_string(t.number) + " of study " +
                           std::to_string(config_.study_id) + " is held by " + old->owner +
                           " under a live lease: is the study running in another process?");
    }
    if (old) o.remove_trial(old->id);  // an unfinished trial of another design
    return o.start_trial(config_.study_id, t, config_.owner, now, config_.lease_s);
  });
}

void SimulationEvaluator::finish(std::int64_t id, const TrialOutcome& outcome, int number) {
  const bool stored = store([&](StudyStore& s, SearchTrials&) {
    return s.finish(id, config_.owner, outcome, lease_clock_now());
  });
  if (!stored)
    throw LeaseLostError("trial " + std::to_string(number) + " of study " +
                         std::to_string(config_.study_id) +
                         ": its lease ran out before the result came back; the result was not "
                         "stored (trials.lease_lost counts it)");
}

void SimulationEvaluator::remember(int number, std::int64_t id) {
  std::lock_guard lock(ids_mutex_);
  trial_ids_[number] = id;
}

std::optional<TrialOutcome> SimulationEvaluator::simulate(const ClaimedTrial& trial,
                                                          const Scene& scene) {
  if (config_.remote) return simulate_remote(trial);
  bool cancelled = false;
  TrialOutcome outcome =
      simulate_trial(trial, scene, {config_.threads, config_.cancel, config_.deadline}, cancelled);
  if (cancelled) return std::nullopt;
  return outcome;
}

std::optional<TrialOutcome> SimulationEvaluator::simulate_remote(const ClaimedTrial& trial) {
  StopFlag stop(config_.cancel, config_.deadline);
  for (;;) {
    const int runner = config_.remote->reserve([&] { return stop.flag()->load(); });
    if (runner < 0) {
      if (stop.flag()->load()) return std::nullopt;
      throw RunnersGoneError("trial " + std::to_string(trial.number) + " of study " +
                             std::to_string(config_.study_id) +
                             ": no remote runner is left to run it; run the study again to "
                             "resume (its finished trials are replayed)");
    }
    TrialOutcome outcome;
    std::string why;
    switch (config_.remote->run(runner, trial, stop.flag(), outcome, why)) {
      case RemoteEnd::Done:
        return accepted_remote_outcome(trial, std::move(outcome));
      case RemoteEnd::Cancelled:
        return std::nullopt;
      case RemoteEnd::Lost:
        break;
    }
    // The runner died with it: the trial counts a new attempt (as a sweep's does) and runs on
    // the next free runner, still under this process's lease.
    ++runner_lost_;
    const bool again = store([&](StudyStore& s, SearchTrials& o) {
      s.release(trial.id, config_.owner, TrialState::Queued, "runner lost: " + why);
      return o.restart_trial(trial.id, config_.owner, lease_clock_now(), config_.lease_s);
    });
    if (!again)
      throw LeaseLostError("trial " + std::to_string(trial.number) +
                           ": lease lost while its runner was replaced");
  }
}

Evaluation SimulationEvaluator::evaluate(const EvaluationRequest& req) {
  Evaluation e;
  e.trial = req.trial;
  e.params = req.params;
  e.phase = req.phase;
  e.level = req.level;
  e.run = req.run;
  NewTrial t{e.trial, req.params, json(), "", 0, req.phase, req.run};
  std::optional<Scene> scene;
  std::string invalid;
  try {
    ResolvedScene r = design_scene(*config_.study, req.params, req.phase, config_.limits, req.level);
    t.scene = std::move(r.resolved);
    t.scene_hash = r.scene.hash;
    t.fidelity_dp = r.scene.resolution.dp;
    scene = std::move(r.scene);
  } catch (const InputError& err) {
    invalid = std::string("invalid design: ") + err.what();
    t.scene = req.params;
    t.scene_hash = sha256_hex(t.scene.dump());
  }
  e.fidelity_dp = t.fidelity_dp;
  const std::string prune_key = pruned_bound_metric(config_.prune_metric);
  auto from_stored = [&](const StoredTrial& s, bool cached) {
    e.status = s.status;
    e.reason = s.reason;
    e.metrics = s.metrics;
    e.cached = cached || s.cache_hit;
    e.wall_s = s.wall_s;
    if (s.status == TrialState::Pruned && s.metrics.count(prune_key))
      e.pruned_bound = s.metrics.at(prune_key);
    return e;
  };
  auto stored = [&] {
    return *store(
        [&](StudyStore&, SearchTrials& o) { return o.trial(config_.study_id, e.trial); });
  };
  const auto old =
      store([&](StudyStore&, SearchTrials& o) { return o.trial(config_.study_id, e.trial); });
  if (old && old->scene_hash == t.scene_hash && is_final(old->status)) {
    ++replayed_;
    remember(e.trial, old->id);
    return from_stored(*old, false);
  }
  const std::int64_t id = open_trial(t, old);
  remember(e.trial, id);
  TrialOutcome outcome;
  if (!invalid.empty() || !req.skip_reason.empty()) {
    outcome.status = invalid.empty() ? TrialState::Pruned : TrialState::Failed;
    outcome.reason = invalid.empty() ? req.skip_reason : invalid;
    outcome.metrics = req.design_metrics;
    finish(id, outcome, e.trial);
    return from_stored(stored(), false);
  }
  const auto src = store(
      [&](StudyStore&, SearchTrials& o) { return o.reusable(t.scene_hash, id, req.prune_above); });
  if (src) {
    if (!store([&](StudyStore&, SearchTrials& o) {
          return o.copy_result(id, src->id, config_.owner, lease_clock_now());
        }))
      throw LeaseLostError("trial " + std::to_string(e.trial) + ": lease lost before its copy");
    return from_stored(stored(), true);
  }
  ClaimedTrial claimed{id, e.trial, req.params, t.scene, t.scene_hash, false, std::nullopt};
  if (!config_.prune_metric.empty() && req.prune_above)
    claimed.prune = PruneRule{config_.prune_metric, *req.prune_above};
  std::optional<TrialOutcome> ran = simulate(claimed, *scene);
  if (!ran) {
    store([&](StudyStore& s, SearchTrials&) {
      s.release(id, config_.owner, TrialState::Cancelled, "optimisation stopped during the run");
      return 0;
    });
    e.status = TrialState::Cancelled;
    return e;
  }
  outcome = std::move(*ran);
  if (outcome.status == TrialState::Pruned) {  // the design's own metrics with the bound it reached
    const double bound = outcome.metrics.at(prune_key);
    outcome.metrics = req.design_metrics;
    outcome.metrics[prune_key] = bound;
  }
  finish(id, outcome, e.trial);
  e.simulated = true;
  return from_stored(stored(), false);
}

void SimulationEvaluator::judged(const Evaluation& e) {
  std::int64_t id = 0;
  {
    std::lock_guard lock(ids_mutex_);
    const auto it = trial_ids_.find(e.trial);
    if (it == trial_ids_.end()) return;
    id = it->second;
  }
  store([&](StudyStore&, SearchTrials& o) {
    o.judge(id, e.objective, e.feasible);
    return 0;
  });
}

}  // namespace shelter
