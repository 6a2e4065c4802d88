#pragma once
/// Places the shelter's hull in the scene: its boundary particles (dp_body lattice filling the
/// hull to the fluid kernel's support 2h below the surface), its pose, centre of
/// gravity and the removal of any fluid inside it or closer than half a spacing.
#include "effects/effect.h"
#include "scene/hull_geometry.h"
#include "scene/scene.h"

namespace shelter {

/// Builds the body particles once, at init.
class ShelterHull : public Effect {
 public:
  /// Reads hull, pose and spacing.
  explicit ShelterHull(const Scene& scene);
  std::string name() const override { return "shelter_hull"; }
  std::vector<StageAccess> access() const override;
  void init(SimState& st) override;

 private:
  HullGeometry geometry_;
  HullPose pose_;
  double spacing_, fluid_dp_;
  bool ghosts_;  // lay ghost offsets: only the first-order hull boundary reads them
};

}  // namespace shelter
