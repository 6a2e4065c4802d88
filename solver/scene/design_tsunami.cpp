#include "scene/design_tsunami.h"

#include <algorithm>
#include <cmath>

namespace shelter {

ModelBore model_bore(const DesignTsunami& tsunami, const ModelScale& scale, double g) {
  ModelBore b;
  b.h2 = tsunami.depth_m / scale.lambda;
  b.u2 = tsunami.speed_mps / std::sqrt(scale.lambda);
  b.froude = b.u2 / std::sqrt(g * b.h2);
  const double f = std::max(b.froude, 1.0);
  b.column_h0 = b.h2 * (f + 2) * (f + 2) / 4;
  return b;
}

void apply_design_tsunami(JsonReader& r, Scene& s) {
  if (!s.tsunami) return;
  if (!s.scale) {
    r.fail("/tsunami", "is at full scale: the scene must state its /scale (e.g. {\"lambda\": 50})");
    return;
  }
  if (s.fluid.columns.empty()) {
    r.fail("/tsunami",
           "sets the height of the first water column: the scene needs /fluid/columns/0 for its "
           "plan extent");
    return;
  }
  const ModelBore b = model_bore(*s.tsunami, *s.scale, s.fluid.gravity);
  WaterColumn& c = s.fluid.columns.front();
  if (c.min[2] + b.column_h0 > s.domain.box.max[2]) {
    r.fail("/tsunami/depth_m",
           "asks for a water column " + number_text(b.column_h0) +
               " m tall at 1:" + number_text(s.scale->lambda) + ", above the domain's top at z = " +
               number_text(s.domain.box.max[2]) + " m: a channel this tall cannot make it");
    return;
  }
  c.max[2] = c.min[2] + b.column_h0;
}

}  // namespace shelter
