#include "effects/keel_uplift.h"

#include <algorithm>

#include "core/sph_sampling.h"

namespace shelter {

KeelUplift::KeelUplift(const Scene& s)
    : geometry_(s.shelter->hull),
      cog_local_(geometry_.centroid()),
      floor_(s.domain.box.min[2]),
      dp_(s.resolution.dp),
      h_(smoothing_length(s)),
      rho_g_(s.fluid.density * s.fluid.gravity),
      x_bow_(geometry_.bow_x(0)),
      x_stern_(geometry_.stern_x(0)),
      z_top_(s.domain.box.max[2]) {}

void KeelUplift::run(Stage, SimState& st) {
  const Eigen::Matrix3d& r = st.body_rotation;
  const Eigen::Vector3d& origin = st.body_origin;
  const double hb = 0.5 * geometry_.hull().breadth;
  // The gap under the lowest keel corner decides how much of the keel SPH cannot reach.
  double gap = 1e300;
  for (double x : {x_bow_, x_stern_})
    for (double y : {-hb, hb}) gap = std::min(gap, (origin + r * Eigen::Vector3d(x, y, 0)).z() - floor_);
  const double share = std::clamp(1.0 - gap / dp_, 0.0, 1.0);
  if (share <= 0) return;
  // Water level a kernel support beyond each end of the keel, averaged across the breadth.
  auto level = [&](double x) {
    double sum = 0;
    for (double y : {-hb, 0.0, hb}) {
      const Eigen::Vector3d p = origin + r * Eigen::Vector3d(x, y, 0);
      sum += surface_elevation(st, p.x(), p.y(), floor_, z_top_, 0.25 * dp_);
    }
    return sum / 3.0;
  };
  const double eta_bow = level(x_bow_ - 2.0 * h_), eta_stern = level(x_stern_ + 2.0 * h_);
  if (eta_bow <= floor_ && eta_stern <= floor_) return;
  const double strip = (x_stern_ - x_bow_) / kStrips;
  const Eigen::Vector3d up = r.col(2);
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int k = 0; k < kStrips; ++k) {
    const double x = x_bow_ + (k + 0.5) * strip;
    const double eta = eta_bow + (eta_stern - eta_bow) * (x - x_bow_) / (x_stern_ - x_bow_);
    const Eigen::Vector3d at = origin + r * Eigen::Vector3d(x, 0, 0);
    const double p = rho_g_ * std::max(0.0, eta - at.z());
    const Eigen::Vector3d f = share * p * strip * 2.0 * hb * up;
    force += f;
    moment += (at - st.body_cog).cross(f);
  }
  st.body_force += force;
  st.body_moment += moment;
}

}  // namespace shelter
