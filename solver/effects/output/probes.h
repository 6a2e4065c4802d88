#pragma once
/// Gauges named in the scene: elevation (kernel-smoothed fluid fraction along the vertical),
/// velocity and pressure (Shepard-normalised SPH interpolation), and bore gauges (depth and the
/// velocity at 0.4 of the depth). See core/sph_sampling.h.
#include "effects/effect.h"
#include "scene/scene.h"

namespace shelter {

/// Samples every probe of the scene into the series.
class Probes : public Effect {
 public:
  /// Copies the probes and the vertical range of the domain.
  explicit Probes(const Scene& scene);
  std::string name() const override { return "probes"; }
  std::vector<StageAccess> access() const override;
  void init(SimState& st) override;
  void run(Stage stage, SimState& st) override;

 private:
  std::vector<Probe> probes_;
  double z_lo_, z_hi_, dz_;
  bool walls_;  // pressure probes read the wall particles' pressure too (not under isph)
};

}  // namespace shelter
