#include "cost/scene_cost.h"

#include "run/estimate.h"

namespace shelter {

CostEstimate estimate_cost(const Scene& scene) {
  const RunEstimate run = estimate_run(scene);
  CostEstimate e;
  e.particles = run.particles;
  e.dt = run.dt;
  e.steps = run.steps;
  e.cost = e.particles * e.steps;
  return e;
}

}  // namespace shelter
