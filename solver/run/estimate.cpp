#include "run/estimate.h"

#include <cmath>

#include "effects/isph/time_integration_isph.h"
#include "effects/wcsph/time_integration_verlet.h"
#include "run/scene_builder.h"
#include "scene/scene_estimate.h"

namespace shelter {

RunEstimate estimate_run(const Scene& scene) {
  RunEstimate e;
  e.particles = estimate_particles(scene);
  const double c0 = sound_speed(scene), h = smoothing_length(scene);
  const double cfl = scene.resolution.cfl, nu = scene.fluid.viscosity;
  e.dt = scene.fluid.scheme == "isph"
             ? TimeIntegrationIsph::stable_dt(h, 0.1 * c0, 0, scene.fluid.gravity, cfl, nu)
             : TimeIntegrationVerlet::stable_dt(h, c0, 0.1 * c0, 0, cfl, nu);
  // The expert override sets the step itself: a small one must not slip under a cost cap.
  if (scene.resolution.fixed_dt) e.dt = *scene.resolution.fixed_dt;
  e.steps = e.dt > 0 ? std::ceil(scene.time.end / e.dt) : 0;
  return e;
}

}  // namespace shelter
