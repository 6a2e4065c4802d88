#pragma once
/// Uplift under a grounded keel: water seeps under a hull resting on a bed, so the keel feels
/// the pressure of the water at its edges, sampled from the SPH field; under isph from the
/// fluid particles alone (derivation and the choices behind it: docs/solver.md, "Derivations").
#include "effects/effect.h"
#include "scene/hull_geometry.h"
#include "scene/scene.h"

namespace shelter {

/// Seepage pressure under a keel that sits on or just above the floor: the uplift pressure of
/// hydraulic structures on a bed (USBR, Design of Small Dams, 3rd ed. 1987, §9.9), the SPH
/// pressure sampled a kernel support beyond the keel's ends and sides, taken down to keel
/// level hydrostatically and interpolated along the keel; it fades out as the gap opens to dp.
class KeelUplift : public Effect {
 public:
  /// Reads the hull, the floor, dp and h.
  explicit KeelUplift(const Scene& scene);
  std::string name() const override { return "keel_uplift"; }
  std::vector<StageAccess> access() const override;
  void run(Stage stage, SimState& st) override;

  /// Strips along the keel over which the pressure is integrated.
  static constexpr int kStrips = 24;

 private:
  HullGeometry geometry_;
  Eigen::Vector3d cog_local_;
  double floor_, dp_, h_, rho_g_, x_bow_, x_stern_;
  bool walls_;  // sample the walls' pressure too (wcsph)
};

}  // namespace shelter
