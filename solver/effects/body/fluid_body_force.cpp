#include "effects/body/fluid_body_force.h"

#include <algorithm>
#include <cmath>

#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> FluidBodyForce::access() const {
  using namespace field;
  if (from_fluid_reaction_)
    return {
        {kStageForce, {kFluidHullAcc, kFluidPos, kBodyState, kBodyContact, kDt}, {kBodyForce}, {}}};
  return {{kStageForce,
           {kBodyPos, kBodyP, kBodyRho, kBodyState, kBodyContact, kFluidPos, kFluidP, kFluidRho,
            kFluidGrid, kDt},
           {kBodyForce},
           {}}};
}

void FluidBodyForce::sum_fluid_reaction(const SimState& st, Eigen::Vector3d& total,
                                        Eigen::Vector3d& moment) {
  const FluidParticles& f = st.fluid;
  const std::size_t n = std::min(f.size(), st.fluid_hull_acc.size() / 3);
  const double* a = st.fluid_hull_acc.data();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), turn = Eigen::Vector3d::Zero();
  // In index order, one thread: the same sum on any thread count. Most particles have no hull
  // within reach and hold exact zeros.
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d acc(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
    if (acc.x() == 0 && acc.y() == 0 && acc.z() == 0) continue;
    sum += acc;
    turn += (f.pos[i] - st.body_cog).cross(acc);
  }
  total = -f.mass * sum;
  moment = -f.mass * turn;
}

void FluidBodyForce::run(Stage, SimState& st) {
  Eigen::Vector3d total = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  if (from_fluid_reaction_)
    sum_fluid_reaction(st, total, moment);
  else
    sum_over_hull(st, total, moment);
  // The momentum wall_contact took from fluid moving into the hull this step is the hull's too.
  if (st.dt > 0) {
    total += st.hull_contact_step_impulse / st.dt;
    moment += st.hull_contact_step_moment / st.dt;
  }
  st.body_force = total;
  st.body_moment = moment;
}

void FluidBodyForce::sum_over_hull(SimState& st, Eigen::Vector3d& total, Eigen::Vector3d& moment) {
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
  for (long i = 0; i < n; ++i) {
    total += per_particle_[i];
    moment += (b.pos[i] - st.body_cog).cross(per_particle_[i]);
  }
}

}  // namespace shelter
