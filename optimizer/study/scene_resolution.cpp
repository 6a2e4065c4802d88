#include "study/scene_resolution.h"

#include <vector>

namespace shelter {

ResolvedScene resolve_scene(const nlohmann::json& base, const nlohmann::json& params,
                            const Fidelity& fidelity, const SceneLimits& limits) {
  nlohmann::json doc = base;
  std::vector<Override> overrides;
  for (const auto& [pointer, value] : params.items()) overrides.push_back({pointer, value});
  if (fidelity.dp) overrides.push_back({"/resolution/dp", *fidelity.dp});
  if (fidelity.dp_body) overrides.push_back({"/resolution/dp_body", *fidelity.dp_body});
  apply_overrides(doc, overrides);
  ResolvedScene out;
  out.scene = parse_scene(doc, limits);
  out.resolved = scene_to_json(out.scene);
  return out;
}

}  // namespace shelter
