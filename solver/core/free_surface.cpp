#include "core/free_surface.h"

#include <cmath>

namespace shelter {

namespace {

/// One thread's neighbours of the particle at hand, kept for the concentration gradient: its
/// weights (a square root and the kernel each) are taken in one loop over them, which
/// vectorises, where one neighbour at a time inside the visit they are a long chain; they are
/// then summed in the neighbours' order, so the bits are those of the sum taken in the visit.
struct NeighbourRecords {
  std::vector<double> rx, ry, rz, r2, fr, weight;
  std::size_t size = 0;
  void clear() { size = 0; }
  void add(const Eigen::Vector3d& r, double d2, double f_r) {
    if (size == r2.size())
      for (auto* v : {&rx, &ry, &rz, &r2, &fr, &weight}) v->resize(2 * size + 64);
    rx[size] = r.x();
    ry[size] = r.y();
    rz[size] = r.z();
    r2[size] = d2;
    fr[size] = f_r;
    ++size;
  }
  Eigen::Vector3d r(std::size_t a) const { return Eigen::Vector3d(rx[a], ry[a], rz[a]); }
};

/// The pass of position_divergence, with the concentration gradient summed when kShifting.
template <bool kShifting>
void divergence_pass(const SimState& st, std::vector<double>& div_r,
                     std::vector<Eigen::Vector3d>* gradient, const FluidPairLists& lists,
                     const ConcentrationGradient* concentration) {
  const FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const double rho0 = st.eos.rho0();
  const double vf = f.mass / rho0, vw = st.wall.mass / rho0, vb = st.body.mass / rho0;
  const bool body = !st.body.pos.empty();
  const long n = static_cast<long>(f.size());
  const double w_dp = kShifting ? concentration->w_dp : 1.0;
  const double r_coefficient = kShifting ? concentration->r_coefficient : 0.0;
  div_r.resize(f.size());
  if (gradient) gradient->resize(f.size());
  if constexpr (kShifting) concentration->gradient->resize(f.size());
#pragma omp parallel num_threads(st.threads)
  {
    NeighbourRecords near;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      const Eigen::Vector3d xi = f.pos[i];
      double div = 0;
      Eigen::Vector3d grad = Eigen::Vector3d::Zero();
      near.clear();
      auto sum = [&](double volume) {
        return [&, volume](std::uint32_t, const Eigen::Vector3d& r, double r2, double f_r) {
          const double fr = volume * f_r;
          div -= fr * r2;  // -V_b r_ab . grad_a W_ab; the particle itself adds 0
          grad += fr * r;
          if constexpr (kShifting) near.add(r, r2, f_r);
        };
      };
      for_each_neighbour(lists.fluid, st.fluid_grid, k, i, xi, f.pos, sum(vf));
      const std::size_t fluid_end = near.size;
      if (!st.wall.pos.empty())
        for_each_neighbour(lists.wall, st.wall_grid, k, i, xi, st.wall.pos, sum(vw));
      const std::size_t wall_end = near.size;
      if (body) for_each_neighbour(lists.body, st.body_grid, k, i, xi, st.body.pos, sum(vb));
      div_r[i] = div;
      if (gradient) (*gradient)[i] = grad;
      if constexpr (kShifting) {
        const std::size_t m = near.size;
        const double* r2 = near.r2.data();
        double* w = near.weight.data();
        for (std::size_t a = 0; a < m; ++a)
          w[a] = anti_clustering_weight(k.value(std::sqrt(r2[a])) / w_dp, r_coefficient);
        Eigen::Vector3d grad_c = Eigen::Vector3d::Zero();
        for (std::size_t a = 0; a < m; ++a) {
          if (r2[a] <= 0) continue;  // the particle itself
          const double volume = a < fluid_end ? vf : a < wall_end ? vw : vb;
          grad_c += (volume * w[a] * near.fr[a]) * near.r(a);
        }
        (*concentration->gradient)[i] = grad_c;
      }
    }
  }
}

}  // namespace

void position_divergence(const SimState& st, std::vector<double>& div_r,
                         std::vector<Eigen::Vector3d>* gradient, const FluidPairLists& lists,
                         const ConcentrationGradient* concentration) {
  if (concentration)
    divergence_pass<true>(st, div_r, gradient, lists, concentration);
  else
    divergence_pass<false>(st, div_r, gradient, lists, nullptr);
}

void flag_free_surface(const std::vector<double>& div_r, std::vector<unsigned char>& free_surface) {
  free_surface.resize(div_r.size());
  for (std::size_t i = 0; i < div_r.size(); ++i) free_surface[i] = div_r[i] < kFreeSurfaceDivergence ? 1 : 0;
}

}  // namespace shelter
