#pragma once
/// The elastic mooring of the seed (Ardianti et al. 2017, §3.4): the lines of core/line_system.h
/// laid out by scene/mooring_layout.h, advanced inside the rigid body's solid sub-steps (it is a
/// BodyLoad, so its stiffest bond sets the sub-step, see rigid_body_6dof.h). Every sub-step the
/// fairleads follow the hull, the lines are stepped and their fairlead forces (and any element
/// pressing on the hull) act on the body; the anchor forces summed are the load the mooring puts on
/// the ground
/// (`support_x`, `support_y`). Series: `tension_i` at the fairlead and `anchor_tension_i` of each
/// line (N, the mean over the fluid step's sub-steps). Metrics: `tension_max`, `tension_max_i`,
/// `anchor_tension_max`, `lines_broken`, and when the line has a breaking load (Mooring::
/// breaking_load, or from its breaking strain) `line_breaking_load_N` and
/// `mooring_safety_factor`, the breaking load over the peak tension at a fairlead or an anchor:
/// the factor a line is sized by (API RP 2SK asks 1.67 of an intact line in a dynamic
/// analysis), the same at model and full scale under Froude similarity. A non-finite bond
/// force ends the run unstable.
#include <memory>
#include <optional>

#include "core/line_system.h"
#include "effects/body/body_load.h"
#include "effects/effect.h"
#include "scene/hull_geometry.h"
#include "scene/scene.h"

namespace shelter {

/// Mooring lines of bonded elements, coupled to the 6-DOF shelter.
class MooringEdem : public Effect, public BodyLoad {
 public:
  /// Lays out the lines at the shelter's initial pose.
  explicit MooringEdem(const Scene& scene);
  std::string name() const override { return "mooring_edem"; }
  std::vector<StageAccess> access() const override;
  void init(SimState& st) override;
  void run(Stage stage, SimState& st) override;
  void add_metrics(const SimState& st, std::map<std::string, double>& metrics) const override;
  void add_load(const RigidBody& body, double dt, Eigen::Vector3d& force, Eigen::Vector3d& torque,
                Eigen::Vector3d& ground) override;
  double stiffest_frequency(const RigidBody& body) const override;

  /// The lines (for the hydrodynamics and breaking effects, and for tests).
  LineSystem& lines() { return lines_; }
  /// The lines, read only.
  const LineSystem& lines() const { return lines_; }

 private:
  HullGeometry geometry_;
  Eigen::Vector3d cog_local_, gravity_;
  std::vector<Eigen::Vector3d> fairleads_;
  LineSystem lines_;
  std::vector<double> fairlead_sum_, anchor_sum_, tension_max_;
  std::optional<double> breaking_load_;  // N, when the line has one
  double anchor_max_ = 0;
  int substeps_ = 0;
};

}  // namespace shelter
