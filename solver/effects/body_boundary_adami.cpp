#include "effects/body_boundary_adami.h"

#include "effects/wall_boundary_adami.h"

namespace shelter {

void BodyBoundaryAdami::run(Stage, SimState& st) {
  if (!single_) return adami_boundary_pressure(st, st.body, false);
  load_boundary_geometry_f32(st, st.body, st.body_f32);  // the hull may have moved
  adami_boundary_pressure_f32(st, st.body, st.body_f32, false, build_);
}

}  // namespace shelter
