#pragma once
/// Time integration of the isph scheme: symplectic Euler in drift-kick order, the form of the
/// projection step of Cummins & Rudman (1999), J. Comput. Phys. 152, 584, §3 and Lind et al.
/// (2012), J. Comput. Phys. 231, 1499, §2.2: x(n+1) = x(n) + dt v(n), then pressure_isph
/// solves at x(n+1) and v(n+1) = v(n) + dt a. The step has no sound speed in it (the seed's
/// reason for the scheme): dt = CFL min(h / v_max, sqrt(h / max(a_max, g))) with the viscous limit
/// 0.125 h^2 / nu (Morris, Fox & Zhu 1997, Eqs. 23-24), or the scene's expert `fixed_dt`.
#include <array>
#include <optional>

#include "effects/effect.h"
#include "effects/fluid/periodic_wrap.h"
#include "scene/scene.h"

namespace shelter {

/// Drift before the Poisson solve, kick after it.
class TimeIntegrationIsph : public Effect {
 public:
  /// Reads CFL, viscosity and the periodic axes from the scene.
  explicit TimeIntegrationIsph(const Scene& scene);
  std::string name() const override { return "time_integration_isph"; }
  std::vector<StageAccess> access() const override;
  void init(SimState&) override { first_ = true; }
  void run(Stage stage, SimState& st) override;

  /// The step for the current maxima of speed and acceleration (no sound speed).
  static double stable_dt(double h, double vmax, double amax, double g, double cfl, double nu);

 private:
  double cfl_, nu_, t_end_;
  std::optional<double> fixed_dt_;
  bool first_ = true;
  PeriodicWrap wrap_;
};

}  // namespace shelter
