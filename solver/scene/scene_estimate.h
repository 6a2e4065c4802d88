#pragma once
/// The particle count of a scene, estimated before any particle is made (for the particle cap
/// and cost estimates).
#include "scene/scene.h"

namespace shelter {

/// Estimated particle count of a scene: fluid volume / dp^3, the boundary_layers deep wall
/// shells of the wall faces and obstacles, and the hull's box at its own spacing.
double estimate_particles(const Scene& scene);

}  // namespace shelter
