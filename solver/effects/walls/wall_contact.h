#pragma once
/// Kinematic no-penetration safeguard at walls, obstacles and the hull (what it removes at the
/// hull and how much: docs/solver.md, "Derivations").
#include <optional>

#include "effects/effect.h"
#include "scene/hull_geometry.h"
#include "scene/scene.h"

namespace shelter {

/// Projects fluid particles out of the walls, obstacles and the hull: one closer than a quarter
/// spacing to a surface (from the geometry's signed distance) is put back at that distance and
/// loses its velocity into it, u.n = 0 on positions as in the wall collision of MPS (Koshizuka &
/// Oka 1996, Nucl. Sci. Eng. 123, 421). The momentum removed at the hull, m (v - v_hull).n n, is
/// the hull's by Newton's third law: fluid_body_force adds it to the load.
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
