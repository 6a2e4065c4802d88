#pragma once
/// Free-surface detection by the divergence of position (Lee, Moulinec, Xu, Violeau, Laurence &
/// Stansby 2008, J. Comput. Phys. 227, 8417, §2.4): div r_a = -sum_b V_b r_ab . grad_a W_ab over
/// the fluid, the walls and the hull, which is 3 inside a full kernel support in 3D and falls
/// towards 1.5 at a free surface; a particle with div r_a < 2.4 (their 3D threshold) is a
/// free-surface particle.
#include <vector>

#include "core/pair_list.h"
#include "core/sim_state.h"

namespace shelter {

/// Below this divergence of position a fluid particle lies at the free surface (Lee et al. 2008).
constexpr double kFreeSurfaceDivergence = 2.4;

/// The anti-clustering weight of the shifting concentration gradient, 1 + R (W_ab / W(dp))^4
/// (Lind, Xu, Stansby & Rogers 2012, J. Comput. Phys. 231, 1499, Eq. 13 with n = 4), from
/// w_ratio = W_ab / W(dp).
inline double anti_clustering_weight(double w_ratio, double r_coefficient) {
  const double q2 = w_ratio * w_ratio;
  return 1.0 + r_coefficient * q2 * q2;
}

/// The concentration gradient of particle shifting, grad C_a = sum_b V_b (1 + R (W_ab /
/// W(dp))^4) grad_a W_ab (Lind et al. 2012, Eq. 13; the particle itself left out), asked of the
/// same pass as the divergence of position: it visits the same neighbours.
struct ConcentrationGradient {
  double w_dp = 1;                         ///< W(dp), the kernel at the particle spacing
  double r_coefficient = 0;                ///< R of Eq. 13
  std::vector<Eigen::Vector3d>* gradient;  ///< filled with grad C of every fluid particle
};

/// div r of every fluid particle (this step's order), over fluid, walls and hull; with `gradient`,
/// also sum_b V_b grad_a W_ab, which points into the fluid at a free surface; with
/// `concentration`, also the shifting's concentration gradient in the same visit of each
/// neighbour. The sets with a list in `lists` are read from it, the others searched in their
/// grids.
void position_divergence(const SimState& st, std::vector<double>& div_r,
                         std::vector<Eigen::Vector3d>* gradient = nullptr,
                         const FluidPairLists& lists = {},
                         const ConcentrationGradient* concentration = nullptr);

/// Flags (1) the fluid particles whose div r is below kFreeSurfaceDivergence.
void flag_free_surface(const std::vector<double>& div_r, std::vector<unsigned char>& free_surface);

}  // namespace shelter
