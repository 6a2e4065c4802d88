#include "run/scene_builder.h"

#include <algorithm>
#include <cmath>

#include "core/box_sdf.h"

namespace shelter {

namespace {

bool in_box(const Eigen::Vector3d& p, const Box& b) {
  for (int a = 0; a < 3; ++a)
    if (p[a] < b.min[a] || p[a] >= b.max[a]) return false;
  return true;
}

/// Signed distance from p to the box surface (< 0 inside).
double box_distance(const Eigen::Vector3d& p, const Box& b) {
  Eigen::Vector3d normal;
  return box_signed_distance(p, b, normal);
}

bool is_wall(const Scene& s, int axis, bool upper) {
  for (const auto& f : s.domain.walls)
    if (f.axis == axis && f.upper == upper) return true;
  return false;
}

bool is_outflow(const Scene& s, int axis, bool upper) {
  for (const auto& f : s.domain.outflow)
    if (f.axis == axis && f.upper == upper) return true;
  return false;
}

}  // namespace

double sound_speed(const Scene& s) {
  if (s.fluid.sound_speed) return *s.fluid.sound_speed;
  double hmax = s.fluid.still_water_depth.value_or(0.0);
  double vmax = 0;  // a column thrown at a speed sets the expected flow speed as well
  for (const auto& c : s.fluid.columns) {
    hmax = std::max(hmax, c.max[2] - s.domain.box.min[2]);
    vmax = std::max(vmax, std::sqrt(c.velocity[0] * c.velocity[0] + c.velocity[1] * c.velocity[1] +
                                    c.velocity[2] * c.velocity[2]));
  }
  const double g = std::max(s.fluid.gravity, 1e-12);
  // c0 = 10 times the largest expected speed keeps density variations near 1% (Monaghan 1994).
  return std::max(10.0 * std::max(std::sqrt(2.0 * g * hmax), vmax), 1e-6);
}

void build_particles(const Scene& s, SimState& st) {
  const Box& d = s.domain.box;
  const double dp = s.resolution.dp;
  const int layers = boundary_layers(s);
  Eigen::Vector3d spacing(dp, dp, dp);
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) {
    const double len = d.max[a] - d.min[a];
    n[a] = std::max(1, static_cast<int>(std::lround(len / dp)));
    if (s.domain.periodic[a])
      spacing[a] = len / n[a];
    else
      n[a] = static_cast<int>(std::floor(len / dp + 1e-9));
  }
  st.spacing = spacing;

