#include "effects/fluid/neighbour_grid.h"

#include "effects/fluid/outflow.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> NeighbourGrid::access() const {
  using namespace field;
  // Removes fluid outside the domain, then sorts what is left by cell and bins it; walls are
  // sorted and binned once, in init.
  return {
      {kStageInit, {kFluidPos, kFluidOrder}, {kFluidGrid}, {kFluidOrder, kWallPos}},
      {kStagePreForce, {kFluidPos, kFluidOrder}, {kFluidGrid}, {kFluidOrder, kCounts, kUnstable}}};
}

NeighbourGrid::NeighbourGrid(const Scene& s)
    : box_(s.domain.box), walls_(s.domain.walls), periodic_(s.domain.periodic),
      tolerance_(0.5 * s.resolution.dp) {}

void NeighbourGrid::init(SimState& st) {
  // Walls never move: sort and bin them once.
  CellGrid::sort_order(st.geometry, st.wall.pos, order_, cell_, counts_);
  permute_field(st.wall.pos, order_);
  st.wall_grid.bin_sorted(st.geometry, st.wall.pos);
  sort_fluid(st);
}

void NeighbourGrid::run(Stage, SimState& st) {
  const auto& pos = st.fluid.pos;
  std::size_t through_wall = 0;
  std::string wall_name, first;
  const std::size_t removed = remove_fluid_if(st.fluid, keep_, [&](std::size_t i) {
    bool outside = false;
    for (int a = 0; a < 3; ++a) {
      if (periodic_[a]) continue;
      for (bool upper : {false, true}) {
        const double depth = upper ? pos[i][a] - box_.max[a] : box_.min[a] - pos[i][a];
        if (depth <= 0) continue;
        bool wall = false;
        for (const auto& w : walls_) wall = wall || (w.axis == a && w.upper == upper);
        if (!wall) {
          outside = true;
        } else if (depth > tolerance_) {
          // Past the wall face by more than half a spacing: inside the wall layers.
          if (through_wall++ == 0) {
            wall_name = face_name(Face{a, upper});
            first = describe_fluid_particle(st.fluid, i);
          }
          return true;
        }
      }
    }
    return outside;
  });
  st.left_domain += removed - through_wall;
  st.leaked += through_wall;
  if (through_wall)
    st.fail(std::to_string(through_wall) + " fluid particle(s) crossed the wall " + wall_name +
            ": the position of " + first + " lies past its face");
  sort_fluid(st);
}

void NeighbourGrid::sort_fluid(SimState& st) {
  CellGrid::sort_order(st.geometry, st.fluid.pos, order_, cell_, counts_);
  st.fluid.permute(order_, order_.size(), st.threads);
  st.fluid_grid.bin_sorted(st.geometry, st.fluid.pos);
}

}  // namespace shelter
