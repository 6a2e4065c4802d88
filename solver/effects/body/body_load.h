#pragma once
/// Loads on a rigid body that the 6-DOF integrator asks for at every solid sub-step (ground
/// contact, mooring lines). The coupling order is written down once, in
/// rigid_body_6dof.h.
#include <Eigen/Core>

#include "core/rigid_body.h"

namespace shelter {

/// A source of force and torque on the body, evaluated at the body's current state.
class BodyLoad {
 public:
  virtual ~BodyLoad() = default;
  /// Adds force and torque (about the centre of gravity) and the part carried by the ground.
  virtual void add_load(const RigidBody& body, double dt, Eigen::Vector3d& force,
                        Eigen::Vector3d& torque, Eigen::Vector3d& ground) = 0;
  /// Angular frequency of the stiffest spring this load puts on the body (for the sub-step).
  virtual double stiffest_frequency(const RigidBody& body) const = 0;
};

}  // namespace shelter
