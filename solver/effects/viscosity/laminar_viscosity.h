#pragma once
/// Laminar viscosity of Lo & Shao (2002), Appl. Ocean Res. 24, Eq. 8 (the Morris, Fox & Zhu
/// 1997 operator): d v_a/dt += sum_b m_b 4 nu r_ab.grad_a W_ab / ((rho_a + rho_b)(r^2 + eta^2)) v_ab.
/// Evaluated in the pair loop of the fluid scheme: pressure_wcsph (pressure_isph may host it).
#include "effects/effect.h"

namespace shelter {

/// Contributes the kinematic viscosity nu to the fluid pair loop.
class LaminarViscosity : public Effect {
 public:
  /// nu: kinematic viscosity (m^2/s).
  explicit LaminarViscosity(double nu) : nu_(nu) {}
  std::string name() const override { return "laminar_viscosity"; }
  std::vector<StageAccess> access() const override { return {}; }
  void add_pair_terms(PairTerms& t) const override { t.nu = nu_; }
  std::vector<std::string> hosts() const override { return {"pressure_wcsph", "pressure_isph"}; }

 private:
  double nu_;
};

}  // namespace shelter
