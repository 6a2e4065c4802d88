#pragma once
/// Newton-Euler rigid-body motion with a unit quaternion for orientation (no Euler angles, so
/// no gimbal lock): the state carries the centre of gravity X, its velocity V, the attitude q
/// and the angular momentum L (world frame); omega = R I_b^-1 R^T L. A step is symplectic
/// Euler for (V, X) and (L, q), with the rotation over the step taken at the midpoint angular
/// velocity (Baraff 2001, "Physically based modeling", rigid body dynamics, §4; the seed's
/// Eqs. 10-14 in quaternion form).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace shelter {

/// State and mass properties of one rigid body.
struct RigidBody {
  double mass = 1;  ///< kg
  Eigen::Matrix3d inertia_body =
      Eigen::Matrix3d::Identity();  ///< about the centre of gravity, body axes
  Eigen::Vector3d x{0, 0, 0};       ///< centre of gravity (world)
  Eigen::Vector3d v{0, 0, 0};       ///< its velocity
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< body-to-world attitude
  Eigen::Vector3d angular_momentum{0, 0, 0};              ///< L (world)
  Eigen::Vector3d acceleration{0, 0, 0};                  ///< dV/dt of the last step
  Eigen::Vector3d angular_acceleration{0, 0, 0};          ///< d omega/dt of the last step

  /// Body-to-world rotation matrix.
  Eigen::Matrix3d rotation() const { return q.toRotationMatrix(); }
  /// Angular velocity (world) for attitude `at`.
  Eigen::Vector3d omega(const Eigen::Quaterniond& at) const;
  /// Angular velocity (world) now.
  Eigen::Vector3d omega() const { return omega(q); }
  /// Advances by dt under total force f and torque t about the centre of gravity (world).
  void step(double dt, const Eigen::Vector3d& f, const Eigen::Vector3d& t);
  /// Velocity of a world point rigidly attached to the body.
  Eigen::Vector3d point_velocity(const Eigen::Vector3d& p) const {
    return point_velocity(p, omega());
  }
  /// The same, with the angular velocity `omega_now` already found (omega() costs a solve).
  Eigen::Vector3d point_velocity(const Eigen::Vector3d& p, const Eigen::Vector3d& omega_now) const;
  /// Roll, pitch, yaw (degrees; z-y-x convention), for reporting only.
  Eigen::Vector3d roll_pitch_yaw_deg() const;
};

/// The rotation exp(omega dt / 2) as a unit quaternion.
Eigen::Quaterniond rotation_increment(const Eigen::Vector3d& omega, double dt);

}  // namespace shelter
