// The pieces of the incompressible scheme on small cases (fast enough for the
// sanitizer build): the parallel row assembly and BiCGSTAB against a known solution, the
// free-surface flags of a block of water, and a few steps of a small tank.
#include <gtest/gtest.h>

#include <cmath>

#include "core/free_surface.h"
#include "core/sparse_rows.h"
#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

// The 1D Poisson problem -u'' = 2 on (0, 1) with u(0) = u(1) = 0, on n interior points: the
// exact solution x (1 - x) is a quadratic, which the three-point stencil reproduces exactly.
TEST(SparseRows, AssembledOnTwoThreadsSolvesThePoissonProblemExactly) {
  const int n = 999;
  const double dx = 1.0 / (n + 1);
  SparseRowMatrix A;
  Eigen::VectorXd b;
  assemble_rows(
      n, 2,
      [&](int k, RowEntries& e, double& rhs) {
        e.add(k, 2.0);
        if (k > 0) e.add(k - 1, -1.0);
        if (k + 1 < n) e.add(k + 1, -1.0);
        rhs = 2.0 * dx * dx;
      },
      A, b);
  EXPECT_EQ(A.nonZeros(), 3 * n - 2);
  Eigen::VectorXd x;
  const LinearSolve s = solve_bicgstab(A, b, x, 1e-10, 5000);
  ASSERT_TRUE(s.converged) << s.residual;
  EXPECT_LE(s.residual, 1e-9);
  double worst = 0;
  for (int k = 0; k < n; ++k) {
    const double xk = (k + 1) * dx;
    worst = std::max(worst, std::abs(x[k] - xk * (1 - xk)));
  }
  EXPECT_LT(worst, 1e-7);
  // A warm start from the answer needs at most one iteration, against many from zero.
  EXPECT_GT(s.iterations, 10);
  const LinearSolve again = solve_bicgstab(A, b, x, 1e-10, 5000);
  EXPECT_LE(again.iterations, 1);
}

// Rows of unequal cost (the first half of the rows ten times the second's): the split gives each
// of three threads about a third of the cost, and the matrix is the one an equal split of the
// rows gives, entry for entry.
TEST(SparseRows, SplitByCostBalancesTheThreadsAndChangesNoEntry) {
  const int n = 3000;
  auto cost = [&](int k) { return k < n / 2 ? 10.0 : 1.0; };
  auto row = [&](int k, RowEntries& e, double& rhs) {
    e.add(k, 2.0 + k);
    for (int j = 1; j <= (k < n / 2 ? 6 : 1); ++j)
      if (k + j < n) e.add(k + j, -1.0 / j);
    rhs = k;
  };
  RowScratch split;
  split_rows_by_cost(n, 3, cost, split);
  ASSERT_EQ(split.first_row.size(), 4u);
  EXPECT_EQ(split.first_row.front(), 0);
  EXPECT_EQ(split.first_row.back(), n);
  const double total = 10.0 * (n / 2) + 1.0 * (n - n / 2);
  for (int t = 0; t < 3; ++t) {
    double c = 0;
    for (int k = split.first_row[t]; k < split.first_row[t + 1]; ++k) c += cost(k);
    EXPECT_NEAR(c, total / 3, 10.0) << t;  // within one row's cost of a third
  }
  SparseRowMatrix by_cost, equal;
  Eigen::VectorXd b_cost, b_equal;
  assemble_rows(n, 3, row, by_cost, b_cost, split);
  assemble_rows(n, 3, row, equal, b_equal);
  ASSERT_EQ(by_cost.nonZeros(), equal.nonZeros());
  for (int k = 0; k <= n; ++k) ASSERT_EQ(by_cost.outerIndexPtr()[k], equal.outerIndexPtr()[k]);
  for (long k = 0; k < equal.nonZeros(); ++k) {
    ASSERT_EQ(by_cost.innerIndexPtr()[k], equal.innerIndexPtr()[k]) << k;
    ASSERT_EQ(by_cost.valuePtr()[k], equal.valuePtr()[k]) << k;
  }
  EXPECT_EQ(b_cost, b_equal);
}

