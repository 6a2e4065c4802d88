#pragma once
/// The moving hull's new velocity as six unknowns of the isph pressure Poisson equation: a
/// monolithic fluid-body coupling (derivation of its rows: docs/solver.md, "Derivations").
#include <Eigen/Core>
#include <vector>

#include "core/sim_state.h"
#include "core/sparse_rows.h"
#include "effects/isph/coupled_body.h"

namespace shelter {

/// The body's rows and columns of the Poisson system for one step: the corrections dV, dOmega
/// of the body's velocity as unknowns, its hull rows Adami et al. (2012) Eq. 27 with the moving
/// wall's velocity, six Newton-Euler rows over the step with the force of the seed's Eq. 9.
/// Monolithic, since the staggered coupling of a light body with an incompressible fluid is
/// unstable once the added mass exceeds the body's (Causin, Gerbeau & Nobile 2005, Comput.
/// Methods Appl. Mech. Engrg. 194, 4506, §4).
class IsphBodyRows {
 public:
  /// Unknowns the body adds: dV (3) then dOmega (3).
  static constexpr int kUnknowns = 6;

  /// Builds F(p) and T(p) as coefficients of the unknown pressures (columns below `first`, the
  /// number of particle unknowns) and their known part (free-surface fluid), and the scales.
  /// Returns false when no hull particle has fluid near it (then the body stays uncoupled).
  bool prepare(const SimState& st, const BodyCoupling& body, const std::vector<int>& row_fluid,
               const std::vector<int>& row_body, const std::vector<double>& p_surface, double dt,
               int first);
  /// Adds the velocity columns of one hull particle's row: c (s . dV + (arm x s) . dOmega).
  void add_hull_columns(const Eigen::Vector3d& arm, const Eigen::Vector3d& s, double c,
                        RowEntries& e) const;
  /// Fills row k (0..5) of the body's Newton-Euler equations.
  void row(int k, RowEntries& e, double& rhs) const;
  /// Column of the first body unknown.
  int first() const { return first_; }

 private:
  int first_ = 0;
  double dt_ = 0, mass_ = 0, scale_force_ = 1, scale_moment_ = 1;
  Eigen::Matrix3d inertia_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs_force_{0, 0, 0}, rhs_moment_{0, 0, 0};
  std::vector<int> slot_;                 // column -> index into the lists below, -1 = none
  std::vector<int> cols_;                 // pressure columns with a coefficient
  std::vector<Eigen::Vector3d> cf_, ct_;  // d F / d p_col and d T / d p_col
};

}  // namespace shelter
