#include "scene/design_tsunami.h"

#include <algorithm>
#include <cmath>

namespace shelter {

ModelBore model_bore(const DesignTsunami& tsunami, const ModelScale& scale, double g) {
  ModelBore b;
  b.h2 = tsunami.depth_m / scale.lambda;
  b.u2 = tsunami.speed_mps / std::sqrt(scale.lambda);
  b.froude = b.u2 / std::sqrt(g * b.h2);
  b.column_h0 = b.h2 * (b.froude + 2) * (b.froude + 2) / 4;
  return b;
}

std::array<double, 2> ritter_flow(const RitterColumn& column, double x, double t, double g) {
  const double c0 = std::sqrt(g * column.h0);
  const double xi = std::clamp((x - column.gate_x) / std::max(t, 1e-12), -c0, 2 * c0);
  return {(2 * c0 - xi) * (2 * c0 - xi) / (9 * g), 2 * (c0 + xi) / 3};
}

RitterColumn ritter_column(double h, double u, double x, double t, double g) {
  const double f = u / std::sqrt(g * h);
  const double r = 2 * (f - 1) / (f + 2);  // xi / c0, in (-1, 2) for f in (0, inf)
  const double c0 = 3 * std::sqrt(g * h) / (2 - r);
  return {c0 * c0 / g, x - r * c0 * t};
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
  WaterColumn& c = s.fluid.columns.front();
  if (s.tsunami->column) {
    const auto [height, gate_x] = *s.tsunami->column;
    if (c.min[2] + height > s.domain.box.max[2])
      r.fail("/tsunami/column/height_m",
             "puts the column's top at z = " + number_text(c.min[2] + height) +
                 " m, above the domain's top at z = " + number_text(s.domain.box.max[2]) + " m");
    const double upstream_edge =
        s.shelter ? s.shelter->position[0] - 0.5 * s.shelter->hull.length : s.domain.box.max[0];
    if (!(gate_x > c.min[0]) || !(gate_x < upstream_edge))
      r.fail("/tsunami/column/gate_x_m",
             "must lie between the column's upstream face at x = " + number_text(c.min[0]) +
                 " m and " + (s.shelter ? "the hull's upstream end" : "the domain's end") +
                 " at x = " + number_text(upstream_edge) + " m (got " + number_text(gate_x) + ")");
    if (!r.ok()) return;
    c.max[2] = c.min[2] + height;
    c.max[0] = gate_x;
    return;
  }
  const ModelBore b = model_bore(*s.tsunami, *s.scale, s.fluid.gravity);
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
