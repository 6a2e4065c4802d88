#pragma once
/// One axis of a sweep grid: a JSON pointer into the scene and the values it takes.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene/scene_error.h"

namespace shelter {

/// A grid variable and its values, in order.
struct GridAxis {
  std::string pointer;                 ///< JSON pointer into the scene, e.g. "/fluid/sound_speed"
  std::vector<nlohmann::json> values;  ///< the values it takes
};

/// Reads an axis: a list of values, {from, to, steps[, scale: "linear"|"log"]} or
/// {from, to, step}. Problems are appended with paths under `path`; values empty on error.
GridAxis parse_grid_axis(const std::string& pointer, const nlohmann::json& spec,
                         const std::string& path, std::vector<InputProblem>& problems);

}  // namespace shelter
