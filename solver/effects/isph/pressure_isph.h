#pragma once
/// Incompressible SPH by projection, the seed's own scheme (Ardianti et al. 2017, §3.1,
/// Eqs. 1-3; Cummins & Rudman 1999, J. Comput. Phys. 152, 584, the divergence-free form; the
/// operators of Shao & Lo 2003, Adv. Water Resour. 26, 787, Eqs. 12-16). Each step, at the
/// positions the integrator has just drifted to:
///  1. predict without pressure: v* = v + dt (g + nu lap v) (Morris et al. 1997 viscosity);
///  2. solve the pressure Poisson equation lap p / rho0 = div v* / dt (seed Eq. 3), with
///     lap p_a = sum_b 2 V_b (p_a - p_b) r_ab . grad_a W_ab / (r_ab^2 + eta^2) and
///     div v*_a = -sum_b V_b (v*_a - v*_b) . grad_a W_ab over the fluid; free-surface particles
///     (core/free_surface.h) get a given pressure (Dirichlet): zero at the surface, which lies
///     half a spacing beyond the outer particles' centres, so p_s = rho0 (dp/2) (a_s - g) . n
///     with n the outward normal (-sum_b V_b grad_a W_ab normalised) and a_s the particle's
///     last acceleration (rho0 g dp/2 in still water, 0 in free fall; our form of the
///     hydrostatic relation Adami Eq. 27 uses, never below 0); the boundary particles (walls and
///     hull, the same ones WCSPH uses) are unknowns of the Laplacian whose rows are Adami et
///     al. (2012) Eq. 27 with the acceleration that stops the fluid at the wall,
///     p_w sum_f W_wf - sum_f p_f W_wf = rho0 sum_f W_wf (v*_f - v_w) / dt . r_wf: the Neumann
///     condition dp/dn = rho0 (v* - v_w) . n / dt of the projection (no flow through a wall at
///     the end of the step), which is Adami's rho0 (g - a_w) . n for fluid at rest; the hull
///     force (seed Eq. 9, fluid_body_force) is then computed as in WCSPH;
///  3. the acceleration a = g + nu lap v - sum_b m_b (p_a + p_b) / rho0^2 grad_a W_ab, which the
///     integrator applies (v = v* - dt grad p / rho0).
/// The system is assembled in compressed rows and solved with BiCGSTAB and a diagonal
/// preconditioner, warm-started from the last pressure; iterations and residual are sampled in
/// the series (ppe_iterations, ppe_residual) and summarised in the numerics. The density stays
/// rho0; there is no equation of state, no sound speed and no density diffusion. A solve that
/// does not converge ends the run unstable with the residual it reached. A free or moored hull's
/// new velocity joins the unknowns (six more, effects/isph_body_rows.h): the coupling is
/// monolithic, as the added mass of a light hull in an incompressible fluid requires.
#include <Eigen/Core>
#include <vector>

#include "core/sparse_rows.h"
#include "effects/effect.h"
#include "effects/isph/coupled_body.h"
#include "effects/isph/isph_body_rows.h"
#include "scene/scene.h"

namespace shelter {

/// The pressure Poisson solve and the pressure acceleration of the isph scheme.
class PressureIsph : public Effect {
 public:
  /// Reads CFL, viscosity flags and the wall condition from the scene.
  explicit PressureIsph(const Scene& scene);
  std::string name() const override { return "pressure_isph"; }
  std::vector<StageAccess> access() const override;
  void init(SimState& st) override;
  void bind_pair_terms(const PairTerms& terms) override { terms_ = terms; }
  void connect(const std::vector<Effect*>& all) override;
  void run(Stage stage, SimState& st) override;
  void finish(SimState& st) override;

  /// Free-surface flags of this step's Force stage (fluid order of that stage).
  const std::vector<unsigned char>& free_surface() const { return free_surface_; }

  /// Relative residual the Poisson solve must reach.
  static constexpr double kTolerance = 1e-6;
  /// Iterations after which a solve that has not converged ends the run unstable.
  static constexpr int kMaxIterations = 2000;

 private:
  void force(SimState& st);
  void surface_pressure(SimState& st);
  void predict(SimState& st, double dt, bool at_rest);
  int number_unknowns(SimState& st);
  void assemble(SimState& st, double dt);
  void scatter(SimState& st);
  void pressure_acceleration(SimState& st);

  double cfl_, dp_;
  bool no_slip_, body_, moving_;
  const CoupledBody* coupled_ = nullptr;  // the moving hull (rigid_body_6dof), if any
  bool coupled_now_ = false;              // this step's system carries the body's unknowns
  int particle_rows_ = 0;                 // unknowns before the body's
  IsphBodyRows body_rows_;
  PairTerms terms_;
  std::vector<double> div_r_;
  std::vector<unsigned char> free_surface_;
  std::vector<Eigen::Vector3d> surface_normal_;  // sum_b V_b grad_a W_ab (points inwards)
  std::vector<double> p_surface_;                // the given pressure of free-surface particles
  std::vector<Eigen::Vector3d> visc_, vstar_;
  std::vector<int> row_fluid_, row_wall_, row_body_;  // unknown of each particle, -1 = none
  std::vector<std::pair<int, int>> rows_;             // (kind 0 fluid / 1 wall / 2 body, index)
  SparseRowMatrix A_;
  Eigen::VectorXd b_, x_;
  LinearSolve last_;
  long solves_ = 0;
  double iterations_sum_ = 0, residual_max_ = 0, surface_sum_ = 0;
  int iterations_max_ = 0;
  long unknowns_max_ = 0;
};

}  // namespace shelter
