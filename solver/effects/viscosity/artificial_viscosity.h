#pragma once
/// Monaghan artificial viscosity (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, Eq. 4.1),
/// Pi_ab = -alpha c0 mu_ab / rho_ab for approaching pairs, mu_ab = h v_ab.r_ab / (r^2 + 0.01 h^2).
/// Evaluated in the WCSPH pair loop.
#include "effects/effect.h"

namespace shelter {

/// Contributes alpha to the fluid pair loop.
class ArtificialViscosity : public Effect {
 public:
  /// alpha: dimensionless coefficient (0.01-0.05 typical).
  explicit ArtificialViscosity(double alpha) : alpha_(alpha) {}
  std::string name() const override { return "artificial_viscosity"; }
  std::vector<StageAccess> access() const override { return {}; }
  void add_pair_terms(PairTerms& t) const override { t.alpha = alpha_; }
  std::vector<std::string> hosts() const override { return {"pressure_wcsph"}; }

 private:
  double alpha_;
};

}  // namespace shelter
