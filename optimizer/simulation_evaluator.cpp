#include "simulation_evaluator.h"

#include "core/hull_geometry.h"
#include "guarded_run.h"
#include "lease_keeper.h"
#include "sweep_runner.h"

namespace shelter {

using nlohmann::json;

namespace {

bool final_status(const std::string& s) {
  return s == "complete" || s == "unstable" || s == "failed" || s == "pruned";
}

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
  return store([&](StudyStore&, OptimizeStore& o) -> std::int64_t {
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
  const bool stored = store([&](StudyStore& s, OptimizeStore&) {
    return s.finish(id, config_.owner, outcome, lease_clock_now());
  });
  if (!stored)
    throw LeaseLostError("trial " + std::to_string(number) + " of study " +
                         std::to_string(config_.study_id) +
                         ": its lease ran out before the result came back; the result was not "
                         "stored (trials.lease_lost counts it)");
}

Evaluation SimulationEvaluator::evaluate(const EvaluationRequest& req) {
  Evaluation e;
  e.trial = next_number_++;
  e.params = req.params;
  e.phase = req.phase;
  e.run = req.run;
  NewTrial t{e.trial, req.params, json(), "", 0, req.phase, req.run};
  std::optional<Scene> scene;
  std::string invalid;
  try {
    ResolvedScene r = design_scene(*config_.study, req.params, req.phase, config_.limits);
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
  const std::string prune_key = config_.prune_metric + "_so_far";
  auto from_stored = [&](const StoredTrial& s, bool cached) {
    e.status = s.status;
    e.reason = s.reason;
    e.metrics = s.metrics;
    e.cached = cached || s.cache_hit;
    e.wall_s = s.wall_s;
    if (s.status == "pruned" && s.metrics.count(prune_key))
      e.pruned_bound = s.metrics.at(prune_key);
    return e;
  };
  auto stored = [&] {
    return *store(
        [&](StudyStore&, OptimizeStore& o) { return o.trial(config_.study_id, e.trial); });
  };
  const auto old =
      store([&](StudyStore&, OptimizeStore& o) { return o.trial(config_.study_id, e.trial); });
  if (old && old->scene_hash == t.scene_hash && final_status(old->status)) {
    ++replayed_;
    trial_ids_[e.trial] = old->id;
    return from_stored(*old, false);
  }
  const std::int64_t id = open_trial(t, old);
  trial_ids_[e.trial] = id;
  TrialOutcome outcome;
  if (!invalid.empty() || !req.skip_reason.empty()) {
    outcome.status = invalid.empty() ? "pruned" : "failed";
    outcome.reason = invalid.empty() ? req.skip_reason : invalid;
    outcome.metrics = req.design_metrics;
    finish(id, outcome, e.trial);
    return from_stored(stored(), false);
  }
  const auto src = store(
      [&](StudyStore&, OptimizeStore& o) { return o.reusable(t.scene_hash, id, req.prune_above); });
  if (src) {
    if (!store([&](StudyStore&, OptimizeStore& o) {
          return o.copy_result(id, src->id, config_.owner, lease_clock_now());
        }))
      throw LeaseLostError("trial " + std::to_string(e.trial) + ": lease lost before its copy");
    return from_stored(stored(), true);
  }
  std::optional<PruneRule> rule;
  if (!config_.prune_metric.empty() && req.prune_above)
    rule = PruneRule{config_.prune_metric, *req.prune_above};
  const GuardedRun run =
      run_guarded(*scene, config_.threads, config_.cancel, config_.deadline, rule);
  if (run.cancelled) {
    store([&](StudyStore& s, OptimizeStore&) {
      s.release(id, config_.owner, "cancelled", "optimisation stopped during the run");
      return 0;
    });
    e.status = "cancelled";
    return e;
  }
  outcome = outcome_from_result(run.result, *scene);
  if (run.pruned) {
    outcome.status = "pruned";
    outcome.metrics = req.design_metrics;
    outcome.metrics[prune_key] = run.bound;
  }
  finish(id, outcome, e.trial);
  e.simulated = true;
  return from_stored(stored(), false);
}

void SimulationEvaluator::judged(const Evaluation& e) {
  const auto it = trial_ids_.find(e.trial);
  if (it == trial_ids_.end()) return;
  store([&](StudyStore&, OptimizeStore& o) {
    o.judge(it->second, e.objective, e.feasible);
    return 0;
  });
}

}  // namespace shelter
