#include "effects/walls/wall_contact.h"

#include "core/box_sdf.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> WallContact::access() const {
  using namespace field;
  StageAccess a{kStagePreForce, {}, {}, {kFluidPos, kFluidVel, kCounts}};
  if (hull_) {
    a.reads = {kBodyState};
    a.writes = {kBodyContact};
  }
  return {a};
}

WallContact::WallContact(const Scene& s)
    : box_(s.domain.box),
      walls_(s.domain.walls),
      obstacles_(s.obstacles),
      clearance_(0.25 * s.resolution.dp) {
  if (s.shelter) hull_.emplace(s.shelter->hull);
}

void WallContact::run(Stage, SimState& st) {
  FluidParticles& f = st.fluid;
  const long n = static_cast<long>(f.size());
  std::size_t corrected = 0;
  if (hull_) taken_.assign(f.size(), Eigen::Vector3d::Zero());
#pragma omp parallel for schedule(static) num_threads(st.threads) reduction(+ : corrected)
  for (long i = 0; i < n; ++i) {
    Eigen::Vector3d& x = f.pos[i];
    Eigen::Vector3d& v = f.vel[i];
    bool moved = false;
    for (const auto& w : walls_) {
      const int a = w.axis;
      const double face = w.upper ? box_.max[a] : box_.min[a];
      const double inward = w.upper ? -1.0 : 1.0;  // normal pointing into the fluid
      const double d = inward * (x[a] - face);
      // Only particles near the face, not ones already far through it (the leak check's).
      if (d < clearance_ && d > -clearance_ * 2.0) {
        x[a] = face + inward * clearance_;
        if (inward * v[a] < 0) v[a] = 0;
        moved = true;
      }
    }
    for (const auto& o : obstacles_) {
      Eigen::Vector3d normal;
      const double d = box_signed_distance(x, o, normal);
      if (d < clearance_) {
        x += (clearance_ - d) * normal;
        const double vn = v.dot(normal);
        if (vn < 0) v -= vn * normal;
        moved = true;
      }
    }
    if (hull_) {
      const Hull& h = hull_->hull();
      const Eigen::Vector3d xb = st.body_rotation.transpose() * (x - st.body_origin);
      const double reach = clearance_;
      if (std::abs(xb.x()) < 0.5 * h.length + reach && std::abs(xb.y()) < 0.5 * h.breadth + reach &&
          xb.z() > -reach && xb.z() < h.height + reach) {
        const double d = hull_->signed_distance(xb);
        if (d < clearance_) {
          const Eigen::Vector3d normal = st.body_rotation * hull_->normal(xb);
          x += (clearance_ - d) * normal;
          const Eigen::Vector3d v_hull = st.body_velocity + st.body_omega.cross(x - st.body_cog);
          const double vn = (v - v_hull).dot(normal);
          if (vn < 0) {
            v -= vn * normal;
            taken_[i] = f.mass * vn * normal;  // momentum into the hull, taken from the fluid
          }
          moved = true;
        }
      }
    }
    corrected += moved ? 1 : 0;
  }
  st.wall_contact_corrections += corrected;
  if (!hull_) return;
  // Summed in particle order, so the load does not depend on the thread count.
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (long i = 0; i < n; ++i)
    if (taken_[i].squaredNorm() > 0) {
      impulse += taken_[i];
      moment += (f.pos[i] - st.body_cog).cross(taken_[i]);
    }
  st.hull_contact_step_impulse = impulse;
  st.hull_contact_step_moment = moment;
  st.hull_contact_impulse += impulse;
}

}  // namespace shelter
