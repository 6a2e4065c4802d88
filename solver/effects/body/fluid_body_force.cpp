#include "effects/body/fluid_body_force.h"

#include <algorithm>
#include <cmath>

#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> FluidBodyForce::access() const {
  using namespace field;
  return {{kStageForce,
           {kBodyPos, kBodyP, kBodyRho, kBodyState, kBodyContact, kFluidPos, kFluidP, kFluidRho,
            kFluidGrid, kDt},
           {kBodyForce},
           {}}};
}

void FluidBodyForce::run(Stage, SimState& st) {
  const WallParticles& b = st.body;
  const FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const long n = static_cast<long>(b.size());
  per_particle_.resize(b.size());
  const double mm = f.mass * b.mass;
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    const double pb = b.p[i], inv_rhob = 1.0 / b.rho[i];
    // r here is x_b - x_a; grad_a W_ab = F(r) (x_a - x_b) = -F r.
    st.fluid_grid.for_each_near(
        b.pos[i], k.support(), f.pos, [&](std::uint32_t a, const Eigen::Vector3d& r, double r2) {
          const double fr = k.gradient_over_r(std::sqrt(r2));
          const double s = (std::max(f.p[a], 0.0) + pb) * inv_rhob / f.rho[a];
          force -= (fr * s) * r;
        });
    per_particle_[i] = mm * force;
  }
  Eigen::Vector3d total = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (long i = 0; i < n; ++i) {
    total += per_particle_[i];
    moment += (b.pos[i] - st.body_cog).cross(per_particle_[i]);
  }
  // The momentum wall_contact took from fluid moving into the hull this step is the hull's too.
  if (st.dt > 0) {
    total += st.hull_contact_step_impulse / st.dt;
    moment += st.hull_contact_step_moment / st.dt;
  }
  st.body_force = total;
  st.body_moment = moment;
}

}  // namespace shelter
