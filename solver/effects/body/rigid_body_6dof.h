#pragma once
/// The free shelter's 6-DOF motion (core/rigid_body.h) and its coupling with the fluid, once per
/// fluid step: advance in solid sub-steps under the held fluid load, move the body particles,
/// and under isph correct the velocity with the solved load (step order: docs/solver.md,
/// "Derivations"). A body whose centre leaves the domain, or a non-finite state, ends the run
/// unstable. Series ax, ay, az are the mean accelerations over each output interval; the metrics
/// `*_max_g` read them through a zero-phase low-pass at kAccelCutoffHz (SAE J211-1).
#include <vector>

#include "core/rigid_body.h"
#include "effects/body/body_load.h"
#include "effects/effect.h"
#include "effects/isph/coupled_body.h"
#include "scene/scene.h"

namespace shelter {

/// Newton-Euler integration of the shelter with solid sub-steps of 0.2 / omega of the stiffest
/// BodyLoad, the fluid force and moment of the last force pass held over the step.
class RigidBody6dof : public Effect, public CoupledBody {
 public:
  /// Mass properties from the hull (uniform solid of the given mass).
  explicit RigidBody6dof(const Scene& scene);
  std::string name() const override { return "rigid_body_6dof"; }
  std::vector<StageAccess> access() const override;
  void connect(const std::vector<Effect*>& all) override;
  void init(SimState& st) override;
  void run(Stage stage, SimState& st) override;
  void add_metrics(const SimState& st, std::map<std::string, double>& metrics) const override;
  const BodyCoupling& coupling() const override { return coupling_; }

  /// Low-pass cut-off (Hz, model scale) through which `*_max_g` are read: 1.8 Hz at full
  /// scale for the seed's 1/30 and 1.0 Hz for 1/100 (Froude: f scales as 1 / sqrt(scale)),
  /// the band of whole-body motion that ship motion criteria limit.
  static constexpr double kAccelCutoffHz = 10.0;  // metric suffixes _5hz, _20hz follow from it

  /// Sub-steps taken so far.
  long substeps() const { return substeps_; }

 private:
  void advance(SimState& st);
  void move_particles(SimState& st);
  void correct(SimState& st);
  RigidBody body_;
  Eigen::Vector3d cog_local_;  // centre of gravity in the keel frame
  Eigen::Vector3d gravity_;
  Eigen::Vector3d applied_force_;  // steady external load (scene /shelter/applied_force)
  std::vector<BodyLoad*> loads_;
  Box domain_;
  double t_end_;
  bool fluid_;
  bool implicit_;  // isph: the Poisson solve takes the velocity, the correct stage applies it
  BodyCoupling coupling_;
  long substeps_ = 0;
  double a_max_[3] = {0, 0, 0};
  double angle_max_[3] = {0, 0, 0};
  Eigen::Vector3d v_sampled_ = Eigen::Vector3d::Zero();  // velocity at the last sample
  double t_sampled_ = 0;
  std::vector<std::uint32_t> order_, cells_, counts_;
};

}  // namespace shelter
