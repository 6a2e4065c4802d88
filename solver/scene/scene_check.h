#pragma once
/// The rules of a scene that span its sections, checked once every field has been read: the
/// shelter and its mooring inside the domain (and the bore gauges they imply), the geometry
/// against the resolution, and the particle cap.
#include "scene/json_reader.h"
#include "scene/scene.h"
#include "scene/scene_limits.h"

namespace shelter {

/// Checks a scene whose fields were read without problems, adding the `toe` and `front` bore
/// gauges of a shelter and dropping the mooring of a shelter that is not moored. Each group of
/// rules runs only while no problem has been found.
void check_scene(JsonReader& r, Scene& s, const SceneLimits& limits);

}  // namespace shelter