  // Fluid on the global lattice d.min + (i + 1/2) spacing, inside any column or the still-water
  // layer, outside obstacles and at least half a spacing away from them.
  const double rho0 = s.fluid.density;
  st.fluid.mass = rho0 * spacing.x() * spacing.y() * spacing.z();
  std::vector<Eigen::Vector3d> fluid;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Eigen::Vector3d p(d.min[0] + (i + 0.5) * spacing.x(),
                                d.min[1] + (j + 0.5) * spacing.y(),
                                d.min[2] + (k + 0.5) * spacing.z());
        bool wet = s.fluid.still_water_depth && p.z() < d.min[2] + *s.fluid.still_water_depth;
        for (const auto& c : s.fluid.columns) wet = wet || in_box(p, c);
        if (!wet) continue;
        bool blocked = false;
        for (const auto& o : s.obstacles)
          blocked = blocked || box_distance(p, o) < 0.5 * dp - 1e-12;
        for (int a = 0; a < 3 && !blocked; ++a)
          if (!s.domain.periodic[a] && d.max[a] - p[a] < 0.5 * dp - 1e-12) blocked = true;
        if (!blocked) fluid.push_back(p);
      }

  // Hydrostatic initial density under each particle's own water column top.
  double top = d.min[2] + s.fluid.still_water_depth.value_or(0.0);
  for (const auto& c : s.fluid.columns) top = std::max(top, c.max[2]);
  st.fluid.resize(fluid.size());
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    double local_top = s.fluid.still_water_depth ? d.min[2] + *s.fluid.still_water_depth : -1e300;
    for (const auto& c : s.fluid.columns)
      if (in_box(fluid[i], c)) local_top = std::max(local_top, c.max[2]);
    const double depth = std::max(0.0, local_top - fluid[i].z());
    st.fluid.pos[i] = fluid[i];
    st.fluid.rho[i] = st.eos.density(rho0 * s.fluid.gravity * depth);
    for (const auto& c : s.fluid.columns)
      if (in_box(fluid[i], c)) {
        st.fluid.vel[i] = Eigen::Vector3d(c.velocity[0], c.velocity[1], c.velocity[2]);
        break;
      }
  }
  st.initial_fluid = fluid.size();

  // Walls: lattice points outside the domain box, within `layers` spacings of a wall face, kept
  // when every face they lie beyond is a wall (this fills edges and corners).
  std::vector<Eigen::Vector3d> wall;
  std::array<int, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    lo[a] = s.domain.periodic[a] ? 0 : -layers;
    hi[a] = s.domain.periodic[a] ? n[a] : n[a] + layers;
  }
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j)
      for (int i = lo[0]; i < hi[0]; ++i) {
        const int idx[3] = {i, j, k};
        // A wall point lies beyond at least one wall face and beyond no open face; beyond an
        // outflow face the walls that meet it continue, so fluid leaving keeps its bed.
        bool beyond_wall = false, allowed = true;
        Eigen::Vector3d p;
        for (int a = 0; a < 3; ++a) {
          bool upper = false;
          if (idx[a] < 0) {
            p[a] = d.min[a] + (idx[a] + 0.5) * spacing[a];
          } else if (idx[a] >= n[a]) {
            p[a] = d.max[a] + (idx[a] - n[a] + 0.5) * spacing[a];  // laid from the upper face out
            upper = true;
          } else {
            p[a] = d.min[a] + (idx[a] + 0.5) * spacing[a];
            continue;
          }
          if (is_wall(s, a, upper))
            beyond_wall = true;
          else if (!is_outflow(s, a, upper))
            allowed = false;
        }
        const bool outside = beyond_wall;
        if (outside && allowed) wall.push_back(p);
      }
  // Obstacles: their own lattice from the box corner, only the shell that fluid can see.
  for (const auto& o : s.obstacles) {
    std::array<int, 3> m{};
    for (int a = 0; a < 3; ++a)
      m[a] = std::max(1, static_cast<int>(std::lround((o.max[a] - o.min[a]) / dp)));
    for (int k = 0; k < m[2]; ++k)
      for (int j = 0; j < m[1]; ++j)
        for (int i = 0; i < m[0]; ++i) {
          const Eigen::Vector3d p(o.min[0] + (i + 0.5) * (o.max[0] - o.min[0]) / m[0],
                                  o.min[1] + (j + 0.5) * (o.max[1] - o.min[1]) / m[1],
                                  o.min[2] + (k + 0.5) * (o.max[2] - o.min[2]) / m[2]);
          if (-box_distance(p, o) < layers * dp) wall.push_back(p);
        }
  }
  st.wall.pos = std::move(wall);
  st.wall.pos.shrink_to_fit();  // pushed one by one: give back the growth slack
  st.wall.p.assign(st.wall.pos.size(), 0.0);
  st.wall.rho.assign(st.wall.pos.size(), rho0);
  st.wall.mass = st.fluid.mass;

  // One grid for fluid and walls, covering the domain and the wall layers.
  Eigen::Vector3d glo, ghi;
  for (int a = 0; a < 3; ++a) {
    const double pad = s.domain.periodic[a] ? 0.0 : (layers + 1) * dp;
    glo[a] = d.min[a] - pad;
    ghi[a] = d.max[a] + pad;
  }
  // Cells of half the support: a search visits 125 cells of h^3 rather than 27 of 8 h^3, 1.7x
  // fewer candidates for the same neighbours. Periodic axes need 5 cells for that, else 3 of 2h.
  int reach = 2;
  for (int a = 0; a < 3; ++a)
    if (s.domain.periodic[a] && (ghi[a] - glo[a]) < 5.0 * st.kernel.h()) reach = 1;
  st.geometry = GridGeometry::covering(glo, ghi, st.kernel.support(), s.domain.periodic, reach);
}

}  // namespace shelter
