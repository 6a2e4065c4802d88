#pragma once
/// Turns a validated scene into particles: fluid on a lattice, walls and obstacles as
/// layers of boundary particles deep enough to fill the kernel support.
#include "core/sim_state.h"
#include "scene/scene.h"

namespace shelter {

/// Sound speed of a scene: the given one, or 10 x sqrt(2 g H) of the tallest water column.
double sound_speed(const Scene& scene);

/// Fills state.fluid, state.wall, the lattice spacing and the grid geometry.
void build_particles(const Scene& scene, SimState& state);

}  // namespace shelter
