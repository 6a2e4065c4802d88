#pragma once
/// The field table of a whole scene file (its sections' tables nested in it): what parse_scene
/// reads and checks field by field, and what scene_to_json writes.
#include <string>

#include "scene/field_table.h"
#include "scene/scene.h"

namespace shelter {

/// Axis names by index, for messages.
inline constexpr const char* kAxisNames = "xyz";

/// The fields of a scene document, in reading order.
const Section<Scene>& scene_fields();

}  // namespace shelter
