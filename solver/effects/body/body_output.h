#pragma once
/// The shelter's series (fx fy fz mx my mz support_x support_y) and metrics: peak and mean
/// force over the impact window, their values normalised by rho g H2 A_front, the support
/// load, the capacity, the incident bore (h2, u2) at the `toe` gauge where the seed measures H2
/// (Ardianti et al. 2017, §4.1 and Fig. 11), the bore at the hull's edge (h2_local, u2_local at
/// the `front` gauge), the mean roll and pitch, and the design codes' loads from that bore with
/// the simulated peak's ratio to each (design_code_loads.h). Each sample of the loads is their
/// mean over the output interval. Definitions: docs/solver.md.
#include <optional>

#include "effects/effect.h"
#include "scene/design_tsunami.h"
#include "scene/hull_geometry.h"
#include "scene/scene.h"

namespace shelter {

/// Samples the body's loads and computes its metrics at the end.
class BodyOutput : public Effect {
 public:
  /// Reads the hull, its heading and the fluid density.
  explicit BodyOutput(const Scene& scene);
  std::string name() const override { return "body_output"; }
  std::vector<StageAccess> access() const override;
  void init(SimState& st) override;
  void run(Stage stage, SimState& st) override;
  void add_metrics(const SimState& st, std::map<std::string, double>& metrics) const override;

  /// Fraction of the peak force that opens the impact window.
  static constexpr double kWindowOpen = 0.1;
  /// Width (s) of the moving average through which peak loads are read.
  static constexpr double kFilterS = 0.01;
  /// Length (s) of the window before the impact starts over which H2 and U2 are averaged.
  static constexpr double kToeWindowS = kBoreWindowS;

 private:
  HullGeometry geometry_;
  Eigen::Vector3d impulse_ = Eigen::Vector3d::Zero();  // since the last sample (N s)
  Eigen::Vector3d moment_impulse_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d support_impulse_ = Eigen::Vector3d::Zero();
  double elapsed_ = 0;
  /// The hull's closed volume below z = depth, keel at z = 0 (m^3).
  double wet_volume(double depth) const;

  double heading_rad_, rho_g_, gravity_, dp_, dry_depth_;
  std::optional<ModelBore> target_;  // the design tsunami's bore, when the scene names one
  bool fixed_, fluid_;
};

}  // namespace shelter
