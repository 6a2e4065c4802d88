#include "effects/body/shelter_hull.h"

#include <algorithm>
#include <cmath>

#include "effects/fluid/outflow.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> ShelterHull::access() const {
  using namespace field;
  // Places the body particles and removes the fluid inside the hull.
  return {{kStageInit,
           {kFluidPos},
           {kBodyPos, kBodyMotion, kBodyP, kBodyRho, kBodyState},
           {kFluidOrder, kCounts}}};
}

ShelterHull::ShelterHull(const Scene& s)
    : geometry_(s.shelter->hull),
      pose_(initial_hull_pose(s)),
      spacing_(body_spacing(s)),
      fluid_dp_(s.resolution.dp),
      ghosts_(s.fluid.scheme == "wcsph" && s.resolution.hull_boundary == "first_order") {}

void ShelterHull::init(SimState& st) {
  st.body_origin = pose_.origin;
  st.body_rotation = pose_.rotation;
  st.body_cog = pose_.origin + pose_.rotation * geometry_.centroid();
  const auto local = geometry_.boundary_points(spacing_, st.kernel.support());
  WallParticles& b = st.body;
  b.pos.clear();
  for (const auto& p : local) b.pos.push_back(pose_.origin + pose_.rotation * p);
  // The mirror image of each particle across the nearest face (English et al. 2022, section 2).
  b.ghost.clear();
  if (ghosts_)
    for (const auto& p : local)
      b.ghost.push_back(2.0 * std::max(-geometry_.signed_distance(p), 0.0) * geometry_.normal(p));
  b.p.assign(b.pos.size(), 0.0);
  b.rho.assign(b.pos.size(), st.eos.rho0());
  b.motion.assign(b.pos.size(), Eigen::Vector3d::Zero());  // at rest until a 6-DOF effect moves it
  b.mass = st.eos.rho0() * spacing_ * spacing_ * spacing_;
  // No fluid inside the hull or closer than half a fluid spacing to it.
  std::vector<std::uint32_t> keep;
  const Eigen::Matrix3d to_body = pose_.rotation.transpose();
  remove_fluid_if(st.fluid, keep, [&](std::size_t i) {
    return geometry_.signed_distance(to_body * (st.fluid.pos[i] - pose_.origin)) < 0.5 * fluid_dp_;
  });
  st.initial_fluid = st.fluid.size();
  // The body does not move here: sort and bin it once.
  std::vector<std::uint32_t> order, cells, counts;
  CellGrid::sort_order(st.geometry, b.pos, order, cells, counts);
  permute_field(b.pos, order);
  if (!b.ghost.empty()) permute_field(b.ghost, order);
  st.body_grid.bin_sorted(st.geometry, b.pos);
}

}  // namespace shelter
