#include "effects/fluid/particle_shifting.h"

#include <algorithm>
#include <cmath>

#include "core/free_surface.h"
#include "effects/isph/pressure_isph.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> ParticleShifting::access() const {
  using namespace field;
  // After the kick (it reads the new velocity); the grid is this step's, the shift < 0.1 h.
  return {{kStageCorrect, {kFluidPos, kFluidVel, kFluidGrid, kWallPos, kDt}, {kFluidPos}, {}}};
}

void ParticleShifting::connect(const std::vector<Effect*>& all) {
  for (Effect* e : all)
    if (auto* p = dynamic_cast<PressureIsph*>(e)) isph_ = p;
}

void ParticleShifting::run(Stage, SimState& st) {
  FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const long n = static_cast<long>(f.size());
  if (n == 0) return;
  // The Poisson solve flagged the surface at these same positions (the kick moved nothing).
  const std::vector<unsigned char>* surface = nullptr;
  // Its neighbour lists too: nothing has moved the fluid or the hull since.
  FluidPairLists lists;
  if (isph_) lists = isph_->pair_lists();
  if (lists.fluid && lists.fluid->points() != f.size()) lists = {};
  if (isph_ && isph_->free_surface().size() == f.size()) {
    surface = &isph_->free_surface();
  } else {
    position_divergence(st, div_r_, nullptr, lists);
    flag_free_surface(div_r_, free_surface_);
    surface = &free_surface_;
  }
  const double rho0 = st.eos.rho0(), h = k.h();
  const double vf = f.mass / rho0, vw = st.wall.mass / rho0, vb = st.body.mass / rho0;
  const double w_dp = k.value(dp_), cap = 0.1 * h;
  const bool body = !st.body.pos.empty();
  shift_.resize(f.size());
  double largest = 0;
#pragma omp parallel for schedule(static) num_threads(st.threads) reduction(max : largest)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d xi = f.pos[i];
    Eigen::Vector3d grad = Eigen::Vector3d::Zero();
    auto add = [&](double volume) {
      return [&, volume](std::uint32_t, const Eigen::Vector3d& r, double r2, double fr) {
        if (r2 <= 0) return;  // the particle itself
        const double q = k.value(std::sqrt(r2)) / w_dp, q2 = q * q;
        grad += (volume * (1.0 + kR * q2 * q2) * fr) * r;
      };
    };
    for_each_neighbour(lists.fluid, st.fluid_grid, k, i, xi, f.pos, add(vf));
    if (!st.wall.pos.empty()) for_each_neighbour(lists.wall, st.wall_grid, k, i, xi, st.wall.pos, add(vw));
    if (body) for_each_neighbour(lists.body, st.body_grid, k, i, xi, st.body.pos, add(vb));
    Eigen::Vector3d dr = -(kA * h * f.vel[i].norm() * st.dt) * grad;
    if ((*surface)[i] && grad.squaredNorm() > 0) {
      const Eigen::Vector3d nrm = grad.normalized();
      dr -= dr.dot(nrm) * nrm;
    }
    const double len = dr.norm();
    if (len > cap) dr *= cap / len;
    shift_[i] = dr;
    largest = std::max(largest, std::min(len, cap));
  }
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) f.pos[i] += shift_[i];
  max_shift_ = std::max(max_shift_, largest);
}

}  // namespace shelter
