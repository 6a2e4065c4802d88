#pragma once
/// The real evaluator of an optimisation study: each design becomes a scene at the phase's
/// fidelity and a trial in the store; a scene already computed is reused (scene hash); a
/// study run again replays its stored trials in order; the rest is simulated, with pruning.
#include <atomic>
#include <chrono>
#include <optional>
#include <string>

#include "design_evaluator.h"
#include "optimize_spec.h"
#include "optimize_store.h"
#include "scene/scene_json.h"

namespace shelter {

/// What the evaluator needs besides the store.
struct SimulationEvaluatorConfig {
  std::int64_t study_id = 0;                  ///< the study the trials belong to
  nlohmann::json base_scene;                  ///< base scene document, overrides applied
  Fidelity search;                            ///< resolution of the search phase
  Fidelity refine;                            ///< resolution of the refine phase
  std::string prune_metric;                   ///< metric watched for pruning ("" = none)
  int threads = 1;                            ///< OpenMP threads of each run
  const std::atomic<bool>* cancel = nullptr;  ///< stops a running trial (stored cancelled)
  std::optional<std::chrono::steady_clock::time_point> deadline;  ///< same, at this time
  SceneLimits limits;  ///< limits the scenes are validated with
};

/// Evaluates designs by simulation, one trial each.
class SimulationEvaluator : public DesignEvaluator {
 public:
  /// Writes through `store`.
  SimulationEvaluator(StudyStore& store, SimulationEvaluatorConfig config);
  /// capacity_m3 of the design's hull, from the parsed scene (no simulation).
  std::map<std::string, double> design_metrics(const nlohmann::json& params) override;
  /// The next trial: replayed, skipped, copied from a stored scene, or simulated.
  Evaluation evaluate(const EvaluationRequest& request) override;
  /// Stores the trial's objective and feasibility.
  void judged(const Evaluation& evaluation) override;

  /// Trials replayed from an earlier run of the same study.
  int replayed() const { return replayed_; }
  /// The scene document of a design at a phase's fidelity.
  nlohmann::json scene_document(const nlohmann::json& params, const std::string& phase) const;

 private:
  StudyStore& store_;
  OptimizeStore optimize_;
  SimulationEvaluatorConfig config_;
  std::string owner_;
  int next_number_ = 0;
  int replayed_ = 0;
  std::map<int, std::int64_t> trial_ids_;  // trial number -> row id, for judged()
};

}  // namespace shelter
