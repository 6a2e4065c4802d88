#include "effects/fluid/outflow.h"

#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> Outflow::access() const {
  using namespace field;
  return {{kStagePreForce, {kFluidPos}, {}, {kFluidOrder, kCounts}}};
}

Outflow::Outflow(const Scene& s) : faces_(s.domain.outflow), box_(s.domain.box) {}

void Outflow::run(Stage, SimState& st) {
  const auto& pos = st.fluid.pos;
  st.removed_by_outflow += remove_fluid_if(st.fluid, keep_, [&](std::size_t i) {
    for (const auto& f : faces_) {
      const double x = pos[i][f.axis];
      if (f.upper ? x > box_.max[f.axis] : x < box_.min[f.axis]) return true;
    }
    return false;
  });
}

}  // namespace shelter
