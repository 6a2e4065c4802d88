#pragma once
/// Uplift under a grounded keel. A shelter resting on the ground has no resolved gap under its
/// keel for SPH particles to enter, so without this the water around it could never float it
/// off. The contact of a hull on a bed is not watertight: water seeps under it and its pressure
/// acts on the keel as the hydrostatic pressure of the water around it (the uplift pressure of
/// hydraulic structures on a bed, e.g. USBR, Design of Small Dams, 3rd ed. 1987, §9.9: the
/// pressure under the structure follows the water pressure at its edges). So, every fluid step,
/// the SPH pressure (core/sph_sampling.h, fluid and walls, as a pressure sensor) is sampled just
/// above the floor a kernel support beyond the bow and the stern ends of the keel (three points
/// across each) and beside its long sides (at the bow end, the middle and the stern end), taken
/// down to keel level hydrostatically; along the keel the pressure is the mean of the linear
/// interpolation between the ends and the piecewise-linear one along the sides, and it acts on
/// the flat keel footprint with its moment about the centre of gravity. The samples carry the
/// bore's dynamic pressure as well as the hydrostatic one, as the water seeping in from the edges
/// does. Once the keel rises the SPH fluid fills the gap; the uplift fades out linearly as the gap
/// opens from 0 to one fluid spacing dp, where particles fit under it. Built for a free or
/// moored shelter in fluid on a floor; it adds to the fluid force and moment of the step.
/// Under the isph scheme the samples are of the fluid particles alone: there a wall particle's
/// pressure is the unknown of its Neumann row, which carries the impulse rho0 (v*_f - v_w) . r / dt
/// of water running along the floor at a bore's tip (3-9 kPa at the bow's foot of the moored quick
/// rectangle, against 0-1.7 kPa of WCSPH's Adami pressure there), an impulse that does not seep
/// under a keel; taken into the uplift it threw the hull 0.19 m up at the bore's arrival.
#include "effects/effect.h"
#include "scene/hull_geometry.h"
#include "scene/scene.h"

namespace shelter {

/// Seepage pressure under a keel that sits on or just above the floor.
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
