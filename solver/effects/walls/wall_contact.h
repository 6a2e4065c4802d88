#pragma once
/// Kinematic no-penetration safeguard at walls, obstacles and the hull: a fluid particle closer
/// than a quarter spacing to a wall face or obstacle surface (from the geometry's signed distance,
/// no user-set normals) is put back at that distance and loses its velocity into the wall, the wall
/// condition u.n = 0 enforced on positions as in the wall collision of MPS (Koshizuka & Oka 1996,
/// Nucl. Sci. Eng. 123, 421). The Adami pressure keeps particles about half a spacing away, so this
/// acts only in violent corner impacts; corrections are counted. At the hull the momentum removed,
/// m (v - v_hull).n n summed over the particles moving into it, is the impulse the hull must
/// receive (Newton's third law): fluid_body_force adds it to the hull's load as impulse / dt, and
/// its share of the fluid's impulse on the hull is reported (BodyOutput:
/// hull_contact_impulse_ratio). That share is large at the bow of a struck hull (a third to a half
/// in the quick presets, docs/solver.md), so the Adami hull alone does not hold the water there;
/// with the share counted the total impulse hardly depends on this clearance (6.51 against 6.46 N s
/// at a quarter of dp and of dp_body, quick rectangle).
#include <optional>

#include "effects/effect.h"
#include "scene/hull_geometry.h"
#include "scene/scene.h"

namespace shelter {

/// Projects fluid particles out of the walls and obstacles.
class WallContact : public Effect {
 public:
  /// Reads wall faces and obstacles.
  explicit WallContact(const Scene& scene);
  std::string name() const override { return "wall_contact"; }
  std::vector<StageAccess> access() const override;
  void run(Stage stage, SimState& st) override;

 private:
  Box box_;
  std::vector<Face> walls_;
  std::vector<Box> obstacles_;
  std::optional<HullGeometry> hull_;  // the shelter, at the pose in SimState
  double clearance_;
  std::vector<Eigen::Vector3d> taken_;  // per fluid particle: momentum into the hull removed
};

}  // namespace shelter
