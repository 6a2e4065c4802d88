#include "effects/output/front_tracking.h"

#include "core/sph_sampling.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> FrontTracking::access() const {
  using namespace field;
  return {{kStageInit, {}, {}, {kSeriesNames}},
          {kStagePostStep, {kFluidPos, kFluidGrid, kClock}, {}, {kSeriesRow}}};
}

void FrontTracking::run(Stage, SimState& st) {
  if (st.sample_now) st.pending_row.push_back(front_position(st, kMinNeighbours));
}

}  // namespace shelter
