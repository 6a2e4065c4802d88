#include "core/free_surface.h"

#include <cmath>

namespace shelter {

void position_divergence(const SimState& st, std::vector<double>& div_r, std::vector<Eigen::Vector3d>* gradient,
                         const FluidPairLists& lists) {
  const FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const double rho0 = st.eos.rho0();
  const double vf = f.mass / rho0, vw = st.wall.mass / rho0, vb = st.body.mass / rho0;
  const bool body = !st.body.pos.empty();
  const long n = static_cast<long>(f.size());
  div_r.resize(f.size());
  if (gradient) gradient->resize(f.size());
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d xi = f.pos[i];
    double div = 0;
    Eigen::Vector3d grad = Eigen::Vector3d::Zero();
    auto sum = [&](double volume) {
      return [&, volume](std::uint32_t, const Eigen::Vector3d& r, double r2, double f_r) {
        const double fr = volume * f_r;
        div -= fr * r2;  // -V_b r_ab . grad_a W_ab; the particle itself adds 0
        grad += fr * r;
      };
    };
    for_each_neighbour(lists.fluid, st.fluid_grid, k, i, xi, f.pos, sum(vf));
    if (!st.wall.pos.empty()) for_each_neighbour(lists.wall, st.wall_grid, k, i, xi, st.wall.pos, sum(vw));
    if (body) for_each_neighbour(lists.body, st.body_grid, k, i, xi, st.body.pos, sum(vb));
    div_r[i] = div;
    if (gradient) (*gradient)[i] = grad;
  }
}

void flag_free_surface(const std::vector<double>& div_r, std::vector<unsigned char>& free_surface) {
  free_surface.resize(div_r.size());
  for (std::size_t i = 0; i < div_r.size(); ++i) free_surface[i] = div_r[i] < kFreeSurfaceDivergence ? 1 : 0;
}

}  // namespace shelter