// Still water, a few steps: the pressure at the bottom is rho g h within 10% at this coarse
// spacing, the top layer is the free surface and the layers below it are not, and the solve
// reports its iterations.
TEST(Isph, SmallTankHasHydrostaticPressureAndOneSurfaceLayer) {
  const Scene s =
      test::load_scene("hydrostatic", {"/fluid/scheme=\"isph\"", "/resolution/dp=0.01",
                                       "/time/end=0.05", "/time/output_every=0.01",
                                       "/domain/max/1=0.08", "/fluid/columns/0/max/1=0.08"});
  RunOptions opt;
  opt.threads = 2;
  Simulation sim(s, opt);
  while (!sim.done()) sim.step();
  const SimState& st = sim.state();
  ASSERT_FALSE(st.unstable) << st.unstable->reason;
  std::vector<double> div_r;
  position_divergence(st, div_r);
  std::vector<unsigned char> surface;
  flag_free_surface(div_r, surface);
  const double depth = s.fluid.columns[0].max[2], dp = s.resolution.dp;
  double p_bottom = 0;
  int n_bottom = 0, surface_top = 0, surface_below = 0, top = 0;
  for (std::size_t i = 0; i < st.fluid.size(); ++i) {
    const double z = st.fluid.pos[i].z();
    if (z > depth - dp) {
      ++top;
      surface_top += surface[i];
    } else if (z < depth - 2 * dp) {
      surface_below += surface[i];
    }
    if (z < 1.5 * dp) {
      p_bottom += st.fluid.p[i];
      ++n_bottom;
    }
  }
  ASSERT_GT(n_bottom, 0);
  p_bottom /= n_bottom;
  const double want = s.fluid.density * s.fluid.gravity * (depth - 0.5 * dp);
  EXPECT_NEAR(p_bottom, want, 0.10 * want);
  EXPECT_EQ(surface_top, top);  // every particle of the top layer
  EXPECT_EQ(surface_below, 0);
  const RunResult r = sim.finish();
  EXPECT_GT(r.numerics.at("ppe_iterations_mean"), 0.0);
  EXPECT_LE(r.numerics.at("ppe_residual_max"), 1e-5);
  EXPECT_EQ(r.sound_speed, 0.0);
  EXPECT_EQ(r.pair_loop, "isph-double");
}

// A floating box under isph (the floating_box scene, its first 0.12 s): its velocity is an unknown
// of the Poisson solve, and the body then ends each step at V + dt (F + M g) / M with F the load
// summed from the solved pressure (no ground contact while it floats), to round-off; the explicit
// coupling it replaced ended this scene unstable at step 12.
TEST(Isph, FloatingBoxVelocityFollowsTheLoadOfTheSolvedPressure) {
  const Scene s = test::load_scene("floating_box", {"/fluid/scheme=\"isph\"", "/time/end=0.12"});
  RunOptions opt;
  opt.threads = 2;
  Simulation sim(s, opt);
  const double mass = s.shelter->mass, weight = mass * s.fluid.gravity;
  double worst = 0, vz_max = 0;
  int steps = 0;
  while (!sim.done()) {
    const Eigen::Vector3d v0 = sim.state().body_velocity;
    sim.step();
    const SimState& st = sim.state();
    ASSERT_FALSE(st.unstable) << st.unstable->reason;
    if (st.body_origin.z() - s.domain.box.min[2] < s.resolution.dp) continue;  // the pad's reach
    const Eigen::Vector3d newton =
        mass * (st.body_velocity - v0) / st.dt - st.body_force - mass * st.g;
    worst = std::max(worst, newton.norm());
    vz_max = std::max(vz_max, std::abs(st.body_velocity.z()));
    ++steps;
  }
  EXPECT_GT(steps, 12);
  EXPECT_LT(worst, 1e-9 * weight);
  EXPECT_GT(vz_max, 1e-3);  // it moved: released 1 cm too deep, it rises
}

}  // namespace
}  // namespace shelter
