#include "effects/body/body_boundary_adami.h"

#include <Eigen/Dense>
#include <algorithm>

#include "effects/state_fields.h"
#include "effects/walls/wall_boundary_adami.h"

namespace shelter {

namespace {
/// The fit needs neighbours spread in three directions: the determinant of their weighted
/// covariance at least this share of the cube of its mean eigenvalue (1 for an isotropic
/// cloud, less for the half-cloud in front of a face, near 0 for a single jittered layer: a
/// sheet, across which the fitted gradient would be noise; tests/unit/hull_boundary_test.cpp).
constexpr double kMinSpread = 0.1;
}  // namespace

std::vector<StageAccess> BodyBoundaryAdami::access() const {
  using namespace field;
  StageAccess pre{kStagePreForce, {kBodyPos, kBodyMotion, kFluidGrid}, {kBodyP, kBodyRho}, {}};
  if (single_ && !first_order_) {
    pre.reads.push_back(kFluidF32);
  } else {
    pre.reads.insert(pre.reads.end(), {kFluidPos, kFluidP, kFluidRho});
  }
  if (first_order_) pre.reads.push_back(kBodyState);
  if (single_) pre.writes.push_back(kBodyF32);
  return {pre};
}

void ghost_node_pressure(SimState& st, WallParticles& w) {
  const FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const double radius = k.support(), rho0 = st.eos.rho0();
  const Eigen::Vector3d g = st.g;
  const Eigen::Matrix3d rot = st.body_rotation;
  const long n = static_cast<long>(w.size());
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d to_ghost = rot * w.ghost[i];
    const Eigen::Vector3d ghost = w.pos[i] + to_ghost;
    // Moments of the fluid about the ghost, weighted by W V: [1, d] [1, d]^T and p [1, d].
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    // r is ghost - x_f, so the fluid particle sits at d = -r from the ghost.
    st.fluid_grid.for_each_near(ghost, radius, f.pos,
                                [&](std::uint32_t j, const Eigen::Vector3d& r, double r2) {
                                  const double wv = k.value(std::sqrt(r2)) / f.rho[j];
                                  const Eigen::Vector4d e(1.0, -r.x(), -r.y(), -r.z());
                                  m.noalias() += wv * e * e.transpose();
                                  rhs += (wv * f.p[j]) * e;
                                });
    double p = 0;
    if (m(0, 0) > 0) {
      const Eigen::Vector3d mean = m.block<3, 1>(1, 0) / m(0, 0);
      const Eigen::Matrix3d spread = m.block<3, 3>(1, 1) / m(0, 0) - mean * mean.transpose();
      const double scale = spread.trace() / 3.0;
      bool fitted = false;
      if (scale > 0 && spread.determinant() > kMinSpread * scale * scale * scale) {
        const Eigen::Vector4d a = m.ldlt().solve(rhs);
        if (a.allFinite()) {
          p = a[0] - a.tail<3>().dot(to_ghost);  // the fit, from the ghost back to the particle
          fitted = true;
        }
      }
      if (!fitted) p = rhs[0] / m(0, 0) - rho0 * g.dot(to_ghost);
    }
    // A wall does not pull on the fluid: negative extrapolated pressure is clipped.
    p = std::max(p, 0.0);
    w.p[i] = p;
    w.rho[i] = st.eos.density(p);
  }
}

void BodyBoundaryAdami::run(Stage, SimState& st) {
  if (first_order_) {
    ghost_node_pressure(st, st.body);
    if (single_) {
      load_boundary_geometry_f32(st, st.body, st.body_f32);  // the hull may have moved
      load_boundary_state_f32(st, st.body, st.body_f32, false);
    }
    return;
  }
  if (!single_) return adami_boundary_pressure(st, st.body, false);
  load_boundary_geometry_f32(st, st.body, st.body_f32);
  adami_boundary_pressure_f32(st, st.body, st.body_f32, false, build_);
}

}  // namespace shelter
