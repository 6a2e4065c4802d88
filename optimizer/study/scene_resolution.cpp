#include "study/scene_resolution.h"

namespace shelter {

ResolvedScene resolve_scene(const nlohmann::json& base, const std::vector<Override>& overrides,
                            const Fidelity& fidelity, const SceneLimits& limits) {
  ResolvedScene out;
  out.document = base;
  std::vector<Override> all = overrides;
  if (fidelity.dp) all.push_back({"/resolution/dp", *fidelity.dp});
  if (fidelity.dp_body) all.push_back({"/resolution/dp_body", *fidelity.dp_body});
  apply_overrides(out.document, all);
  out.scene = parse_scene(out.document, limits);
  if (fidelity.cfl_factor) {
    // The factor scales the Courant number the scene resolves to, its default included.
    apply_overrides(out.document,
                    {{"/resolution/cfl", out.scene.resolution.cfl * *fidelity.cfl_factor}});
    out.scene = parse_scene(out.document, limits);
  }
  out.resolved = scene_to_json(out.scene);
  return out;
}

ResolvedScene resolve_scene(const nlohmann::json& base, const nlohmann::json& params,
                            const Fidelity& fidelity, const SceneLimits& limits) {
  std::vector<Override> overrides;
  for (const auto& [pointer, value] : params.items()) overrides.push_back({pointer, value});
  return resolve_scene(base, overrides, fidelity, limits);
}

Scene stored_scene(const nlohmann::json& resolved) {
  return parse_scene(resolved, SceneLimits::unlimited());
}

}  // namespace shelter
