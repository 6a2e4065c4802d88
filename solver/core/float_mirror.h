#pragma once
/// Float structure-of-arrays copies of the particle fields that the single-precision loops
/// read (issue 11). The state itself (integration, gauges, forces on the hull) stays in
/// double; only the neighbour sums run in float. Positions are kept relative to the grid
/// origin, density as rho - rho0 (a float keeps about seven digits of the difference rather
/// than three of rho).
#include <cstdint>
#include <vector>

namespace shelter {

/// Float copy of the fluid.
struct FloatFluid {
  std::vector<float> x, y, z;     ///< position - grid origin (m)
  std::vector<float> vx, vy, vz;  ///< velocity (m/s)
  std::vector<float> p;           ///< pressure (Pa)
  std::vector<float> rel;         ///< rho - rho0 (kg/m^3)
  std::vector<float> inv_rho;     ///< 1 / rho
  std::vector<std::int32_t> cell; ///< cell coordinates of the double grid, 3 per particle
  /// Bytes held.
  std::size_t bytes() const;
};

/// Float copy of one kind of boundary particle (walls, or the hull).
struct FloatBoundary {
  std::vector<float> x, y, z;     ///< position - grid origin (m)
  std::vector<std::int32_t> cell; ///< cell coordinates, 3 per particle
  std::vector<float> p, rel, inv_rho;  ///< extrapolated pressure, rho - rho0, 1 / rho
  std::vector<float> vx, vy, vz;  ///< no-slip ghost velocity (walls with no slip only)
  std::vector<float> mx, my, mz;  ///< velocity of a moving boundary (the hull only)
  /// Bytes held.
  std::size_t bytes() const;
};

}  // namespace shelter
