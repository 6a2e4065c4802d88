#include "effects/body/body_ground_contact.h"

#include <cmath>

namespace shelter {

BodyGroundContact::BodyGroundContact(const Scene& s) : mu_(s.shelter->friction) {
  // Every wall face holds the hull, the floor first; a hull pushed against a side wall went
  // through it with a contact on the floor alone (docs/hard-cases.md, case 8).
  for (const Face& f : s.domain.walls) {
    const Plane p{f.axis, f.upper ? -1.0 : 1.0,
                  f.upper ? s.domain.box.max[f.axis] : s.domain.box.min[f.axis]};
    if (f.axis == 2 && !f.upper)
      walls_.insert(walls_.begin(), p);
    else
      walls_.push_back(p);
  }
  carries_support_ = s.shelter->support != Support::Moored;
  const HullGeometry g(s.shelter->hull);
  const Hull& h = s.shelter->hull;
  const Eigen::Vector3d c = g.centroid();
  // A 7 x 3 grid over the keel, from the bow's toe to the stern's heel, and the same over the
  // deck: a hull that capsizes lands on its deck or on the edges of its sides, which a keel-only
  // contact let fall through the floor (docs/hard-cases.md, case 3). Upright, only the keel
  // touches.
  const double x0 = g.bow_x(0), x1 = g.stern_x(0);
  for (const double z : {0.0, h.height}) {
    const double a = g.bow_x(z), b = g.stern_x(z);
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 3; ++j)
        points_.push_back(
            Eigen::Vector3d(a + (b - a) * i / 6.0, -0.5 * h.breadth + h.breadth * j / 2.0, z) - c);
  }
  shear_.assign(walls_.size() * points_.size(), Eigen::Vector3d::Zero());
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
  const Eigen::Vector3d omega = body.omega();  // once, not at every point in contact
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Plane& wall = walls_[w];
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // into the domain
    normal[wall.axis] = wall.sign;
    const bool floor = wall.axis == 2 && wall.sign > 0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      Eigen::Vector3d& shear = shear_[w * points_.size() + i];
      const Eigen::Vector3d arm = r * points_[i];
      const Eigen::Vector3d p = body.x + arm;
      const double depth = wall.sign * (wall.at - p[wall.axis]);
      if (depth <= 0) {
        shear.setZero();  // out of contact: the tangential spring lets go
        continue;
      }
      const Eigen::Vector3d v = body.point_velocity(p, omega);
      const double vn = v.dot(normal);
      const double fn = std::max(0.0, kn_ * depth - cn_ * vn);
      const Eigen::Vector3d vt = v - vn * normal;
      shear += dt * vt;
      Eigen::Vector3d ft = -kt_ * shear - ct_ * vt;
      const double limit = mu_ * fn;
      if (ft.norm() > limit) {  // sliding: Coulomb, and the spring holds only what friction allows
        ft *= limit / ft.norm();
        shear = -ft / kt_;
      }
      const Eigen::Vector3d f = fn * normal + ft;
      force += f;
      torque += arm.cross(f);
      if (carries_support_ && floor) ground -= f;  // the support load is what the ground carries
    }
  }
}

}  // namespace shelter
