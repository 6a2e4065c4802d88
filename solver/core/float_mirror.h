#pragma once
/// Float structure-of-arrays copies of the particle fields that the single-precision loops
/// read. The state itself (integration, gauges, forces on the hull) stays in
/// double; only the neighbour sums run in float. Positions are kept relative to the grid
/// origin, density as rho - rho0 (a float keeps about seven digits of the difference rather
/// than three of rho).
#include <cstdint>
#include <vector>

#include "core/pair_kernel.h"

namespace shelter {

/// Float copy of the fluid: positions as arrays for the neighbour scan, and every field a
/// neighbour's terms read packed in 32 bytes (one load of a neighbour instead of eight).
struct FloatFluid {
  std::vector<float> x, y, z;      ///< position - grid origin (m)
  std::vector<float> packed;       ///< x, y, z, p (Pa), vx, vy, vz (m/s), rho - rho0, per particle
  std::vector<std::int32_t> cell;  ///< cell coordinates of the double grid, 3 per particle
  std::vector<std::uint8_t> near;  ///< per grid cell: 1 when fluid lies within the search reach
  std::vector<float> grad_x, grad_y, grad_z;  ///< renormalised density gradient (when diffused so)
  /// Bytes held.
  std::size_t bytes() const;
};

/// Float copy of one kind of boundary particle (walls, or the hull).
struct FloatBoundary {
  std::vector<float> x, y, z;          ///< position - grid origin (m)
  std::vector<std::int32_t> cell;      ///< cell coordinates, 3 per particle
  std::vector<float> p, rel, inv_rho;  ///< extrapolated pressure, rho - rho0, 1 / rho
  std::vector<float> vx, vy, vz;       ///< no-slip ghost velocity (walls with no slip only)
  std::vector<float> mx, my, mz;       ///< velocity of a moving boundary (the hull only)
  /// Bytes held.
  std::size_t bytes() const;
};

}  // namespace shelter
