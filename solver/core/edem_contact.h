#pragma once
/// The "element" spring-dashpot of EDEM between two touching spheres (seed §3.4, Fig. 4 left):
/// acts in compression only, with Coulomb friction. Normal law after Hertz: the seed's Eq. 17
/// writes the normal stiffness in incremental form, k_n = [ (3/4) d_i d_j / (d_i + d_j)
/// (E / (1 - nu^2))^2 e_n ]^(1/3), which is the tangent of the Hertz force
/// F = (4/3) E* sqrt(R*) delta^(3/2), k_n = 2 E* sqrt(R* delta) (Johnson, Contact Mechanics,
/// 1985, Eq. 4.22-4.23); here the force is evaluated in closed form from the overlap, which is the
/// same law without the lag of one step. Tangential stiffness k_s = k_n / (2 (1 + nu)) (Eq. 18),
/// normal damping c_n = 2 zeta sqrt(m* k_n) (Eq. 19 with a damping ratio zeta; zeta = 1 is the
/// seed's critical value), tangential damping c_s = c_n / sqrt(2 (1 + nu)) (Eq. 20). With c_n
/// following k_n(delta) the restitution depends on zeta only, not on the impact speed (Tsuji,
/// Tanaka & Ishida 1992, Powder Technology 71, 239-250).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace shelter {

/// Material constants of one contact pair.
struct ContactLaw {
  double e_star = 0;        ///< effective modulus E* (Pa)
  double r_star = 0;        ///< effective radius R* (m)
  double poisson = 0.3;     ///< Poisson ratio nu (for Eqs. 18 and 20)
  double damping_ratio = 0; ///< zeta
  double friction = 0.5;    ///< Coulomb coefficient mu

  /// Tangent normal stiffness at overlap delta, 2 E* sqrt(R* delta) (N/m).
  double stiffness(double delta) const { return 2.0 * e_star * std::sqrt(r_star * std::max(delta, 0.0)); }
  /// Elastic Hertz force at overlap delta, (4/3) E* sqrt(R*) delta^1.5 (N).
  double elastic_force(double delta) const {
    const double d = std::max(delta, 0.0);
    return 4.0 / 3.0 * e_star * std::sqrt(r_star) * d * std::sqrt(d);
  }
};

/// Two equal spheres of one material: E* = E / (2 (1 - nu^2)), R* = r / 2.
inline ContactLaw sphere_sphere_law(double radius, double e, double nu, double zeta, double mu) {
  return {e / (2.0 * (1.0 - nu * nu)), 0.5 * radius, nu, zeta, mu};
}

/// A sphere against a rigid plane or hull: E* = E / (1 - nu^2), R* = r.
inline ContactLaw sphere_rigid_law(double radius, double e, double nu, double zeta, double mu) {
  return {e / (1.0 - nu * nu), radius, nu, zeta, mu};
}

/// Force on sphere a from b at overlap `delta` > 0, with the unit normal `n` pointing from b to
/// a and `vrel` the velocity of a's contact point relative to b's. `shear` is the pair's
/// tangential spring displacement, updated over `dt`; `m_star` the reduced mass. The normal
/// part is returned in `fn` (>= 0).
inline Eigen::Vector3d contact_force(const ContactLaw& law, double delta, const Eigen::Vector3d& n,
                                     const Eigen::Vector3d& vrel, double m_star, Eigen::Vector3d& shear,
                                     double dt, double& fn) {
  const double kn = law.stiffness(delta);
  const double cn = 2.0 * law.damping_ratio * std::sqrt(m_star * kn);
  const double vn = vrel.dot(n);
  fn = std::max(0.0, law.elastic_force(delta) - cn * vn);  // compression only
  const Eigen::Vector3d vt = vrel - vn * n;
  const double stored = shear.norm();
  shear -= shear.dot(n) * n;  // keep the spring in the current tangent plane, at its length
  if (const double now = shear.norm(); now > 0) shear *= stored / now;
  shear += dt * vt;
  const double ks = kn / (2.0 * (1.0 + law.poisson));
  const double cs = cn / std::sqrt(2.0 * (1.0 + law.poisson));
  Eigen::Vector3d ft = -ks * shear - cs * vt;
  const double limit = law.friction * fn;
  if (ft.norm() > limit) {  // sliding: Coulomb, and the spring keeps only what friction holds
    ft *= limit / ft.norm();
    shear = ks > 0 ? Eigen::Vector3d(-ft / ks) : Eigen::Vector3d::Zero();
  }
  return fn * n + ft;
}

}  // namespace shelter
