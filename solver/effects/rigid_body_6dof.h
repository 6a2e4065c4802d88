#pragma once
/// The free shelter's 6-DOF motion (core/rigid_body.h) and its coupling with the fluid.
/// Step order, once per fluid step:
///  1. advance: with the fluid force and moment of the last force pass held fixed, integrate
///     the body over the fluid step in solid sub-steps, asking every BodyLoad (ground contact,
///     later mooring lines) for its force at each sub-step; the sub-step is 0.2 / omega of the
///     stiffest load, so a stiffer spring gets smaller steps, never a fixed count;
///  2. pre_force: move the body particles with the body (position, velocity, acceleration),
///     re-sort them by cell; body_boundary_adami then sets their pressure with that acceleration;
///  3. force: the fluid pass sees the moving hull; fluid_body_force sums the new load.
/// A body whose centre leaves the domain, or a non-finite state, ends the run unstable.
#include <vector>

#include "core/rigid_body.h"
#include "effects/body_load.h"
#include "effects/effect.h"
#include "scene/scene.h"

namespace shelter {

/// Newton-Euler integration of the shelter with solid sub-steps.
class RigidBody6dof : public Effect {
 public:
  /// Mass properties from the hull (uniform solid of the given mass).
  explicit RigidBody6dof(const Scene& scene);
  std::string name() const override { return "rigid_body_6dof"; }
  unsigned stages() const override { return kStageAdvance | kStagePreForce | kStagePostStep; }
  void connect(const std::vector<Effect*>& all) override;
  void init(SimState& st) override;
  void run(Stage stage, SimState& st) override;
  void add_metrics(const SimState& st, std::map<std::string, double>& metrics) const override;

  /// Sub-steps taken so far.
  long substeps() const { return substeps_; }

 private:
  void advance(SimState& st);
  void move_particles(SimState& st);
  RigidBody body_;
  Eigen::Vector3d cog_local_;  // centre of gravity in the keel frame
  Eigen::Vector3d gravity_;
  Eigen::Vector3d applied_force_;  // steady external load (scene /shelter/applied_force)
  std::vector<BodyLoad*> loads_;
  Box domain_;
  double t_end_;
  bool fluid_;
  long substeps_ = 0;
  double a_max_[3] = {0, 0, 0};
  double angle_max_[3] = {0, 0, 0};
  std::vector<std::uint32_t> order_, cells_, counts_;
};

}  // namespace shelter
