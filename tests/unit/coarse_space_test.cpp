// The two-level preconditioner of the Poisson solve (core/coarse_space.h): its aggregates and
// coarse operator on matrices worked by hand, the solve it gives against the diagonal one (fewer
// iterations, the same answer, the same bits on any thread count), its fall-back where the
// coarse operator is singular, and a run of the incompressible scheme with it.
#include "core/coarse_space.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <tuple>
#include <vector>

#include "core/sparse_rows.h"
#include "run/simulation.h"
#include "support/test_support.h"
#include "unit/poisson_test_system.h"

namespace shelter {
namespace {

// The second-difference matrix of a chain of n rows (2 on the diagonal, -1 beside it).
SparseRowMatrix chain(int n) {
  SparseRowMatrix A;
  Eigen::VectorXd b;
  assemble_rows(
      n, 1,
      [&](int k, RowEntries& e, double& rhs) {
        e.add(k, 2.0);
        if (k > 0) e.add(k - 1, -1.0);
        if (k + 1 < n) e.add(k + 1, -1.0);
        rhs = 0;
      },
      A, b);
  return A;
}

// 1 / A_ii, by a scan of each row (the assembled rows are not sorted by column).
Eigen::VectorXd inverse_diagonal(const SparseRowMatrix& A) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(A.rows());
  for (long i = 0; i < A.rows(); ++i)
    for (int k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k)
      if (A.innerIndexPtr()[k] == i) d[i] = 1.0 / A.valuePtr()[k];
  return d;
}

// Builds the coarse space of A as the solve does (one thread).
void build(const SparseRowMatrix& A, const std::vector<float>& values, long separate,
           CoarseSpace& c) {
  const CoarseRows rows{A.outerIndexPtr(), A.innerIndexPtr(), values.data(), A.rows(), separate};
  build_aggregates(rows, c);
  c.ap_start.assign(static_cast<std::size_t>(A.rows()) + 1, 0);
  CoarseRowMarks marks(c.count);
  std::vector<int> cols;
  std::vector<double> values_ap;
  for (long i = 0; i < A.rows(); ++i)
    c.ap_start[i + 1] = c.ap_start[i] + append_coarse_row(rows, c, i, marks, cols, values_ap);
  c.ap_col = cols;
  c.ap_value.assign(values_ap.begin(), values_ap.end());
  const Eigen::VectorXd inv_d = inverse_diagonal(A);
  factorise_coarse(c, inv_d.data());
}

std::vector<float> rounded(const SparseRowMatrix& A) {
  return std::vector<float>(A.valuePtr(), A.valuePtr() + A.nonZeros());
}

TEST(CoarseSpace, AggregatesAChainRootByRootAndJoinsTheRowsLeftOver) {
  // Row 0 takes 1; row 2 has a taken neighbour; row 3 takes 2 and 4; row 6 takes 5 and 7; row 9
  // takes 8. The last two rows kept apart instead: rows 8 and 9 alone, row 7 blind to row 8.
  const SparseRowMatrix A = chain(10);
  const std::vector<float> v = rounded(A);
  CoarseSpace c;
  build(A, v, 0, c);
  EXPECT_EQ(c.count, 4);
  EXPECT_EQ(c.aggregate, (std::vector<int>{0, 0, 1, 1, 1, 2, 2, 2, 3, 3}));
  EXPECT_EQ(c.member_start, (std::vector<int>{0, 2, 5, 8, 10}));
  build(A, v, 2, c);
  EXPECT_EQ(c.count, 5);
  EXPECT_EQ(c.aggregate, (std::vector<int>{0, 0, 1, 1, 1, 2, 2, 2, 3, 4}));
  // A row left over joins the aggregate of the first neighbour in its row that the first step
  // placed. The chain 0..6 and row 7 coupled to rows 1 and 4 (not they to it): row 0 takes 1,
  // row 3 takes 2 and 4, row 6 takes 5; row 7's neighbours are taken. It joins 1's aggregate,
  // or 4's where it does not couple to 1.
  for (const auto& [to_1, expected] : {std::tuple(-1.0, 0), std::tuple(0.0, 1)}) {
    std::vector<Eigen::Triplet<double>> t = {{7, 7, 4}, {7, 4, -1}};
    if (to_1 != 0) t.emplace_back(7, 1, to_1);
    for (int k = 0; k < 7; ++k) {
      t.emplace_back(k, k, 2);
      if (k > 0) t.emplace_back(k, k - 1, -1);
      if (k < 6) t.emplace_back(k, k + 1, -1);
    }
    SparseRowMatrix B(8, 8);
    B.setFromTriplets(t.begin(), t.end());
    const std::vector<float> vb = rounded(B);
    build(B, vb, 0, c);
    EXPECT_EQ(c.count, 3);
    EXPECT_EQ(c.aggregate, (std::vector<int>{0, 0, 1, 1, 1, 2, 2, expected})) << to_1;
  }
}

TEST(CoarseSpace, TheCoarseOperatorIsGalerkinsOfTheScaledSystemAndTheCycleIsTheTwoGridOne) {
  const TestSystem sys(6);
  const std::vector<float> v = rounded(sys.A);
  CoarseSpace c;
  build(sys.A, v, 3, c);
  ASSERT_TRUE(c.factorised);
  const long n = sys.A.rows();
  // P as a dense matrix, and P^T A_f P.
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, c.count);
  for (long i = 0; i < n; ++i) P(i, c.aggregate[i]) = 1;
  Eigen::MatrixXd Af = Eigen::MatrixXd::Zero(n, n);
  for (long i = 0; i < n; ++i)
    for (int k = sys.A.outerIndexPtr()[i]; k < sys.A.outerIndexPtr()[i + 1]; ++k)
      Af(i, sys.A.innerIndexPtr()[k]) += static_cast<double>(v[static_cast<std::size_t>(k)]);
  const Eigen::VectorXd inv_d = inverse_diagonal(sys.A);
  const Eigen::MatrixXd Ac = P.transpose() * inv_d.asDiagonal() * Af * P;
  EXPECT_LT((Eigen::MatrixXd(c.coarse) - Ac).norm(), 1e-12 * Ac.norm());
  // The last three rows stand alone.
  for (long i = n - 3; i < n; ++i)
    EXPECT_EQ(c.member_start[c.aggregate[i] + 1] - c.member_start[c.aggregate[i]], 1);
  // The cycle's last steps against the dense two-grid cycle: y1 = D^-1 r, r1 = r - A y1,
  // y2 = y1 + P A_c^-1 P^T D^-1 r1, y = y2 + D^-1 (r - A y2).
  Eigen::VectorXd r(n);
  for (long i = 0; i < n; ++i) r[i] = std::cos(0.3 * static_cast<double>(i));
  const Eigen::VectorXd y1 = inv_d.cwiseProduct(r);
  const Eigen::VectorXd r1 = r - Af * y1;
  Eigen::VectorXd y = y1;
  restrict_to_coarse(c, inv_d.data(), r1.data(), 0, c.count);
  c.correction = c.lu.solve(c.restricted);
  correct_and_smooth(c, inv_d.data(), r1.data(), y.data(), 0, n);
  const Eigen::VectorXd y2 =
      y1 + P * Ac.partialPivLu().solve(P.transpose() * inv_d.asDiagonal() * r1);
  const Eigen::VectorXd expected = y2 + inv_d.cwiseProduct(r - Af * y2);
  EXPECT_LT((y - expected).norm(), 1e-12 * expected.norm());
}

