// The Poisson solve preconditioned by a symmetric Gauss-Seidel sweep (solve_bicgstab_sgs): it
// solves what the diagonal one solves in fewer iterations, whatever the groups of its sweep
// (couplings inside a colour included), with the same bits on any thread count; and the slabs
// the incompressible scheme groups its unknowns in.
#include "core/bicgstab_sgs.h"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

#include "run/simulation.h"
#include "support/test_support.h"
#include "unit/poisson_test_system.h"

namespace shelter {
namespace {

// Slabs of the test grid along x (the fastest index), as the scheme groups its particles.
SweepGroups grid_slabs(int m, int slabs) {
  std::vector<double> x(static_cast<std::size_t>(m) * m * m);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = static_cast<double>(k % m);
  SweepGroups g;
  slab_groups(x, slabs, 1.0, 0, g);
  return g;
}

TEST(BicgstabSgs, SolvesTheSystemInFewerIterationsThanTheDiagonalPreconditioner) {
  const TestSystem sys(24);
  Eigen::VectorXd x_sgs, x_diag;
  SgsWorkspace ws;
  BicgstabWorkspace wd;
  const LinearSolve d = solve_bicgstab_float(sys.A, sys.b, x_diag, 1e-8, 2000, 2, wd);
  const LinearSolve s =
      solve_bicgstab_sgs(sys.A, sys.b, x_sgs, 1e-8, 2000, 2, grid_slabs(24, 8), ws);
  ASSERT_TRUE(d.converged);
  ASSERT_TRUE(s.converged) << s.residual;
  EXPECT_LE(s.residual, 1e-8);
  EXPECT_LT((x_sgs - sys.exact).norm() / sys.exact.norm(), 1e-6);
  // A Gauss-Seidel sweep each way against the diagonal: at least a third fewer iterations.
  EXPECT_LT(3 * s.iterations, 2 * d.iterations) << s.iterations << " against " << d.iterations;
  EXPECT_GT(s.iterations, 2);
  // A warm start from the answer needs at most one iteration.
  EXPECT_LE(
      solve_bicgstab_sgs(sys.A, sys.b, x_sgs, 1e-8, 2000, 2, grid_slabs(24, 8), ws).iterations, 1);
}

TEST(BicgstabSgs, GivesTheSameBitsOnOneTwoAndThreeThreads) {
  const TestSystem sys(20);
  const SweepGroups g = grid_slabs(20, 6);
  SgsWorkspace ws;
  Eigen::VectorXd x1, x2, x3;
  const LinearSolve s1 = solve_bicgstab_sgs(sys.A, sys.b, x1, 1e-9, 2000, 1, g, ws);
  const LinearSolve s2 = solve_bicgstab_sgs(sys.A, sys.b, x2, 1e-9, 2000, 2, g, ws);
  const LinearSolve s3 = solve_bicgstab_sgs(sys.A, sys.b, x3, 1e-9, 2000, 3, g, ws);
  ASSERT_TRUE(s1.converged);
  EXPECT_EQ(s1.iterations, s2.iterations);
  EXPECT_EQ(s1.iterations, s3.iterations);
  EXPECT_EQ(std::memcmp(x1.data(), x2.data(), sizeof(double) * x1.size()), 0);
  EXPECT_EQ(std::memcmp(x1.data(), x3.data(), sizeof(double) * x1.size()), 0);
}

TEST(BicgstabSgs, SolvesTheSameSystemWhenGroupsOfOneColourAreCoupled) {
  // Every row its own group of one colour: the sweep is the diagonal alone. Groups by z % 3
  // in two colours: neighbouring groups of one colour touch. Both still solve A x = b.
  const int m = 12;
  const TestSystem sys(m);
  const long n = sys.A.rows();
  SweepGroups each, striped;
  for (long k = 0; k < n; ++k) {
    each.group.push_back(static_cast<int>(k));
    each.colour.push_back(0);
    striped.group.push_back(static_cast<int>(k / (m * m)) % 3);
  }
  striped.colour = {0, 1, 0};
  SgsWorkspace ws;
  BicgstabWorkspace wd;
  Eigen::VectorXd x_each, x_striped, x_diag;
  const LinearSolve e = solve_bicgstab_sgs(sys.A, sys.b, x_each, 1e-9, 2000, 2, each, ws);
  const LinearSolve s = solve_bicgstab_sgs(sys.A, sys.b, x_striped, 1e-9, 2000, 2, striped, ws);
  const LinearSolve d = solve_bicgstab_float(sys.A, sys.b, x_diag, 1e-9, 2000, 2, wd);
  ASSERT_TRUE(e.converged && s.converged && d.converged);
  // The same rounded system as the diagonal solve's, to its tolerance; A's own answer to the
  // rounding of the coefficients (3e-8 each), as in the first test.
  EXPECT_LT((x_each - x_diag).norm() / x_diag.norm(), 1e-8);
  EXPECT_LT((x_striped - x_diag).norm() / x_diag.norm(), 1e-8);
  EXPECT_LT((x_striped - sys.exact).norm() / sys.exact.norm(), 1e-6);
  // The sweep of diagonal groups is the diagonal preconditioner, split in two halves.
  EXPECT_LE(std::abs(e.iterations - d.iterations), 3)
      << e.iterations << " against " << d.iterations;
  EXPECT_LT(s.iterations, e.iterations);
}

TEST(BicgstabSgs, SaysWhenItHasNotConvergedAndRefusesGroupsThatDoNotFit) {
  const TestSystem sys(10);
  SgsWorkspace ws;
  Eigen::VectorXd x;
  const LinearSolve short_of =
      solve_bicgstab_sgs(sys.A, sys.b, x, 1e-12, 1, 2, grid_slabs(10, 2), ws);
  EXPECT_FALSE(short_of.converged);
  EXPECT_EQ(short_of.iterations, 1);
  EXPECT_GT(short_of.residual, 1e-11);
  SweepGroups too_few;
  too_few.group.assign(5, 0);
  too_few.colour = {0};
  EXPECT_THROW(solve_bicgstab_sgs(sys.A, sys.b, x, 1e-9, 10, 2, too_few, ws),
               std::invalid_argument);
  SweepGroups no_colour = grid_slabs(10, 2);
  no_colour.colour.pop_back();
  EXPECT_THROW(solve_bicgstab_sgs(sys.A, sys.b, x, 1e-9, 10, 2, no_colour, ws),
               std::invalid_argument);
}

TEST(SlabGroups, CutsEqualCountsInAlternateColoursAndSweepsTheExtraRowsLast) {
  // 100 rows at x = 0..9.9 (clustered towards 0), and 6 extra rows.
  std::vector<double> x;
  for (int k = 0; k < 100; ++k) x.push_back(0.001 * k * k);
  for (int k = 0; k < 6; ++k) x.push_back(0);
  SweepGroups g;
  slab_groups(x, 4, 0.5, 6, g);
  ASSERT_EQ(g.colour.size(), 5u);
  EXPECT_EQ(g.colour, (std::vector<int>{0, 1, 0, 1, 2}));
  std::vector<int> count(5, 0);
  for (int grp : g.group) ++count[static_cast<std::size_t>(grp)];
  EXPECT_EQ(count, (std::vector<int>{25, 25, 25, 25, 6}));
  for (int k = 1; k < 100; ++k) EXPECT_LE(g.group[k - 1], g.group[k]);  // x grows with k
  // Rows spanning 9.8 with slabs at least 4 wide: two slabs.
  slab_groups(x, 8, 4.0, 6, g);
  EXPECT_EQ(g.colour, (std::vector<int>{0, 1, 2}));
  // Narrower than one slab: one group of one colour.
  slab_groups(x, 8, 20.0, 0, g);
  EXPECT_EQ(g.colour, (std::vector<int>{0}));
  EXPECT_THROW(slab_groups(x, 4, 0.5, 107, g), std::invalid_argument);
}

// A run with the sweep: the floating box under isph (walls, the moving hull's unknowns swept
// last), against the diagonal solve, to well within the solve's tolerance on the hull's load.
TEST(BicgstabSgs, TheFloatingBoxUnderTheSweepCarriesTheDiagonalSolvesLoad) {
  const Scene s = test::load_scene("floating_box", {"/fluid/scheme=\"isph\"", "/time/end=0.06"});
  auto run = [&](bool sweep) {
    RunOptions opt;
    opt.threads = 2;
    opt.isph_sweep = sweep;
    Simulation sim(s, opt);
    while (!sim.done()) sim.step();
    EXPECT_FALSE(sim.state().unstable) << sim.state().unstable->reason;
    return std::pair(sim.state().body_force, sim.state().step);
  };
  const auto [f_diag, steps_diag] = run(false);
  const auto [f_sweep, steps_sweep] = run(true);
  EXPECT_EQ(steps_sweep, steps_diag);
  ASSERT_GT(f_diag.norm(), 0);
  EXPECT_LT((f_sweep - f_diag).norm(), 1e-4 * f_diag.norm())
      << f_sweep.transpose() << " against " << f_diag.transpose();
}

}  // namespace
}  // namespace shelter
