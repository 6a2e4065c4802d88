#pragma once
/// SPH interpolation at arbitrary points, as gauges measure (Monaghan 2005, Eq. 2.5, with
/// Shepard normalisation): free-surface elevation, velocity, pressure, and the fluid front.
#include <Eigen/Core>

#include "core/sim_state.h"

namespace shelter {

/// Kernel-smoothed fluid fraction sum_b (m_b / rho_b) W(x - x_b) at a point (about 1 inside
/// the water, 1/2 on its free surface, 0 in air).
double fluid_fraction(const SimState& st, const Eigen::Vector3d& x);

/// Fluid fraction corrected for a kernel cut by a wall: phi_f / (1 - phi_w), with phi_w the
/// same sum over the wall particles (the part of the kernel that lies in the wall). About 1
/// inside the water also against a wall or the floor, 1/2 on the free surface, 0 in air.
double water_fraction(const SimState& st, const Eigen::Vector3d& x);

/// Depth over (x, y) of the water column connected to the floor, as a resistance or
/// capacitance wave gauge reads it: from z_lo + dz upward in steps of dz to the first z where
/// the water fraction falls below 1/2, refined linearly. Spray or a sheet of water passing
/// above an air gap is not counted. 0 when the fraction is below 1/2 just above the floor
/// (dry, or a film thinner than about one particle spacing); at most z_hi - z_lo.
double water_column_depth(const SimState& st, double x, double y, double z_lo, double z_hi,
                          double dz);

/// Shepard-normalised SPH velocity at a point (zero where there is no fluid).
Eigen::Vector3d sample_velocity(const SimState& st, const Eigen::Vector3d& x);

/// Shepard-normalised SPH pressure at a point over fluid and (unless `walls` is false) wall
/// particles, as a pressure sensor of radius 2h reads it (0 where there is no fluid).
double sample_pressure(const SimState& st, const Eigen::Vector3d& x, bool walls = true);

/// Leading edge in +x of the fluid: the largest x of a fluid particle with at least
/// `min_neighbours` fluid neighbours within 2h (isolated spray is ignored).
double front_position(const SimState& st, int min_neighbours);

}  // namespace shelter
