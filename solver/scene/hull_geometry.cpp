#include "scene/hull_geometry.h"

#include <algorithm>
#include <cmath>

namespace shelter {

namespace {

/// Fraction of its bounding rectangle that a superellipse quadrant fills.
double quadrant_fraction(double n) {
  return std::tgamma(1.0 + 1.0 / n) * std::tgamma(1.0 + 1.0 / n) / std::tgamma(1.0 + 2.0 / n);
}

/// Indent of a shaped end at height fraction w in [0, 1]: l (1 - (1 - w^n)^(1/n)).
double indent(const HullEnd& e, double L, double w) {
  if (e.length <= 0) return 0.0;
  w = std::clamp(w, 0.0, 1.0);
  return e.length * L * (1.0 - std::pow(1.0 - std::pow(w, e.exponent), 1.0 / e.exponent));
}

}  // namespace

HullGeometry::HullGeometry(const Hull& hull) : hull_(hull) {
  // Counter-clockwise in (x, z): keel from bow to stern, up the stern, top back to the bow,
  // down the bow. Curves sampled finely enough that the polygon is within 1e-6 L of them.
  const int n = 512;
  const double d = hull.height;
  auto end_points = [&](bool bow, bool upwards) {
    std::vector<Eigen::Vector2d> pts;
    const HullEnd& end = bow ? hull.bow : hull.stern;
    const int step = end.length > 0 ? 1 : n;  // a flat end is one vertical segment
    for (int i = 0; i <= n; i += step) {
      const double th = 0.5 * M_PI * (upwards ? i : n - i) / n;
      // Parametrise the superellipse by angle so that both ends are sampled densely.
      const double s = std::sin(th);
      const double w = std::pow(s * s, 1.0 / end.exponent);
      const double z = d * w;
      pts.emplace_back(bow ? bow_x(z) : stern_x(z), z);
    }
    return pts;
  };
  profile_.clear();
  profile_.emplace_back(bow_x(0), 0.0);
  for (const auto& p : end_points(false, true)) profile_.push_back(p);
  for (const auto& p : end_points(true, false)) profile_.push_back(p);
  // Remove repeated points (where the ends meet the keel and the deck).
  std::vector<Eigen::Vector2d> clean;
  for (const auto& p : profile_)
    if (clean.empty() || (p - clean.back()).norm() > 1e-12) clean.push_back(p);
  if ((clean.front() - clean.back()).norm() < 1e-12) clean.pop_back();
  profile_ = clean;
}

double HullGeometry::bow_x(double z) const {
  return -0.5 * hull_.length + indent(hull_.bow, hull_.length, z / hull_.height);
}

double HullGeometry::stern_x(double z) const {
  return 0.5 * hull_.length - indent(hull_.stern, hull_.length, z / hull_.height);
}

bool HullGeometry::inside(const Eigen::Vector3d& p) const {
  if (p.z() < 0 || p.z() > hull_.height || std::abs(p.y()) > 0.5 * hull_.breadth) return false;
  return p.x() >= bow_x(p.z()) && p.x() <= stern_x(p.z());
}

double HullGeometry::profile_distance(double x, double z) const {
  const Eigen::Vector2d q(x, z);
  double d2 = 1e300;
  bool in = false;
  const std::size_t m = profile_.size();
  for (std::size_t i = 0, j = m - 1; i < m; j = i++) {
    const Eigen::Vector2d& a = profile_[j];
    const Eigen::Vector2d& b = profile_[i];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    d2 = std::min(d2, (q - a - t * ab).squaredNorm());
    if ((a.y() > z) != (b.y() > z) && x < a.x() + (z - a.y()) * ab.x() / ab.y()) in = !in;
  }
  return in ? -std::sqrt(d2) : std::sqrt(d2);
}

double HullGeometry::signed_distance(const Eigen::Vector3d& p) const {
  // Extrusion of the side profile along y, capped at |y| = B/2.
  const double dp = profile_distance(p.x(), p.z());
  const double dy = std::abs(p.y()) - 0.5 * hull_.breadth;
  const double outside = std::hypot(std::max(dp, 0.0), std::max(dy, 0.0));
  return std::min(std::max(dp, dy), 0.0) + outside;
}

Eigen::Vector3d HullGeometry::normal(const Eigen::Vector3d& p) const {
  const double e = 1e-6 * hull_.length;
  Eigen::Vector3d g;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d hi = p, lo = p;
    hi[a] += e;
    lo[a] -= e;
    g[a] = signed_distance(hi) - signed_distance(lo);
  }
  const double norm = g.norm();
  return norm > 0 ? Eigen::Vector3d(g / norm) : Eigen::Vector3d(0, 0, 1);
}

double HullGeometry::volume() const {
  const double L = hull_.length;
  return hull_.breadth * hull_.height *
         (L - hull_.bow.length * L * (1.0 - quadrant_fraction(hull_.bow.exponent)) -
          hull_.stern.length * L * (1.0 - quadrant_fraction(hull_.stern.exponent)));
}

