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
  // The incompressible scheme's divergence pass visits the same neighbours at the same
  // positions: it sums the concentration gradient too.
  if (isph_ && !separate_pass_) isph_->sum_concentration_gradient(kR);
}

void ParticleShifting::run(Stage, SimState& st) {
  FluidParticles& f = st.fluid;
  const long n = static_cast<long>(f.size());
  if (n == 0) return;
  if (separate_pass_) return run_separate_pass(st);
  const std::vector<unsigned char>* surface = nullptr;
  const std::vector<Eigen::Vector3d>* grad = nullptr;
  if (isph_ && isph_->concentration_gradient().size() == f.size() &&
      isph_->free_surface().size() == f.size()) {
    // Summed at this step's Force stage, at these same positions (the kick moved nothing).
    surface = &isph_->free_surface();
    grad = &isph_->concentration_gradient();
  } else {
    FluidPairLists lists;
    if (isph_) lists = isph_->pair_lists();
    if (lists.fluid && lists.fluid->points() != f.size()) lists = {};
    const ConcentrationGradient c{st.kernel.value(dp_), kR, &gradient_};
    position_divergence(st, div_r_, nullptr, lists, &c);
    flag_free_surface(div_r_, free_surface_);
    surface = &free_surface_;
    grad = &gradient_;
  }
  apply_shift(st, *grad, *surface);
}

void ParticleShifting::apply_shift(SimState& st, const std::vector<Eigen::Vector3d>& gradient,
                                   const std::vector<unsigned char>& surface) {
  FluidParticles& f = st.fluid;
  const long n = static_cast<long>(f.size());
  const double h = st.kernel.h(), cap = 0.1 * h;
  shift_.resize(f.size());
  double largest = 0;
#pragma omp parallel for schedule(static) num_threads(st.threads) reduction(max : largest)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d& grad = gradient[i];
    Eigen::Vector3d dr = -(kA * h * f.vel[i].norm() * st.dt) * grad;
    if (surface[i] && grad.squaredNorm() > 0) {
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

void ParticleShifting::run_separate_pass(SimState& st) {
  FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const long n = static_cast<long>(f.size());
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
  const double rho0 = st.eos.rho0();
  const double vf = f.mass / rho0, vw = st.wall.mass / rho0, vb = st.body.mass / rho0;
  const double w_dp = k.value(dp_);
  const bool body = !st.body.pos.empty();
  gradient_.resize(f.size());
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d xi = f.pos[i];
    Eigen::Vector3d grad = Eigen::Vector3d::Zero();
    auto add = [&](double volume) {
      return [&, volume](std::uint32_t, const Eigen::Vector3d& r, double r2, double fr) {
        if (r2 <= 0) return;  // the particle itself
        const double w = anti_clustering_weight(k.value(std::sqrt(r2)) / w_dp, kR);
        grad += (volume * w * fr) * r;
      };
    };
    for_each_neighbour(lists.fluid, st.fluid_grid, k, i, xi, f.pos, add(vf));
    if (!st.wall.pos.empty()) for_each_neighbour(lists.wall, st.wall_grid, k, i, xi, st.wall.pos, add(vw));
    if (body) for_each_neighbour(lists.body, st.body_grid, k, i, xi, st.body.pos, add(vb));
    gradient_[i] = grad;
  }
  apply_shift(st, gradient_, *surface);
}

}  // namespace shelter
