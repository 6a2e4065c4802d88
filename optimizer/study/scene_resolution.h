#pragma once
/// The one resolution path: a scene file with `--set` overrides, a study's base scene with its
/// overrides, a sweep's grid point and an optimiser's design all become a resolved scene here
/// and nowhere else. Validation, the server's cost cap, the scene hash and the run all use what
/// resolve_scene returns; a resolved scene read back from the store or the wire is read by
/// stored_scene.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_json.h"

namespace shelter {

/// Resolution of a phase: overrides of /resolution/dp and /resolution/dp_body, and for a
/// run-to-run scatter trial a perturbation of the time step.
struct Fidelity {
  std::optional<double> dp;       ///< fluid particle spacing (m); empty = the base scene's
  std::optional<double> dp_body;  ///< body particle spacing (m); empty = the base scene's
  /// The scene's Courant number (/resolution/cfl, as given or defaulted) times this; empty =
  /// unchanged. A factor of 1 + 1e-4 perturbs the trajectory at round-off and nothing else.
  std::optional<double> cfl_factor;
};

/// A scene document made a scene.
struct ResolvedScene {
  Scene scene;              ///< parsed and validated
  nlohmann::json resolved;  ///< every default filled in: what is stored, cost-capped and run
  nlohmann::json document;  ///< the document as written, overrides applied, before defaults
};

/// The base scene document with `overrides` applied in order, then the fidelity, parsed under
/// `limits`; throws InputError naming the JSON path (an override's own pointer when it cannot
/// be applied).
ResolvedScene resolve_scene(const nlohmann::json& base, const std::vector<Override>& overrides,
                            const Fidelity& fidelity, const SceneLimits& limits);

/// The same with `params` ({pointer: value}, applied in key order) as the overrides.
ResolvedScene resolve_scene(const nlohmann::json& base, const nlohmann::json& params,
                            const Fidelity& fidelity, const SceneLimits& limits);

/// A resolved scene as the store or the wire holds it, read back: its limits were checked when
/// it was resolved, so none is applied again; throws InputError when it no longer reads.
Scene stored_scene(const nlohmann::json& resolved);

}  // namespace shelter
