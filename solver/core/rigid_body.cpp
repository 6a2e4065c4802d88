#include "core/rigid_body.h"

#include <cmath>

namespace shelter {

Eigen::Quaterniond rotation_increment(const Eigen::Vector3d& omega, double dt) {
  const double angle = omega.norm() * dt;
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega / omega.norm()));
}

Eigen::Vector3d RigidBody::omega(const Eigen::Quaterniond& at) const {
  const Eigen::Matrix3d r = at.toRotationMatrix();
  return r * inertia_body.ldlt().solve(r.transpose() * angular_momentum);
}

Eigen::Vector3d RigidBody::point_velocity(const Eigen::Vector3d& p,
                                          const Eigen::Vector3d& omega_now) const {
  return v + omega_now.cross(p - x);
}

void RigidBody::step(double dt, const Eigen::Vector3d& f, const Eigen::Vector3d& t) {
  const Eigen::Vector3d omega0 = omega();
  acceleration = f / mass;
  v += dt * acceleration;
  x += dt * v;
  angular_momentum += dt * t;
  // Rotate over the step at the angular velocity of the half-step attitude.
  const Eigen::Quaterniond half = (rotation_increment(omega(q), 0.5 * dt) * q).normalized();
  q = (rotation_increment(omega(half), dt) * q).normalized();
  angular_acceleration = (omega() - omega0) / dt;
}

Eigen::Vector3d RigidBody::roll_pitch_yaw_deg() const {
  const Eigen::Matrix3d r = rotation();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw) * (180.0 / M_PI);
}

}  // namespace shelter
