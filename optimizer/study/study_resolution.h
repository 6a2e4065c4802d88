#pragma once
/// Expands a study spec into its trials: every grid point resolved and validated as a scene.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/scene_resolution.h"
#include "study/study_spec.h"

namespace shelter {

/// Loads the base scene a study names (preset or file); throws InputError when it cannot.
using SceneLoader = std::function<nlohmann::json(const std::string& name)>;

/// A study's base scene: the document with the overrides applied, parsed and resolved.
struct StudyBase {
  nlohmann::json document;  ///< the base scene with the study's overrides
  Scene scene;              ///< parsed
  nlohmann::json resolved;  ///< every default filled in
};

/// Loads and validates a study's base scene; throws InputError with paths into the study
/// (/base_scene, /overrides/...).
StudyBase load_study_base(const nlohmann::json& base_scene, const std::vector<Override>& overrides,
                          const SceneLoader& load, const SceneLimits& limits = {});

/// True when `pointer` names a field of the base scene (as written or resolved).
bool study_field_exists(const StudyBase& base, const std::string& pointer);

/// One grid point, ready to run.
struct TrialPoint {
  int number = 0;          ///< position in the grid, 0-based (last axis varies fastest)
  nlohmann::json params;   ///< {pointer: value} of this point
  nlohmann::json scene;    ///< the resolved scene (every default filled in)
  std::string scene_hash;  ///< sha256 of the resolved scene
  double fidelity_dp = 0;  ///< particle spacing of the point (m)
  Scene parsed;            ///< the scene itself (resolve_scene's), for the cost cap
};

/// Grid point or design `number` with its `params`, made of the scene they resolved to.
TrialPoint trial_point(int number, nlohmann::json params, ResolvedScene resolved);

/// A study whose every point is a valid scene.
struct ResolvedStudy {
  StudySpec spec;                  ///< as read
  std::string spec_hash;           ///< identifies the study: spec plus the resolved base scene
  std::vector<TrialPoint> points;  ///< every grid point, in order
};

/// Loads the base scene, applies the overrides, checks that each grid pointer names a field of
/// the base scene and that every grid point parses; throws InputError (paths into the study).
ResolvedStudy resolve_study(const StudySpec& spec, const SceneLoader& load,
                            const SceneLimits& limits = {});

}  // namespace shelter
