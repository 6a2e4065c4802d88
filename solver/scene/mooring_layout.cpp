#include "scene/mooring_layout.h"

#include <cmath>

#include "scene/hull_geometry.h"

namespace shelter {

std::vector<LineAnchorage> mooring_anchorages(const Scene& s) {
  const Mooring& m = *s.mooring;
  const HullPose pose = initial_hull_pose(s);
  std::vector<LineAnchorage> out;
  if (m.layout == "explicit") {
    for (const auto& l : m.lines) {
      const Eigen::Vector3d fb(l.fairlead[0], l.fairlead[1], l.fairlead[2]);
      out.push_back({fb, pose.origin + pose.rotation * fb,
                     Eigen::Vector3d(l.anchor[0], l.anchor[1], l.anchor[2])});
    }
    return out;
  }
  const HullGeometry g(s.shelter->hull);
  const double r = 0.5 * m.diameter, z = r, hb = 0.5 * s.shelter->hull.breadth;
  const double xb = g.bow_x(z), xs = g.stern_x(z), c = std::sqrt(0.5);
  struct Point {
    Eigen::Vector3d at, out;  // fairlead and outward direction in the body frame
  };
  std::vector<Point> points = {{{xb, -hb, z}, {-c, -c, 0}},
                               {{xb, hb, z}, {-c, c, 0}},
                               {{xs, -hb, z}, {c, -c, 0}},
                               {{xs, hb, z}, {c, c, 0}}};
  if (m.layout == "corners4+sides2") {
    points.push_back({{0.5 * (xb + xs), -hb, z}, {0, -1, 0}});
    points.push_back({{0.5 * (xb + xs), hb, z}, {0, 1, 0}});
  }
  const double chord = m.line_length * (1.0 - m.slack);
  const double floor = s.domain.box.min[2] + r;
  for (const Point& p : points) {
    const Eigen::Vector3d f = pose.origin + pose.rotation * p.at;
    const double dz = f.z() - floor;
    const double horizontal = std::sqrt(std::max(0.0, chord * chord - dz * dz));
    Eigen::Vector3d a = f + horizontal * (pose.rotation * p.out);
    a.z() = floor;
    out.push_back({p.at, f, a});
  }
  return out;
}

namespace {

/// Angle theta of a circular arc of length `length` over a chord `chord` < length:
/// chord / length = sin(theta / 2) / (theta / 2), by bisection on (0, 2 pi).
double arc_angle(double chord, double length) {
  double lo = 1e-9, hi = 2.0 * M_PI - 1e-9;
  const double target = chord / length;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (std::sin(0.5 * mid) / (0.5 * mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

std::vector<Eigen::Vector3d> initial_line_centres(const Eigen::Vector3d& anchor,
                                                  const Eigen::Vector3d& fairlead, double length,
                                                  int n) {
  std::vector<Eigen::Vector3d> c;
  const Eigen::Vector3d d = fairlead - anchor;
  const double chord = d.norm();
  if (chord >= length * (1.0 - 1e-9) || chord <= 0) {
    for (int k = 0; k < n; ++k) c.push_back(anchor + d * (static_cast<double>(k) / (n - 1)));
    return c;
  }
  // Slack: a circular arc in the plane of the chord and a horizontal normal to it.
  const Eigen::Vector3d axis = d / chord;
  Eigen::Vector3d side = axis.cross(Eigen::Vector3d::UnitZ());
  if (side.norm() < 1e-9) side = Eigen::Vector3d::UnitX();
  side.normalize();
  const double theta = arc_angle(chord, length), radius = length / theta;
  const Eigen::Vector3d mid = anchor + 0.5 * d;
  const Eigen::Vector3d centre = mid - side * radius * std::cos(0.5 * theta);
  for (int k = 0; k < n; ++k) {
    const double phi = -0.5 * theta + theta * k / (n - 1);  // from the anchor to the fairlead
    c.push_back(centre + radius * (std::cos(phi) * side + std::sin(phi) * axis));
  }
  c.front() = anchor;
  c.back() = fairlead;
  return c;
}

}  // namespace shelter
