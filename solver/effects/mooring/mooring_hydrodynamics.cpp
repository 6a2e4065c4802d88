#include "effects/mooring/mooring_hydrodynamics.h"

#include <algorithm>

#include "core/sph_sampling.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> MooringHydrodynamics::access() const {
  using namespace field;
  // Samples the fluid at the line elements (for the lines' next sub-steps).
  return {{kStagePostStep, {kFluidPos, kFluidVel, kFluidRho, kFluidGrid}, {}, {}}};
}

void MooringHydrodynamics::connect(const std::vector<Effect*>& all) {
  for (Effect* e : all)
    if (auto* m = dynamic_cast<MooringEdem*>(e)) {
      lines_ = &m->lines();
      lines_->set_fluid(density_, drag_);
    }
}

void MooringHydrodynamics::run(Stage, SimState& st) {
  if (!lines_) return;
  LineSystem& l = *lines_;
  const auto n = static_cast<std::ptrdiff_t>(l.x.size());
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (std::ptrdiff_t e = 0; e < n; ++e) {
    if (l.role[e] != ElementRole::Free) continue;
    const double wet = std::clamp(fluid_fraction(st, l.x[e]), 0.0, 1.0);
    l.wet[e] = wet;
    l.fluid_velocity[e] = wet > 0 ? sample_velocity(st, l.x[e]) : Eigen::Vector3d::Zero();
  }
}

}  // namespace shelter
