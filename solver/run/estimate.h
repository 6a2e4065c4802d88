#pragma once
/// What a validated scene's run will take, estimated before any particle is made: its particle
/// count and the time step its integrator starts near, for cost caps and planning.
#include "scene/scene.h"

namespace shelter {

/// A scene's estimated size and step.
struct RunEstimate {
  double particles = 0;  ///< fluid, wall and body particles (estimate_particles)
  double dt = 0;         ///< time step (s): the integrator's stable step, or the fixed one
  double steps = 0;      ///< end time / dt, rounded up
};

/// Estimates a validated scene. The integrator's stable step (CFL, acceleration and viscous
/// limits) is taken with the flow's speed scale sqrt(2 g H) = c0 / 10, the weakly compressible
/// assumption that sets the default c0 = 10 sqrt(2 g H) (Monaghan 1994), and no acceleration
/// yet; the expert `resolution.fixed_dt` replaces it.
RunEstimate estimate_run(const Scene& scene);

}  // namespace shelter
