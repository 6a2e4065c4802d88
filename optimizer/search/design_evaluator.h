#pragma once
/// What the optimisation loop asks of whoever evaluates a design: the solver with the store
/// (SimulationEvaluator), or an analytic test double standing in for it.
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study/states.h"

namespace shelter {

/// One design to evaluate.
struct EvaluationRequest {
  int trial = 0;                      ///< trial number in the study, given by the loop's rounds
  nlohmann::json params;              ///< {pointer: value}, continuous and discrete
  std::string phase = "search";       ///< "search", "refine" or "verify" (its fidelity)
  int level = 0;                      ///< the verify run: a spacing coarsest first, then scatter
  int run = 0;                        ///< discrete combination (NLopt run) it belongs to
  std::optional<double> prune_above;  ///< stop once the objective metric's running max is above
  std::string skip_reason;            ///< not empty: record the design without simulating it
  std::map<std::string, double> design_metrics;  ///< metrics known without simulation
};

/// What an evaluation gave, and what the loop made of it.
struct Evaluation {
  int trial = -1;                         ///< trial number in the study (-1: none stored)
  nlohmann::json params;                  ///< the design
  std::string phase;                      ///< "search", "refine" or "verify"
  int level = 0;  ///< the verify run: a spacing coarsest first, then scatter
  int run = 0;                            ///< discrete combination
  double fidelity_dp = 0;                 ///< particle spacing it ran at (m)
  TrialState status = TrialState::Failed;  ///< complete, unstable, failed, pruned or cancelled
  std::string reason;                     ///< why, when not complete
  std::map<std::string, double> metrics;  ///< named metrics
  bool simulated = false;                 ///< a simulation was run for it now
  bool cached = false;                    ///< its result came from a stored trial of its scene
  double wall_s = 0;                      ///< simulation wall time (s)
  double pruned_bound = NAN;              ///< pruned: the running max reached before the stop
  double objective = NAN;                 ///< value given to NLopt (penalised when not valid)
  std::vector<double> constraints;        ///< normalised constraint values, <= 0 when met
  bool feasible = false;                  ///< complete, every metric there, every constraint met
};

/// Evaluates designs; implementations store what they do.
class DesignEvaluator {
 public:
  virtual ~DesignEvaluator() = default;
  /// Metrics known without simulation (capacity_m3); throws InputError for a design that is
  /// not a valid scene.
  virtual std::map<std::string, double> design_metrics(const nlohmann::json& params) = 0;
  /// Evaluates a design (simulation, stored result, or a record without simulation).
  virtual Evaluation evaluate(const EvaluationRequest& request) = 0;
  /// Stores what the loop made of an evaluation (objective, feasibility).
  virtual void judged(const Evaluation& evaluation) = 0;
};

}  // namespace shelter
