#include "effects/body_ground_contact.h"

#include <cmath>

namespace shelter {

BodyGroundContact::BodyGroundContact(const Scene& s)
    : floor_(s.domain.box.min[2]), mu_(s.shelter->friction) {
  carries_support_ = s.shelter->support != Support::Moored;
  const HullGeometry g(s.shelter->hull);
  const Hull& h = s.shelter->hull;
  const Eigen::Vector3d c = g.centroid();
  // A 7 x 3 grid over the keel, from the bow's toe to the stern's heel, and the same over the
  // deck: a hull that capsizes lands on its deck or on the edges of its sides, which a keel-only
  // contact let fall through the floor (issue 14, hard case 3). Upright, only the keel touches.
  const double x0 = g.bow_x(0), x1 = g.stern_x(0);
  for (const double z : {0.0, h.height}) {
    const double a = g.bow_x(z), b = g.stern_x(z);
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 3; ++j)
        points_.push_back(
            Eigen::Vector3d(a + (b - a) * i / 6.0, -0.5 * h.breadth + h.breadth * j / 2.0, z) - c);
  }
  shear_.assign(points_.size(), Eigen::Vector3d::Zero());
  const double n = static_cast<double>(kKeelPoints);
  const GroundContact& pad = s.shelter->ground_contact;
  const double keel_area = std::abs(x1 - x0) * h.breadth;
  kn_ = pad.modulus * keel_area / pad.thickness / n;
  cn_ = 2.0 * pad.damping_ratio * std::sqrt(kn_ * s.shelter->mass / n);
  kt_ = kn_ / (2.0 * (1.0 + kPoisson));
  ct_ = cn_ / std::sqrt(2.0 * (1.0 + kPoisson));
}

double BodyGroundContact::stiffest_frequency(const RigidBody& body) const {
  // All points in contact; rocking about a keel edge is at most sqrt(3) times stiffer.
  return std::sqrt(3.0 * kn_ * kKeelPoints / body.mass);
}

void BodyGroundContact::add_load(const RigidBody& body, double dt, Eigen::Vector3d& force,
                                 Eigen::Vector3d& torque, Eigen::Vector3d& ground) {
  const Eigen::Matrix3d r = body.rotation();
  const Eigen::Vector3d up(0, 0, 1);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector3d arm = r * points_[i];
    const Eigen::Vector3d p = body.x + arm;
    const double depth = floor_ - p.z();
    if (depth <= 0) {
      shear_[i].setZero();  // out of contact: the tangential spring lets go
      continue;
    }
    const Eigen::Vector3d v = body.point_velocity(p);
    const double fn = std::max(0.0, kn_ * depth - cn_ * v.z());
    const Eigen::Vector3d vt = v - v.z() * up;
    shear_[i] += dt * vt;
    Eigen::Vector3d ft = -kt_ * shear_[i] - ct_ * vt;
    const double limit = mu_ * fn;
    if (ft.norm() > limit) {  // sliding: Coulomb, and the spring holds only what friction allows
      ft *= limit / ft.norm();
      shear_[i] = -ft / kt_;
    }
    const Eigen::Vector3d f = fn * up + ft;
    force += f;
    torque += arm.cross(f);
    if (carries_support_) ground -= f;
  }
}

}  // namespace shelter
