#pragma once
/// Optimisation study files: variables, objective, constraints, algorithm,
/// stopping rules, fidelity, refinement, verification and pruning, read strictly with problems by JSON path.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_json.h"
#include "study/scenario_spec.h"
#include "study/scene_resolution.h"

namespace shelter {

/// Most NLopt runs (discrete combinations x starts) a study may have.
constexpr std::size_t kMaxCombinations = 64;
/// Most evaluations one NLopt run may be given.
constexpr int kMaxEvalsLimit = 100000;

/// A continuous design variable: a scene field between bounds.
struct ContinuousVariable {
  std::string pointer;            ///< JSON pointer into the scene
  double min = 0, max = 1;        ///< bounds, min < max
  std::optional<double> initial;  ///< starting value (default: the study's initial point)
  bool log = false;               ///< searched in log space (min > 0)
};

/// A discrete design variable: one NLopt run per value.
struct DiscreteVariable {
  std::string pointer;                  ///< JSON pointer into the scene
  std::vector<nlohmann::json> choices;  ///< the values, in order
};

/// One term of the objective: weight * metric / scale.
struct ObjectiveTerm {
  std::string metric;  ///< metric name
  double weight = 1;   ///< weight of the term
  double scale = 1;    ///< normalising value of the metric (> 0)
};

/// A constraint `metric <= limit` (upper) or `metric >= limit`.
struct MetricConstraint {
  std::string metric;  ///< metric name
  bool upper = true;   ///< true: metric <= limit; false: metric >= limit
  double limit = 0;    ///< the bound
  std::string text;    ///< as written, e.g. "ax_max_g <= 0.2"
};

/// The verify stage's scatter run scales the Courant number by this. A time step changed by
/// 1e-4 of itself changes no converged figure; what it moves is the scene's run-to-run scatter,
/// a round-off difference grown by the bore's impact (1-2% of the sustained peak of a blunt bow,
/// docs/performance.md), below which no two designs can be told apart.
inline constexpr double kScatterCflFactor = 1.0001;

/// The optimisation study as written.
struct OptimizeSpec {
  std::string name;                           ///< short identifier
  std::string description;                    ///< free text
  nlohmann::json base_scene;                  ///< preset name or file (string), or inline scene
  std::vector<Override> overrides;            ///< applied to the base scene first
  std::vector<ContinuousVariable> variables;  ///< searched by NLopt, in key order
  std::vector<DiscreteVariable> choices;      ///< enumerated, in key order
  std::vector<ObjectiveTerm> objective;       ///< minimised: the sum of the terms
  std::vector<MetricConstraint> constraints;  ///< every one must hold
  std::string algorithm = "LN_COBYLA";        ///< NLopt algorithm name
  int max_evals = 30;                         ///< evaluations per NLopt run
  std::optional<double> max_wall_s;           ///< wall budget of the whole study (s)
  double xtol_rel = 1e-3;                     ///< relative tolerance on the design
  unsigned seed = 0;                          ///< NLopt's random seed
  std::string initial = "center";             ///< "center" or a scene whose values start
  int starts = 1;  ///< NLopt runs per combination: the initial point, then quasi-random ones
  std::optional<double> penalty;              ///< value given to NLopt for a failed design
  Fidelity fidelity;                          ///< resolution of the search
  int refine_best = 0;                        ///< designs re-run at the refine fidelity
  Fidelity refine;                            ///< resolution of the refinement
  int verify_designs = 0;  ///< designs run at the verify spacings: the answer, the runner-up...
  std::vector<Fidelity> verify;  ///< the verify spacings, coarsest first (three or more)
  bool verify_scatter = true;    ///< each verified design also runs once more at the finest
                                 ///< spacing with the time step perturbed (kScatterCflFactor)
  std::optional<double> prune_factor;         ///< prune when the running max > factor * best
  std::vector<Scenario> scenarios;  ///< every design is evaluated on each (empty: the base alone)
  ScenarioAggregate aggregate;      ///< how the scenarios make one evaluation
  std::vector<std::string> record;            ///< metrics shown per trial (empty = all)
  nlohmann::json source;                      ///< the document as read

  /// The single metric of a one-term objective, else "".
  std::string single_metric() const;
  /// Number of discrete combinations (1 when there are none).
  std::size_t combinations() const;
  /// Number of NLopt runs: combinations x starts.
  std::size_t runs() const;
  /// The verify stage's runs of one design: one per spacing, then the scatter run.
  int verify_levels() const;
  /// The fidelity of verify run `level`: spacing `level` (coarsest first), or at
  /// level verify.size() the finest spacing with the Courant number times kScatterCflFactor.
  Fidelity verify_fidelity(int level) const;
};

/// Reads an optimisation study; throws InputError listing every problem with its JSON path.
OptimizeSpec parse_optimize_spec(const nlohmann::json& doc);

/// Reads "metric <= value" or "metric >= value"; false when malformed.
bool parse_metric_constraint(const std::string& text, MetricConstraint& out);

}  // namespace shelter
