#pragma once
/// Velocity-Verlet time integration of the fluid with one force evaluation per step
/// (Verlet 1967; predictor form as in Monaghan 2005, Rep. Prog. Phys. 68, §9.1), and the
/// variable time step dt = CFL min(h / (c0 + v_max), sqrt(h / a_max)) with the viscous limit
/// 0.125 h^2 / nu (Morris, Fox & Zhu 1997, Eqs. 23-24), or the scene's expert `fixed_dt`.
#include <optional>

#include "effects/effect.h"
#include "effects/fluid/periodic_wrap.h"
#include "scene/scene.h"

namespace shelter {

/// Kick-drift before the force pass, correcting half-kick after it.
class TimeIntegrationVerlet : public Effect {
 public:
  /// Reads CFL and viscosity from the scene.
  explicit TimeIntegrationVerlet(const Scene& scene);
  std::string name() const override { return "time_integration_verlet"; }
  std::vector<StageAccess> access() const override;
  void init(SimState&) override { first_ = true; }
  void run(Stage stage, SimState& st) override;

  /// The stable time step for the current maxima of speed and acceleration.
  static double stable_dt(double h, double c0, double vmax, double amax, double cfl, double nu);

 private:
  void advance(SimState& st);
  void correct(SimState& st) const;
  void maxima(SimState& st) const;
  double cfl_, nu_, t_end_;
  std::optional<double> fixed_dt_;  // expert override of the stable step
  bool first_ = true;
  PeriodicWrap wrap_;
};

}  // namespace shelter
