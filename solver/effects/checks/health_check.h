#pragma once
/// Per-step health checks: finite positions, densities inside a physical band
/// (a weakly compressible fluid stays within a few percent of rho0), and no growth of the
/// fluid's mechanical energy beyond what it had at the start (gravity is the only source).
#include "effects/effect.h"
#include "scene/scene.h"

namespace shelter {

/// Ends the run `unstable` with a reason when a check fails.
class HealthCheck : public Effect {
 public:
  /// Reads the datum for potential energy from the scene.
  explicit HealthCheck(const Scene& scene) : z0_(scene.domain.box.min[2]) {}
  std::string name() const override { return "health_check"; }
  std::vector<StageAccess> access() const override;
  void init(SimState& st) override { st.initial_energy = energy(st, z0_); }
  void run(Stage stage, SimState& st) override;

  /// Kinetic plus potential energy of the fluid (J), potential measured from z0.
  static double energy(const SimState& st, double z0);
  /// Densities outside [kRhoLow, kRhoHigh] x rho0 mean the solution has broken down.
  static constexpr double kRhoLow = 0.5, kRhoHigh = 1.5;
  /// Allowed relative growth of mechanical energy.
  static constexpr double kEnergyGrowth = 0.1;

 private:
  double z0_;
};

}  // namespace shelter