TEST(CoarseSpace, TheTwoGridSolveTakesFewerThanAThirdOfTheDiagonalsIterationsToTheSameAnswer) {
  const TestSystem sys(24);
  Eigen::VectorXd x_two, x_diag;
  BicgstabWorkspace w;
  CoarseSpace c;
  const LinearSolve d = solve_bicgstab_float(sys.A, sys.b, x_diag, 1e-8, 2000, 2, w);
  const LinearSolve s = solve_bicgstab_float(sys.A, sys.b, x_two, 1e-8, 2000, 2, w, &c);
  ASSERT_TRUE(d.converged);
  ASSERT_TRUE(s.converged) << s.residual;
  ASSERT_TRUE(c.factorised);
  EXPECT_LE(s.residual, 1e-8);
  EXPECT_LT((x_two - sys.exact).norm() / sys.exact.norm(), 1e-6);
  EXPECT_LT(3 * s.iterations, d.iterations) << s.iterations << " against " << d.iterations;
  EXPECT_GT(s.iterations, 1);
  // A warm start from the answer needs at most one iteration.
  EXPECT_LE(solve_bicgstab_float(sys.A, sys.b, x_two, 1e-8, 2000, 2, w, &c).iterations, 1);
}

TEST(CoarseSpace, TheTwoGridSolveGivesTheSameBitsOnOneTwoAndThreeThreads) {
  const TestSystem sys(20);
  BicgstabWorkspace w;
  CoarseSpace c;
  Eigen::VectorXd x1, x2, x3;
  const LinearSolve s1 = solve_bicgstab_float(sys.A, sys.b, x1, 1e-9, 2000, 1, w, &c, 5);
  const LinearSolve s2 = solve_bicgstab_float(sys.A, sys.b, x2, 1e-9, 2000, 2, w, &c, 5);
  const LinearSolve s3 = solve_bicgstab_float(sys.A, sys.b, x3, 1e-9, 2000, 3, w, &c, 5);
  ASSERT_TRUE(s1.converged);
  EXPECT_EQ(s1.iterations, s2.iterations);
  EXPECT_EQ(s1.iterations, s3.iterations);
  EXPECT_EQ(std::memcmp(x1.data(), x2.data(), sizeof(double) * x1.size()), 0);
  EXPECT_EQ(std::memcmp(x1.data(), x3.data(), sizeof(double) * x1.size()), 0);
}

