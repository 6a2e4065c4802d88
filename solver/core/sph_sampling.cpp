#include "core/sph_sampling.h"

#include <algorithm>
#include <cmath>

namespace shelter {

namespace {

/// Kernel-weighted volume sum_b (m_b / rho_b) W(x - x_b) over one particle set and its grid.
template <class Particles>
double volume_sum(const SimState& st, const CellGrid& grid, const Particles& p,
                  const Eigen::Vector3d& x) {
  double sum = 0;
  grid.for_each_near(x, st.kernel.support(), p.pos,
                     [&](std::uint32_t j, const Eigen::Vector3d&, double r2) {
                       sum += p.mass / p.rho[j] * st.kernel.value(std::sqrt(r2));
                     });
  return sum;
}

}  // namespace

double fluid_fraction(const SimState& st, const Eigen::Vector3d& x) {
  return volume_sum(st, st.fluid_grid, st.fluid, x);
}

double water_fraction(const SimState& st, const Eigen::Vector3d& x) {
  const double in_wall = volume_sum(st, st.wall_grid, st.wall, x);
  return fluid_fraction(st, x) / std::max(1.0 - in_wall, 0.1);
}

double water_column_depth(const SimState& st, double x, double y, double z_lo, double z_hi,
                          double dz) {
  double below = water_fraction(st, Eigen::Vector3d(x, y, z_lo + dz));
  if (below < 0.5) return 0.0;
  for (double z = z_lo + 2.0 * dz; z <= z_hi + 1e-12; z += dz) {
    const double here = water_fraction(st, Eigen::Vector3d(x, y, z));
    if (here < 0.5) return z - dz + dz * (below - 0.5) / (below - here) - z_lo;
    below = here;
  }
  return z_hi - z_lo;
}

Eigen::Vector3d sample_velocity(const SimState& st, const Eigen::Vector3d& x) {
  double sum_w = 0;
  Eigen::Vector3d sum_v = Eigen::Vector3d::Zero();
  const auto& f = st.fluid;
  st.fluid_grid.for_each_near(x, st.kernel.support(), f.pos,
                              [&](std::uint32_t j, const Eigen::Vector3d&, double r2) {
                                const double w = f.mass / f.rho[j] * st.kernel.value(std::sqrt(r2));
                                sum_w += w;
                                sum_v += w * f.vel[j];
                              });
  return sum_w > 1e-3 ? Eigen::Vector3d(sum_v / sum_w) : Eigen::Vector3d::Zero();
}

double sample_pressure(const SimState& st, const Eigen::Vector3d& x, bool walls) {
  double sum_w = 0, sum_p = 0, fluid_w = 0;
  const auto& f = st.fluid;
  const auto& w = st.wall;
  st.fluid_grid.for_each_near(
      x, st.kernel.support(), f.pos, [&](std::uint32_t j, const Eigen::Vector3d&, double r2) {
        const double wk = f.mass / f.rho[j] * st.kernel.value(std::sqrt(r2));
        sum_w += wk;
        fluid_w += wk;
        sum_p += wk * f.p[j];
      });
  if (walls)
    st.wall_grid.for_each_near(
        x, st.kernel.support(), w.pos, [&](std::uint32_t j, const Eigen::Vector3d&, double r2) {
          const double wk = w.mass / w.rho[j] * st.kernel.value(std::sqrt(r2));
          sum_w += wk;
          sum_p += wk * w.p[j];
        });
  return fluid_w > 1e-3 ? sum_p / sum_w : 0.0;
}

double front_position(const SimState& st, int min_neighbours) {
  const auto& f = st.fluid;
  const long n = static_cast<long>(f.size());
  double front = -1e300;
  const double radius = st.kernel.support();
#pragma omp parallel for schedule(static) num_threads(st.threads) reduction(max : front)
  for (long i = 0; i < n; ++i) {
    if (f.pos[i].x() <= front) continue;
    int count = 0;
    st.fluid_grid.for_each_near(f.pos[i], radius, f.pos,
                                [&](std::uint32_t, const Eigen::Vector3d&, double) { ++count; });
    if (count - 1 >= min_neighbours) front = std::max(front, f.pos[i].x());
  }
  return front;
}

}  // namespace shelter
