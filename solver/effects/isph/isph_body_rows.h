#pragma once
/// The moving hull's new velocity as six unknowns of the isph pressure Poisson equation: a
/// monolithic fluid-body coupling, free of the added-mass instability of the explicit
/// (staggered) coupling of a light body with an incompressible fluid (Causin, Gerbeau & Nobile
/// 2005, Comput. Methods Appl. Mech. Engrg. 194, 4506, §4: the staggered scheme is unstable
/// whatever the step once the added mass exceeds the body's). The unknowns are the corrections
/// dV, dOmega to the velocity the rigid body reached under the fluid load it held over the step
/// (F_held, T_held; gravity, contact and mooring already in it):
///  - each hull particle's row (Adami et al. 2012, Eq. 27 as pressure_isph writes it) takes the
///    wall velocity v_w = v_w,pred + dV + dOmega x arm, so its left-hand side gains
///    rho0 / dt (s . dV + (arm x s) . dOmega), s = sum_f W_wf r_wf, r_wf = x_w - x_f;
///  - six rows state Newton-Euler over the step, M dV / dt = F(p) + F_contact - F_held and
///    I dOmega / dt = T(p) + T_contact - T_held, where F(p) = sum_b sum_f m_f m_b (p_f + p_b) /
///    (rho_f rho_b) grad_f W_fb is the linear function of the pressures that fluid_body_force
///    sums (the seed's Eq. 9; the clipping of negative pressures aside), T(p) its moment about
///    the centre of gravity, and F_contact the wall_contact safeguard's momentum this step over dt.
/// The six rows are scaled so that a pressure error dp on the hull weighs as much in them as in
/// a hull particle's row (the diagonal preconditioner is blind to row scaling, the residual's
/// norm is not). The rigid body applies the correction with the force fluid_body_force sums
/// from the solved pressure (rigid_body_6dof, correct stage), so body and fluid see one load.
#include <Eigen/Core>
#include <vector>

#include "core/sim_state.h"
#include "core/sparse_rows.h"
#include "effects/isph/coupled_body.h"

namespace shelter {

/// The body's rows and columns of the Poisson system for one step.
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
