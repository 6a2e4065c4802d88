#include "cost/scene_cost.h"

#include <cmath>

#include "effects/isph/time_integration_isph.h"
#include "effects/wcsph/time_integration_verlet.h"
#include "run/scene_builder.h"
#include "scene/scene_json.h"

namespace shelter {

CostEstimate estimate_cost(const Scene& scene) {
  CostEstimate e;
  e.particles = estimate_particles(scene);
  const double c0 = sound_speed(scene);
  // The flow's speed scale is sqrt(2 g H) = c0 / 10 (the default sound speed's definition).
  e.dt = scene.fluid.scheme == "isph"
             ? TimeIntegrationIsph::stable_dt(smoothing_length(scene), 0.1 * c0, 0, scene.fluid.gravity,
                                              scene.resolution.cfl, scene.fluid.viscosity)
             : TimeIntegrationVerlet::stable_dt(smoothing_length(scene), c0, 0.1 * c0, 0, scene.resolution.cfl,
                                                scene.fluid.viscosity);
  // The expert override sets the step itself: a small one must not slip under the cost cap.
  if (scene.resolution.fixed_dt) e.dt = *scene.resolution.fixed_dt;
  e.steps = e.dt > 0 ? std::ceil(scene.time.end / e.dt) : 0;
  e.cost = e.particles * e.steps;
  return e;
}

}  // namespace shelter
