#pragma once
/// An optimisation spec checked against its base scene before anything is stored: every
/// variable names a field, every metric is known, the initial design and each combination of
/// choices are valid scenes at both fidelities, and the initial design at each verify spacing.
#include <string>
#include <vector>

#include "study/optimize_spec.h"
#include "study/study_resolution.h"

namespace shelter {

/// A study ready to run.
struct ResolvedOptimizeStudy {
  OptimizeSpec spec;                    ///< as read
  nlohmann::json base_scene;            ///< base scene document with the overrides applied
  std::vector<double> initial;          ///< starting values of the continuous variables
  std::string spec_hash;                ///< identifies the study: spec plus the resolved base
  std::vector<std::string> parameters;  ///< the variables' pointers, continuous then discrete
  /// The first design of each combination at the search fidelity, and at the refine fidelity
  /// when the study refines: the scenes validated here and judged by a cost cap, resolved by
  /// the same resolve_scene call as the trials that run (number = combination).
  std::vector<TrialPoint> initial_scenes;
  /// The first combination's initial design at each verify run, coarsest spacing first, the
  /// scatter run last (number = the run's level): validated and cost-capped like initial_scenes.
  std::vector<TrialPoint> verify_scenes;
  /// The first combination's initial design in each scenario at the search fidelity (number =
  /// the scenario's index); empty without scenarios.
  std::vector<TrialPoint> scenario_scenes;
};

/// A design's params in a scenario: the scenario's name under "scenario" and its overrides, which
/// design_scene applies with the design's own.
nlohmann::json with_scenario(nlohmann::json params, const Scenario& scenario);

/// The resolution of a phase: the search fidelity, the refine fidelity, or verify run `level`
/// (a spacing, coarsest first, then the scatter run: OptimizeSpec::verify_fidelity).
Fidelity phase_fidelity(const OptimizeSpec& spec, const std::string& phase, int level = 0);

/// The scene of a design at a phase's fidelity ("search", "refine", or "verify" run `level`):
/// the one resolution path of an optimisation (scene_resolution.h); throws InputError.
ResolvedScene design_scene(const ResolvedOptimizeStudy& study, const nlohmann::json& params,
                           const std::string& phase, const SceneLimits& limits = {}, int level = 0);

/// Resolves and validates; throws InputError with paths into the study file.
ResolvedOptimizeStudy resolve_optimize_study(const OptimizeSpec& spec, const SceneLoader& load,
                                             const SceneLimits& limits = {});

}  // namespace shelter
