#include "effects/output/probes.h"

#include "core/sph_sampling.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> Probes::access() const {
  using namespace field;
  StageAccess post{
      kStagePostStep,
      {kFluidPos, kFluidVel, kFluidRho, kFluidP, kFluidGrid, kWallPos, kWallRho, kClock},
      {},
      {kSeriesRow}};
  if (walls_) post.reads.push_back(kWallP);
  return {{kStageInit, {}, {}, {kSeriesNames}}, post};
}

Probes::Probes(const Scene& s)
    : probes_(s.probes),
      z_lo_(s.domain.box.min[2]),
      z_hi_(s.domain.box.max[2]),
      dz_(0.25 * s.resolution.dp),
      walls_(s.fluid.scheme != "isph") {}

void Probes::init(SimState& st) {
  for (const auto& p : probes_) {
    if (p.kind != ProbeKind::Velocity) st.series_names.push_back(p.name);
    if (p.kind == ProbeKind::Velocity || p.kind == ProbeKind::Bore)
      for (const char* c : {"_u", "_v", "_w"}) st.series_names.push_back(p.name + c);
  }
}

void Probes::run(Stage, SimState& st) {
  if (!st.sample_now) return;
  for (const auto& p : probes_) {
    const Eigen::Vector3d at(p.at[0], p.at[1], p.at[2]);
    switch (p.kind) {
      case ProbeKind::Elevation:
        st.pending_row.push_back(water_column_depth(st, at.x(), at.y(), z_lo_, z_hi_, dz_));
        break;
      case ProbeKind::Velocity: {
        const Eigen::Vector3d v = sample_velocity(st, at);
        st.pending_row.insert(st.pending_row.end(), {v.x(), v.y(), v.z()});
        break;
      }
      case ProbeKind::Pressure:
        st.pending_row.push_back(sample_pressure(st, at, walls_));
        break;
      case ProbeKind::Bore: {
        // Depth, and the velocity at 0.4 of the depth (about the depth-averaged velocity of a
        // logarithmic or uniform profile); zero velocity while the point is dry.
        const double depth = water_column_depth(st, at.x(), at.y(), z_lo_, z_hi_, dz_);
        const Eigen::Vector3d v =
            depth > 0 ? sample_velocity(st, Eigen::Vector3d(at.x(), at.y(), z_lo_ + 0.4 * depth))
                      : Eigen::Vector3d::Zero();
        st.pending_row.insert(st.pending_row.end(), {depth, v.x(), v.y(), v.z()});
        break;
      }
    }
  }
}

}  // namespace shelter
