#include "simulation_evaluator.h"

#include "core/hull_geometry.h"
#include "guarded_run.h"
#include "lease_owner.h"
#include "sweep_runner.h"

namespace shelter {

using nlohmann::json;

namespace {

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

bool final_status(const std::string& s) {
  return s == "complete" || s == "unstable" || s == "failed" || s == "pruned";
}

void apply_fidelity(json& doc, const Fidelity& f) {
  if (f.dp) apply_overrides(doc, {{"/resolution/dp", *f.dp}});
  if (f.dp_body) apply_overrides(doc, {{"/resolution/dp_body", *f.dp_body}});
}

}  // namespace

SimulationEvaluator::SimulationEvaluator(StudyStore& store, SimulationEvaluatorConfig config)
    : store_(store), optimize_(store), config_(std::move(config)), owner_(this_lease_owner()) {}

json SimulationEvaluator::scene_document(const json& params, const std::string& phase) const {
  json doc = config_.base_scene;
  std::vector<Override> overrides;
  for (const auto& [ptr, v] : params.items()) overrides.push_back({ptr, v});
  apply_overrides(doc, overrides);
  apply_fidelity(doc, phase == "refine" ? config_.refine : config_.search);
  return doc;
}

std::map<std::string, double> SimulationEvaluator::design_metrics(const json& params) {
  const Scene scene = parse_scene(scene_document(params, "search"), config_.limits);
  if (!scene.shelter) return {};
  return {{"capacity_m3", HullGeometry(scene.shelter->hull).volume()}};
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
    const json doc = scene_document(req.params, req.phase);
    t.scene = doc;
    scene = parse_scene(doc, config_.limits);
    t.scene = scene_to_json(*scene);
    t.scene_hash = scene->hash;
    t.fidelity_dp = scene->resolution.dp;
  } catch (const InputError& err) {
    invalid = std::string("invalid design: ") + err.what();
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
  if (const auto old = optimize_.trial(config_.study_id, e.trial)) {
    if (old->scene_hash == t.scene_hash && final_status(old->status)) {
      ++replayed_;
      trial_ids_[e.trial] = old->id;
      return from_stored(*old, false);
    }
    optimize_.remove_trial(old->id);  // unfinished (interrupted), or a different design
  }
  const std::int64_t id = optimize_.start_trial(config_.study_id, t, owner_, unix_now());
  trial_ids_[e.trial] = id;
  TrialOutcome outcome;
  if (!invalid.empty() || !req.skip_reason.empty()) {
    outcome.status = invalid.empty() ? "pruned" : "failed";
    outcome.reason = invalid.empty() ? req.skip_reason : invalid;
    outcome.metrics = req.design_metrics;
    store_.finish(id, owner_, outcome, unix_now());
    return from_stored(*optimize_.trial(config_.study_id, e.trial), false);
  }
  if (const auto src = optimize_.reusable(t.scene_hash, id, req.prune_above)) {
    optimize_.copy_result(id, src->id, unix_now());
    return from_stored(*optimize_.trial(config_.study_id, e.trial), true);
  }
  std::optional<PruneRule> rule;
  if (!config_.prune_metric.empty() && req.prune_above)
    rule = PruneRule{config_.prune_metric, *req.prune_above};
  const GuardedRun run =
      run_guarded(*scene, config_.threads, config_.cancel, config_.deadline, rule);
  if (run.cancelled) {
    store_.release(id, owner_, "cancelled", "optimisation stopped during the run");
    e.status = "cancelled";
    return e;
  }
  outcome = outcome_from_result(run.result, *scene);
  if (run.pruned) {
    outcome.status = "pruned";
    outcome.metrics = req.design_metrics;
    outcome.metrics[prune_key] = run.bound;
  }
  store_.finish(id, owner_, outcome, unix_now());
  e.simulated = true;
  return from_stored(*optimize_.trial(config_.study_id, e.trial), false);
}

void SimulationEvaluator::judged(const Evaluation& e) {
  const auto it = trial_ids_.find(e.trial);
  if (it != trial_ids_.end()) optimize_.judge(it->second, e.objective, e.feasible);
}

}  // namespace shelter
