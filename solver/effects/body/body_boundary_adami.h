#pragma once
/// The hull as a boundary for the fluid: Adami, Hu & Adams (2012) Eq. 27 on the body
/// particles (as for walls, wall_boundary_adami.h), and the body's pair terms in the fluid
/// loop. The fluid slides freely along the hull (the seed's free-slip condition).
/// In single precision the sums run in float (core/float_passes.h), as for walls.
#include "core/float_passes.h"
#include "effects/effect.h"

namespace shelter {

/// Sets the pressure of the body particles each step.
class BodyBoundaryAdami : public Effect {
 public:
  /// single: float sums.
  explicit BodyBoundaryAdami(bool single) : single_(single), build_(best_float_build()) {}
  std::string name() const override { return "body_boundary_adami"; }
  std::vector<StageAccess> access() const override;
  void add_pair_terms(PairTerms& t) const override { t.body = true; }
  void run(Stage stage, SimState& st) override;

 private:
  bool single_;
  FloatBuild build_;
};

}  // namespace shelter
