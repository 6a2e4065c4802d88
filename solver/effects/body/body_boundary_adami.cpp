#include "effects/body/body_boundary_adami.h"

#include "effects/state_fields.h"
#include "effects/walls/wall_boundary_adami.h"

namespace shelter {

std::vector<StageAccess> BodyBoundaryAdami::access() const {
  using namespace field;
  StageAccess pre{kStagePreForce, {kBodyPos, kBodyMotion, kFluidGrid}, {kBodyP, kBodyRho}, {}};
  if (single_) {
    pre.reads.push_back(kFluidF32);
    pre.writes.push_back(kBodyF32);
  } else {
    pre.reads.insert(pre.reads.end(), {kFluidPos, kFluidP, kFluidRho});
  }
  return {pre};
}

void BodyBoundaryAdami::run(Stage, SimState& st) {
  if (!single_) return adami_boundary_pressure(st, st.body, false);
  load_boundary_geometry_f32(st, st.body, st.body_f32);  // the hull may have moved
  adami_boundary_pressure_f32(st, st.body, st.body_f32, false, build_);
}

}  // namespace shelter