TEST(CoarseSpace, ASingularCoarseOperatorFallsBackToTheDiagonal) {
  // [[1, -3], [1, 1]] is regular (determinant 4) but its one aggregate's coarse operator, the
  // sum of its rows each divided by its diagonal, is -2 + 2 = 0.
  SparseRowMatrix A(2, 2);
  std::vector<Eigen::Triplet<double>> t = {{0, 0, 1}, {0, 1, -3}, {1, 0, 1}, {1, 1, 1}};
  A.setFromTriplets(t.begin(), t.end());
  const Eigen::VectorXd exact = Eigen::Vector2d(0.5, -1.5);  // b = (5, -1)
  const Eigen::VectorXd b = A * exact;
  BicgstabWorkspace w;
  CoarseSpace c;
  Eigen::VectorXd x;
  const LinearSolve s = solve_bicgstab_float(A, b, x, 1e-10, 100, 2, w, &c);
  EXPECT_EQ(c.count, 1);
  EXPECT_FALSE(c.factorised);
  ASSERT_TRUE(s.converged) << s.residual;
  EXPECT_LT((x - exact).norm(), 1e-8);
}

// A run with it: the floating box under isph (walls, the moving hull's velocity unknowns kept
// apart), against the diagonal solve, to well within the solve's tolerance on the hull's load.
TEST(CoarseSpace, TheFloatingBoxUnderTheTwoGridSolveCarriesTheDiagonalSolvesLoad) {
  const Scene s = test::load_scene("floating_box", {"/fluid/scheme=\"isph\"", "/time/end=0.06"});
  auto run = [&](bool two_level) {
    RunOptions opt;
    opt.threads = 2;
    opt.isph_two_level_from = two_level ? 0 : std::numeric_limits<long>::max();
    Simulation sim(s, opt);
    while (!sim.done()) sim.step();
    EXPECT_FALSE(sim.state().unstable) << sim.state().unstable->reason;
    const Eigen::Vector3d f = sim.state().body_force;
    return std::pair(f, sim.finish());
  };
  const auto [f_diag, diag] = run(false);
  const auto [f_two, two] = run(true);
  EXPECT_EQ(two.steps, diag.steps);
  // The coarse space ran on every solve, and took fewer iterations than the diagonal alone.
  EXPECT_GT(two.numerics.at("ppe_coarse_unknowns_max"), 10);
  EXPECT_EQ(two.numerics.at("ppe_coarse_fallbacks"), 0);
  EXPECT_EQ(two.numerics.at("ppe_two_level_solves"), two.numerics.at("ppe_solves"));
  EXPECT_EQ(diag.numerics.count("ppe_two_level_solves"), 0u);
  EXPECT_LT(two.numerics.at("ppe_iterations_mean"), 0.5 * diag.numerics.at("ppe_iterations_mean"));
  ASSERT_GT(f_diag.norm(), 0);
  EXPECT_LT((f_two - f_diag).norm(), 1e-4 * f_diag.norm())
      << f_two.transpose() << " against " << f_diag.transpose();
}

}  // namespace
}  // namespace shelter
