#pragma once
/// The parametric hull as geometry: an inside test and a signed distance in the
/// body frame, and from them volume (capacity), centroid, frontal area, inertia and the
/// boundary particles. Body frame: x along the length (bow at -L/2), y across, z up from the
/// keel (z = 0 .. d).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "scene/scene.h"

namespace shelter {

/// Geometry of one hull.
class HullGeometry {
 public:
  /// Builds the side-profile polygon of the hull.
  explicit HullGeometry(const Hull& hull);

  /// x of the bow surface at height z (the hull spans [bow_x(z), stern_x(z)] along x).
  double bow_x(double z) const;
  /// x of the stern surface at height z.
  double stern_x(double z) const;
  /// True when the body-frame point is inside the hull.
  bool inside(const Eigen::Vector3d& p) const;
  /// Signed distance from a body-frame point to the hull surface (negative inside).
  double signed_distance(const Eigen::Vector3d& p) const;
  /// Outward unit normal at the surface point nearest to p (from the distance's gradient).
  Eigen::Vector3d normal(const Eigen::Vector3d& p) const;

  /// Enclosed volume (m^3), exact: B d [L - l_b (1 - q(n_b)) - l_s (1 - q(n_s))] with the
  /// superellipse quadrant fraction q(n) = Gamma(1 + 1/n)^2 / Gamma(1 + 2/n).
  double volume() const;
  /// Area of the largest cross-section normal to x (B x d): the frontal area when fully wetted.
  double frontal_area() const { return hull_.breadth * hull_.height; }
  /// Centroid in the body frame, by midpoint integration on a lattice of `n` cells along x.
  Eigen::Vector3d centroid(int n = 400) const;
  /// Inertia tensor about the centroid of a uniform solid of the given mass (body axes).
  Eigen::Matrix3d inertia(double mass, int n = 400) const;
  /// Points of a lattice of spacing `spacing` inside the hull and less than `depth` below its
  /// surface: the hull's boundary particles, in the body frame.
  std::vector<Eigen::Vector3d> boundary_points(double spacing, double depth) const;
  /// The hull parameters.
  const Hull& hull() const { return hull_; }

 private:
  double profile_distance(double x, double z) const;  // signed, in the x-z plane
  Hull hull_;
  std::vector<Eigen::Vector2d> profile_;  // closed side profile, counter-clockwise (x, z)
};

/// World pose of the hull (keel centre and heading).
struct HullPose {
  Eigen::Vector3d origin;    ///< world position of the keel centre (body frame origin)
  Eigen::Matrix3d rotation;  ///< body-to-world rotation
};

/// The initial pose of the scene's shelter.
HullPose initial_hull_pose(const Scene& scene);

}  // namespace shelter
