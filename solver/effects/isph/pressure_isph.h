#pragma once
/// The pressure of the incompressible scheme: one projection per step at the positions the
/// integrator has just drifted to, solved as a sparse system (BiCGSTAB, diagonal
/// preconditioner, warm-started). The derivation of its rows: docs/solver.md, "Derivations".
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "core/bicgstab_sgs.h"
#include "core/coarse_space.h"
#include "core/pair_list.h"
#include "core/sparse_rows.h"
#include "effects/effect.h"
#include "effects/isph/coupled_body.h"
#include "effects/isph/isph_body_rows.h"
#include "scene/scene.h"

namespace shelter {

/// Incompressible SPH by projection (Ardianti et al. 2017, §3.1, Eqs. 1-3; Cummins & Rudman
/// 1999, J. Comput. Phys. 152, 584; operators of Shao & Lo 2003, Adv. Water Resour. 26, 787,
/// Eqs. 12-16): predicts v* = v + dt (g + nu lap v), solves lap p / rho0 = div v* / dt (seed
/// Eq. 3) with a given pressure at the free surface and Adami et al. (2012) Eq. 27 rows at the
/// boundary particles, and sets a = g + nu lap v - sum_b m_b (p_a + p_b) / rho0^2 grad_a W_ab.
/// A free or moored hull's velocity joins the unknowns (isph_body_rows.h).
class PressureIsph : public Effect {
 public:
  /// Reads CFL, viscosity flags and the wall condition from the scene; with `pair_lists` the
  /// passes of a step read neighbour lists found once (else each searches the grids); with
  /// `float_operator` the solve streams the matrix in single precision on the run's threads
  /// (else Eigen's BiCGSTAB in double), preconditioned by a symmetric Gauss-Seidel sweep over
  /// slabs along x with `sweep` (solve_bicgstab_sgs), else, for a system of at least
  /// `two_level_from` unknowns, by the two-grid cycle (core/coarse_space.h), else by the
  /// diagonal (solve_bicgstab_float).
  PressureIsph(const Scene& scene, bool pair_lists, bool float_operator,
               std::function<void(const PressureSystem&)> on_system, bool sweep,
               long two_level_from);
  std::string name() const override { return "pressure_isph"; }
  std::vector<StageAccess> access() const override;
  void init(SimState& st) override;
  void bind_pair_terms(const PairTerms& terms) override { terms_ = terms; }
  void connect(const std::vector<Effect*>& all) override;
  void run(Stage stage, SimState& st) override;
  void finish(SimState& st) override;
  /// The neighbour lists, the Poisson system, its assembly's rows and the solvers' buffers at
  /// their largest.
  std::size_t bytes_held() const override { return bytes_max_; }

  /// Free-surface flags of this step's Force stage (fluid order of that stage).
  const std::vector<unsigned char>& free_surface() const { return free_surface_; }
  /// Also sums particle shifting's concentration gradient (core/free_surface.h, anti-clustering
  /// coefficient `r_coefficient`) in the Force stage's divergence pass, which visits the same
  /// neighbours at the same positions.
  void sum_concentration_gradient(double r_coefficient) { concentration_r_ = r_coefficient; }
  /// That gradient at this step's Force stage (empty unless asked for).
  const std::vector<Eigen::Vector3d>& concentration_gradient() const { return concentration_; }
  /// The neighbour lists of this step's Force stage (null lists when the passes search the
  /// grids), valid while the fluid and the hull stay where they were then.
  FluidPairLists pair_lists() const;

  /// Relative residual the Poisson solve must reach unless the scene sets
  /// resolution.ppe_tolerance.
  static constexpr double kTolerance = 1e-6;
  /// Iterations after which a solve that has not converged ends the run unstable.
  static constexpr int kMaxIterations = 2000;
  /// Slabs along x the sweep's rows are grouped in (fewer where the fluid spans less than this
  /// many kernel supports); a fixed count, so that a run does not depend on its threads.
  static constexpr int kSweepSlabs = 16;

 private:
  void force(SimState& st);
  void surface_pressure(SimState& st);
  void predict(SimState& st, double dt, bool at_rest);
  int number_unknowns(SimState& st);
  void assemble(SimState& st, double dt);
  void scatter(SimState& st);
  void pressure_acceleration(SimState& st);
  void build_pair_lists(SimState& st);
  std::size_t held_bytes() const;

  double cfl_, dp_, tolerance_;
  bool no_slip_, body_, moving_, use_lists_, float_operator_, sweep_;
  long two_level_from_;  // the fewest unknowns solved with the two-grid cycle
  BicgstabWorkspace workspace_;
  SweepGroups sweep_groups_;  // the slabs of this step's unknowns
  CoarseSpace coarse_;        // the two-level preconditioner's coarse space
  int coarse_max_ = 0;        // the most coarse unknowns of a solve
  int coarse_fallbacks_ = 0;  // solves whose coarse operator could not be factorised
  long two_level_solves_ = 0;  // solves with the two-grid cycle
  SgsWorkspace sgs_workspace_;
  std::function<void(const PressureSystem&)> on_system_;  // RunOptions::on_pressure_system  // the single-precision solve's vectors, kept between steps
  // This step's neighbours: of each fluid particle among fluid, walls and hull, and of each
  // wall and hull particle among the fluid (their Poisson rows).
  PairList fluid_fluid_, fluid_wall_, fluid_body_, wall_fluid_, body_fluid_;
  bool lists_built_ = false;
  const CoupledBody* coupled_ = nullptr;  // the moving hull (rigid_body_6dof), if any
  bool coupled_now_ = false;              // this step's system carries the body's unknowns
  int particle_rows_ = 0;                 // unknowns before the body's
  IsphBodyRows body_rows_;
  PairTerms terms_;
  std::vector<double> div_r_;
  std::vector<double> slab_x_;  // x of each unknown, for the sweep's slabs
  std::vector<unsigned char> free_surface_;
  std::vector<Eigen::Vector3d> surface_normal_;  // sum_b V_b grad_a W_ab (points inwards)
  std::optional<double> concentration_r_;        // shifting's R, when it asked for grad C
  std::vector<Eigen::Vector3d> concentration_;   // shifting's grad C
  std::vector<double> p_surface_;                // the given pressure of free-surface particles
  std::vector<Eigen::Vector3d> visc_, vstar_;
  std::vector<int> row_fluid_, row_wall_, row_body_;  // unknown of each particle, -1 = none
  std::vector<std::pair<int, int>> rows_;             // (kind 0 fluid / 1 wall / 2 body, index)
  SparseRowMatrix A_;
  RowScratch row_scratch_;  // the threads' rows during assembly, kept between steps
  Eigen::VectorXd b_, x_;
  LinearSolve last_;
  long solves_ = 0;
  double iterations_sum_ = 0, residual_max_ = 0, surface_sum_ = 0;
  int iterations_max_ = 0;
  long unknowns_max_ = 0, nonzeros_max_ = 0;
  double assemble_s_ = 0, solve_s_ = 0;  // wall time in the assembly and in BiCGSTAB
  double lists_s_ = 0;                    // wall time finding the neighbour lists
  std::size_t list_bytes_max_ = 0;
  std::size_t bytes_max_ = 0;  // bytes_held(), updated after each solve
};

}  // namespace shelter
