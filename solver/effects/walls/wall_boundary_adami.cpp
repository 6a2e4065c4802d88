#include "effects/walls/wall_boundary_adami.h"

#include <algorithm>

#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> WallBoundaryAdami::access() const {
  using namespace field;
  StageAccess init{kStageInit, {kWallPos}, {}, {}};
  if (no_slip_) init.writes.push_back(kWallVel);
  if (single_) init.writes.push_back(kWallF32);
  StageAccess pre{kStagePreForce, {kWallPos, kFluidGrid}, {kWallP, kWallRho}, {}};
  if (single_) {
    pre.reads.push_back(kFluidF32);
    pre.writes.push_back(kWallF32);
  } else {
    pre.reads.insert(pre.reads.end(), {kFluidPos, kFluidP, kFluidRho});
    if (no_slip_) pre.reads.push_back(kFluidVel);
  }
  if (no_slip_) pre.writes.push_back(kWallVel);
  return {init, pre};
}

void WallBoundaryAdami::init(SimState& st) {
  if (no_slip_) st.wall.vel.assign(st.wall.size(), Eigen::Vector3d::Zero());  // free slip needs none
  // Walls never move (and were sorted by the neighbour grid's init): their float geometry once.
  if (single_) load_boundary_geometry_f32(st, st.wall, st.wall_f32);
}

void WallBoundaryAdami::run(Stage, SimState& st) {
  if (single_) return adami_boundary_pressure_f32(st, st.wall, st.wall_f32, no_slip_, build_);
  adami_boundary_pressure(st, st.wall, no_slip_);
}

void adami_boundary_pressure(SimState& st, WallParticles& w, bool no_slip) {
  const FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const double radius = k.support();
  const Eigen::Vector3d g = st.g;
  const long n = static_cast<long>(w.size());
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    double sum_w = 0, sum_p = 0;
    Eigen::Vector3d sum_rho_r = Eigen::Vector3d::Zero(), sum_v = Eigen::Vector3d::Zero();
    st.fluid_grid.for_each_near(w.pos[i], radius, f.pos,
                                [&](std::uint32_t j, const Eigen::Vector3d& r, double r2) {
                                  const double wk = k.value(std::sqrt(r2));
                                  sum_w += wk;
                                  sum_p += f.p[j] * wk;
                                  sum_rho_r += f.rho[j] * wk * r;
                                  sum_v += wk * f.vel[j];
                                });
    double p = 0;
    // A moving boundary (the free hull) feels g - a_w (Adami Eq. 27); walls are at rest.
    const Eigen::Vector3d g_rel = w.accel.empty() ? g : Eigen::Vector3d(g - w.accel[i]);
    if (sum_w > 0) p = (sum_p + g_rel.dot(sum_rho_r)) / sum_w;
    // A wall does not pull on the fluid: negative extrapolated pressure is clipped.
    p = std::max(p, 0.0);
    w.p[i] = p;
    w.rho[i] = st.eos.density(p);
    if (no_slip) w.vel[i] = sum_w > 0 ? Eigen::Vector3d(-sum_v / sum_w) : Eigen::Vector3d::Zero();
  }
}

}  // namespace shelter
