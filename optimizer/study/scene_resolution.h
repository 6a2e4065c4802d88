#pragma once
/// The one resolution path (issue 12): a sweep's grid point or an optimiser's design becomes a
/// resolved scene here and nowhere else. Validation, the server's cost cap, the scene hash and
/// the run all use what resolve_scene returns.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "scene/scene_json.h"

namespace shelter {

/// Resolution of a phase: overrides of /resolution/dp and /resolution/dp_body.
struct Fidelity {
  std::optional<double> dp;       ///< fluid particle spacing (m); empty = the base scene's
  std::optional<double> dp_body;  ///< body particle spacing (m); empty = the base scene's
};

/// A grid point or design made a scene.
struct ResolvedScene {
  Scene scene;              ///< parsed and validated
  nlohmann::json resolved;  ///< every default filled in: what is stored, cost-capped and run
};

/// The base scene document with `params` ({pointer: value}, in key order) and then the
/// fidelity applied, parsed under `limits`; throws InputError naming the JSON path.
ResolvedScene resolve_scene(const nlohmann::json& base, const nlohmann::json& params,
                            const Fidelity& fidelity, const SceneLimits& limits);

}  // namespace shelter
