#pragma once
/// Buoyancy and drag on the mooring's elements from the water around them: after
/// each fluid step it samples, at every element, the kernel-smoothed fluid fraction (the wetted
/// fraction, clamped to [0, 1]) and the Shepard-normalised SPH velocity (core/sph_sampling.h);
/// the lines then apply buoyancy rho V g and the Morison drag 0.5 rho C_d A |u - v| (u - v)
/// (Morison et al. 1950, J. Petroleum Technology 2, 149-154; the inertia term is left out) in
/// their sub-steps. The lines do not act back on the water: their volume is under a thousandth of
/// a fluid particle's neighbourhood. Built only when the scene is moored and has fluid.
#include "effects/effect.h"
#include "effects/mooring/mooring_edem.h"

namespace shelter {

/// Fluid sampling for the mooring's elements.
class MooringHydrodynamics : public Effect {
 public:
  /// Reads the water density and the drag coefficient.
  explicit MooringHydrodynamics(const Scene& scene)
      : density_(scene.fluid.density), drag_(scene.mooring->drag_coefficient) {}
  std::string name() const override { return "mooring_hydrodynamics"; }
  std::vector<StageAccess> access() const override;
  void connect(const std::vector<Effect*>& all) override;
  void run(Stage stage, SimState& st) override;

 private:
  double density_, drag_;
  LineSystem* lines_ = nullptr;
};

}  // namespace shelter
