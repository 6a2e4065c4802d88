#pragma once
/// SPH interpolation at arbitrary points, as gauges measure (Monaghan 2005, Eq. 2.5, with
/// Shepard normalisation): free-surface elevation, velocity, pressure, and the fluid front.
#include <Eigen/Core>

#include "core/sim_state.h"

namespace shelter {

/// Kernel-smoothed fluid fraction sum_b (m_b / rho_b) W(x - x_b) at a point (about 1 inside
/// the water, 1/2 on its free surface, 0 in air).
double fluid_fraction(const SimState& st, const Eigen::Vector3d& x);

/// Free-surface height over (x, y): the highest z in [z_lo, z_hi] where the fluid fraction is
/// at least 1/2, found from above in steps of dz and refined linearly; z_lo when dry.
double surface_elevation(const SimState& st, double x, double y, double z_lo, double z_hi,
                         double dz);

/// Shepard-normalised SPH velocity at a point (zero where there is no fluid).
Eigen::Vector3d sample_velocity(const SimState& st, const Eigen::Vector3d& x);

/// Shepard-normalised SPH pressure at a point over fluid and wall particles, as a pressure
/// sensor of radius 2h reads it (0 where there is no fluid).
double sample_pressure(const SimState& st, const Eigen::Vector3d& x);

/// Leading edge in +x of the fluid: the largest x of a fluid particle with at least
/// `min_neighbours` fluid neighbours within 2h (isolated spray is ignored).
double front_position(const SimState& st, int min_neighbours);

}  // namespace shelter
