#include "scene/scene_estimate.h"

namespace shelter {

double estimate_particles(const Scene& s) {
  const double dp = s.resolution.dp;
  const auto& d = s.domain.box;
  double fluid = 0;
  for (const auto& c : s.fluid.columns)
    fluid += (c.max[0] - c.min[0]) * (c.max[1] - c.min[1]) * (c.max[2] - c.min[2]);
  if (s.fluid.still_water_depth)
    fluid += (d.max[0] - d.min[0]) * (d.max[1] - d.min[1]) * *s.fluid.still_water_depth;
  const double layers = boundary_layers(s);  // as the builder lays them
  double wall_area = 0;
  for (const auto& f : s.domain.walls) {
    const int a1 = (f.axis + 1) % 3, a2 = (f.axis + 2) % 3;
    wall_area +=
        (d.max[a1] - d.min[a1] + 2 * layers * dp) * (d.max[a2] - d.min[a2] + 2 * layers * dp);
  }
  for (const auto& o : s.obstacles) {
    const double lx = o.max[0] - o.min[0], ly = o.max[1] - o.min[1], lz = o.max[2] - o.min[2];
    wall_area += 2 * (lx * ly + ly * lz + lx * lz);
  }
  double body = 0;
  if (s.shelter) {
    const double db = body_spacing(s);
    const Hull& h = s.shelter->hull;
    body = h.length * h.breadth * h.height / (db * db * db);  // at most the whole hull
  }
  return fluid / (dp * dp * dp) + wall_area * layers / (dp * dp) + body;
}

}  // namespace shelter