Eigen::Vector3d HullGeometry::centroid(int n) const {
  // The section at height z spans [bow_x, stern_x] x [-B/2, B/2]: integrate in z exactly per
  // strip, so only z needs the lattice.
  double vol = 0;
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  const double dz = hull_.height / n;
  for (int k = 0; k < n; ++k) {
    const double z = (k + 0.5) * dz;
    const double x0 = bow_x(z), x1 = stern_x(z);
    const double a = (x1 - x0) * hull_.breadth * dz;
    vol += a;
    m += a * Eigen::Vector3d(0.5 * (x0 + x1), 0.0, z);
  }
  return m / vol;
}

Eigen::Matrix3d HullGeometry::inertia(double mass, int n) const {
  const Eigen::Vector3d c = centroid(n);
  const double B = hull_.breadth, dz = hull_.height / n;
  double vol = 0;
  double sxx = 0, syy = 0, szz = 0, sxz = 0;  // second moments about the centroid
  for (int k = 0; k < n; ++k) {
    const double z = (k + 0.5) * dz - c.z();
    const double x0 = bow_x((k + 0.5) * dz) - c.x(), x1 = stern_x((k + 0.5) * dz) - c.x();
    const double len = x1 - x0;
    const double a = len * B * dz;
    vol += a;
    sxx += B * dz * (x1 * x1 * x1 - x0 * x0 * x0) / 3.0;
    syy += a * B * B / 12.0;
    szz += a * (z * z + dz * dz / 12.0);
    sxz += B * dz * 0.5 * (x1 * x1 - x0 * x0) * z;
  }
  const double rho = mass / vol;
  Eigen::Matrix3d I;
  I << rho * (syy + szz), 0, -rho * sxz, 0, rho * (sxx + szz), 0, -rho * sxz, 0, rho * (sxx + syy);
  return I;
}

std::vector<Eigen::Vector3d> HullGeometry::boundary_points(double spacing, double depth) const {
  std::vector<Eigen::Vector3d> pts;
  const int nx = std::max(1, static_cast<int>(std::lround(hull_.length / spacing)));
  const int ny = std::max(1, static_cast<int>(std::lround(hull_.breadth / spacing)));
  const int nz = std::max(1, static_cast<int>(std::lround(hull_.height / spacing)));
  const double sx = hull_.length / nx, sy = hull_.breadth / ny, sz = hull_.height / nz;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Eigen::Vector3d p(-0.5 * hull_.length + (i + 0.5) * sx, -0.5 * hull_.breadth + (j + 0.5) * sy,
                                (k + 0.5) * sz);
        if (!inside(p)) continue;
        if (signed_distance(p) > -depth) pts.push_back(p);
      }
  // Where the lattice leaves the surface uncovered (thin wedges at a sloped bow's toe), add
  // particles on the surface itself: walk the side profile at `spacing` for every lattice y.
  auto lattice_near = [&](const Eigen::Vector3d& q) {
    const double fx = (q.x() + 0.5 * hull_.length) / sx - 0.5, fz = q.z() / sz - 0.5;
    const double fy = (q.y() + 0.5 * hull_.breadth) / sy - 0.5;
    for (int di = 0; di <= 1; ++di)
      for (int dj = 0; dj <= 1; ++dj)
        for (int dk = 0; dk <= 1; ++dk) {
          const int i = static_cast<int>(std::floor(fx)) + di, j = static_cast<int>(std::floor(fy)) + dj;
          const int k = static_cast<int>(std::floor(fz)) + dk;
          if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) continue;
          const Eigen::Vector3d node(-0.5 * hull_.length + (i + 0.5) * sx,
                                     -0.5 * hull_.breadth + (j + 0.5) * sy, (k + 0.5) * sz);
          if (inside(node) && (node - q).norm() <= spacing) return true;
        }
    return false;
  };
  const std::size_t m = profile_.size();
  for (std::size_t e = 0; e < m; ++e) {
    const Eigen::Vector2d a = profile_[e], b = profile_[(e + 1) % m];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int t = 0; t < steps; ++t) {
      const Eigen::Vector2d q2 = a + (b - a) * (static_cast<double>(t) / steps);
      for (int j = 0; j < ny; ++j) {
        const Eigen::Vector3d q(q2.x(), -0.5 * hull_.breadth + (j + 0.5) * sy, q2.y());
        if (!lattice_near(q)) pts.push_back(q);
      }
    }
  }
  return pts;
}

HullPose initial_hull_pose(const Scene& s) {
  const Shelter& sh = *s.shelter;
  HullPose pose;
  pose.origin = Eigen::Vector3d(sh.position[0], sh.position[1], s.domain.box.min[2] + sh.elevation);
  pose.rotation = Eigen::AngleAxisd(sh.heading_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

}  // namespace shelter
