#include "effects/body/keel_uplift.h"

#include <algorithm>

#include "core/sph_sampling.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> KeelUplift::access() const {
  using namespace field;
  // Samples the SPH pressure of fluid (and walls, under wcsph) beside the keel; adds to the
  // step's load.
  StageAccess force{
      kStageForce, {kBodyState, kFluidPos, kFluidP, kFluidRho, kFluidGrid}, {}, {kBodyForce}};
  if (walls_) force.reads.insert(force.reads.end(), {kWallPos, kWallP, kWallRho});
  return {force};
}

KeelUplift::KeelUplift(const Scene& s)
    : geometry_(s.shelter->hull),
      cog_local_(geometry_.centroid()),
      floor_(s.domain.box.min[2]),
      dp_(s.resolution.dp),
      h_(smoothing_length(s)),
      rho_g_(s.fluid.density * s.fluid.gravity),
      x_bow_(geometry_.bow_x(0)),
      x_stern_(geometry_.stern_x(0)),
      walls_(s.fluid.scheme != "isph") {}

void KeelUplift::run(Stage, SimState& st) {
  const Eigen::Matrix3d& r = st.body_rotation;
  const Eigen::Vector3d& origin = st.body_origin;
  const double hb = 0.5 * geometry_.hull().breadth;
  // The gap under the lowest keel corner decides how much of the keel SPH cannot reach.
  double gap = 1e300;
  for (double x : {x_bow_, x_stern_})
    for (double y : {-hb, hb})
      gap = std::min(gap, (origin + r * Eigen::Vector3d(x, y, 0)).z() - floor_);
  const double share = std::clamp(1.0 - gap / dp_, 0.0, 1.0);
  if (share <= 0) return;
  // The water's pressure at keel level a kernel support beyond the keel's edges (SPH sampled
  // just above the floor and taken down to the keel hydrostatically): beyond the bow and the
  // stern (three points across each), and beside the long sides (bow end, middle, stern end).
  const double z_sample = floor_ + 0.5 * dp_, reach = 2.0 * h_;
  auto pressure_at = [&](double x, double y) {
    Eigen::Vector3d p = origin + r * Eigen::Vector3d(x, y, 0);
    const double z_keel = p.z();
    p.z() = z_sample;
    return std::max(0.0, sample_pressure(st, p, walls_) + rho_g_ * (z_sample - z_keel));
  };
  auto across = [&](double x) {
    return (pressure_at(x, -hb) + pressure_at(x, 0.0) + pressure_at(x, hb)) / 3.0;
  };
  const double p_bow = across(x_bow_ - reach), p_stern = across(x_stern_ + reach);
  const double x_mid = 0.5 * (x_bow_ + x_stern_);
  double side[3];
  const double xs[3] = {x_bow_, x_mid, x_stern_};
  for (int k = 0; k < 3; ++k)
    side[k] = 0.5 * (pressure_at(xs[k], -hb - reach) + pressure_at(xs[k], hb + reach));
  if (p_bow <= 0 && p_stern <= 0 && side[0] + side[1] + side[2] <= 0) return;
  const double strip = (x_stern_ - x_bow_) / kStrips;
  const Eigen::Vector3d up = r.col(2);
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int k = 0; k < kStrips; ++k) {
    const double x = x_bow_ + (k + 0.5) * strip;
    const double f_end = (x - x_bow_) / (x_stern_ - x_bow_);
    const double along = p_bow + (p_stern - p_bow) * f_end;
    const double beside = x < x_mid
                              ? side[0] + (side[1] - side[0]) * (x - x_bow_) / (x_mid - x_bow_)
                              : side[1] + (side[2] - side[1]) * (x - x_mid) / (x_stern_ - x_mid);
    const double p = 0.5 * (along + beside);  // the keel's pressure: its ends and its sides
    const Eigen::Vector3d at = origin + r * Eigen::Vector3d(x, 0, 0);
    const Eigen::Vector3d f = share * p * strip * 2.0 * hb * up;
    force += f;
    moment += (at - st.body_cog).cross(f);
  }
  st.body_force += force;
  st.body_moment += moment;
}

}  // namespace shelter
