// Newton-Euler with a quaternion: torque-free motion, passage through 90 degrees of pitch,
// unit norm, free fall.
#include "core/rigid_body.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shelter {
namespace {

RigidBody asymmetric_body() {
  RigidBody b;
  b.mass = 2.0;
  b.inertia_body = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  return b;
}

TEST(RigidBody, TorqueFreeTumbleConservesMomentumEnergyAndNorm) {
  RigidBody b = asymmetric_body();
  // Spin near the intermediate axis: the body tumbles through every attitude.
  b.angular_momentum = b.rotation() * (b.inertia_body * Eigen::Vector3d(0.01, 2.0, 0.01));
  const Eigen::Vector3d l0 = b.angular_momentum;
  const double e0 = 0.5 * l0.dot(b.omega());
  double worst_norm = 0, worst_energy = 0, tumble = 0;
  for (int i = 0; i < 10000; ++i) {
    b.step(1e-3, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    tumble = std::max(tumble, std::abs((b.rotation().transpose() * b.angular_momentum).x()));
    worst_norm = std::max(worst_norm, std::abs(b.q.norm() - 1.0));
    worst_energy =
        std::max(worst_energy, std::abs(0.5 * b.angular_momentum.dot(b.omega()) / e0 - 1.0));
  }
  EXPECT_LT((b.angular_momentum - l0).norm() / l0.norm(), 1e-6);
  EXPECT_LT(worst_norm, 1e-12);
  EXPECT_LT(worst_energy, 1e-3);  // the attitude integration keeps the body on its energy ellipsoid
  // Body-frame angular momentum keeps its length while it wanders (it does: the tumble).
  const Eigen::Vector3d lb = b.rotation().transpose() * b.angular_momentum;
  EXPECT_NEAR(lb.norm(), l0.norm(), 1e-9 * l0.norm());
  EXPECT_GT(tumble, 0.3 * l0.norm());  // it really tumbled: L moved far from the body's y axis
}

TEST(RigidBody, PassesThroughNinetyDegreesOfPitchWithoutSingularity) {
  RigidBody b = asymmetric_body();
  const double rate = M_PI / 2;  // rad/s about the body (and world) y axis: 90 degrees in 1 s
  b.angular_momentum = Eigen::Vector3d(0, 2.0 * rate, 0);
  double max_pitch = 0;
  for (int i = 0; i < 1500; ++i) {
    b.step(1e-3, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    max_pitch = std::max(max_pitch, std::abs(b.roll_pitch_yaw_deg().y()));
    ASSERT_TRUE(std::isfinite(b.q.w() + b.q.vec().squaredNorm()));
  }
  EXPECT_GT(max_pitch, 89.9);
  // After 1.5 s the body has turned 135 degrees about y: its x axis points at (-cos 45, 0, sin
  // 45)...
  const Eigen::Vector3d ex = b.rotation().col(0);
  EXPECT_NEAR(ex.x(), std::cos(1.5 * rate), 1e-6);
  EXPECT_NEAR(ex.z(), -std::sin(1.5 * rate), 1e-6);
  EXPECT_NEAR(ex.y(), 0.0, 1e-12);
}

TEST(RigidBody, FreeFallFollowsGravity) {
  RigidBody b = asymmetric_body();
  const double dt = 1e-4, g = 9.81;
  for (int i = 0; i < 10000; ++i)
    b.step(dt, Eigen::Vector3d(0, 0, -g * b.mass), Eigen::Vector3d::Zero());
  EXPECT_NEAR(b.v.z(), -g * 1.0, 1e-9);
  EXPECT_NEAR(b.x.z(), -0.5 * g * 1.0, 1e-3 * 0.5 * g);  // symplectic Euler: O(dt) in position
  EXPECT_NEAR(b.acceleration.z(), -g, 1e-12);
}

}  // namespace
}  // namespace shelter
