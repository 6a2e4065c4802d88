#pragma once
/// delta-SPH density diffusion (Molteni & Colagrossi 2009, Comput. Phys. Commun. 180, Eq. 8)
/// in the dynamic form of Fourtakas, Dominguez, Vacondio & Rogers (2019), Comput. Fluids 190,
/// Eq. 14, which leaves the hydrostatic density gradient alone, or with the renormalised
/// gradient correction of Antuono, Colagrossi, Marrone & Molteni (2010), Comput. Phys. Commun.
/// 181, Eqs. 5-6, which leaves every linear density field alone, the rise towards a struck face
/// included. Evaluated in the WCSPH pair loop (pressure_wcsph).
#include "effects/effect.h"

namespace shelter {

/// Contributes delta to the fluid pair loop.
class DensityDiffusion : public Effect {
 public:
  /// delta: diffusion coefficient (0.1 recommended); renormalised: Antuono's correction.
  DensityDiffusion(double delta, bool renormalised) : delta_(delta), renormalised_(renormalised) {}
  std::string name() const override { return "density_diffusion"; }
  std::vector<StageAccess> access() const override { return {}; }
  void add_pair_terms(PairTerms& t) const override {
    t.delta = delta_;
    t.renormalised = renormalised_;
  }
  std::vector<std::string> hosts() const override { return {"pressure_wcsph"}; }

 private:
  double delta_;
  bool renormalised_;
};

}  // namespace shelter
