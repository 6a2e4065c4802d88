// The incompressible scheme's fast path against the path it replaced: the step's neighbour
// lists give a pass exactly what a grid search gives, the single-precision BiCGSTAB solves
// what Eigen's double one solves, neither depends on the thread count, and a run on the fast
// path matches a run on the old one (bit for bit for the lists; to the solve's tolerance for
// the single-precision matrix).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <tuple>

#include "core/pair_list.h"
#include "core/sparse_rows.h"
#include "run/simulation.h"
#include "support/test_support.h"
#include "unit/poisson_test_system.h"

namespace shelter {
namespace {

using Visit = std::tuple<std::uint32_t, double, double, double, double, double>;  // j, r, r2, F

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Points sorted by cell and binned, as the solver keeps its particles.
struct Cloud {
  GridGeometry geometry;
  std::vector<Eigen::Vector3d> pos;
  CellGrid grid;
  Cloud(const GridGeometry& g, std::vector<Eigen::Vector3d> raw) : geometry(g) {
    std::vector<std::uint32_t> order, cells, counts;
    CellGrid::sort_order(g, raw, order, cells, counts);
    for (std::uint32_t k : order) pos.push_back(raw[k]);
    grid.bin_sorted(g, pos);
  }
};

std::vector<Eigen::Vector3d> random_points(int n, unsigned seed, double lo, double hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

// Every point's neighbours from the list and from the grid: the same j, r, r^2 and F(r), in
// the same order, to the bit.
void expect_list_matches_grid(const PairList& list, const std::vector<Eigen::Vector3d>& points,
                              const Cloud& c, const KernelWendland& k) {
  ASSERT_EQ(list.points(), points.size());
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<Visit> from_list, from_grid;
    list.for_each(i, points[i], c.pos,
                  [&](std::uint32_t j, const Eigen::Vector3d& r, double r2, double fr) {
                    from_list.emplace_back(j, r.x(), r.y(), r.z(), r2, fr);
                  });
    c.grid.for_each_near(
        points[i], k.support(), c.pos, [&](std::uint32_t j, const Eigen::Vector3d& r, double r2) {
          from_grid.emplace_back(j, r.x(), r.y(), r.z(), r2, k.gradient_over_r(std::sqrt(r2)));
        });
    ASSERT_EQ(from_list.size(), from_grid.size()) << "point " << i;
    EXPECT_EQ(list.count(i), from_grid.size());
    for (std::size_t m = 0; m < from_list.size(); ++m) {
      const auto& [j1, x1, y1, z1, q1, f1] = from_list[m];
      const auto& [j2, x2, y2, z2, q2, f2] = from_grid[m];
      ASSERT_EQ(j1, j2);
      ASSERT_TRUE(same_bits(x1, x2) && same_bits(y1, y2) && same_bits(z1, z2) &&
                  same_bits(q1, q2) && same_bits(f1, f2))
          << "point " << i << " neighbour " << j1;
    }
    pairs += from_grid.size();
  }
  EXPECT_EQ(list.pairs(), pairs);
  EXPECT_GT(pairs, 10 * points.size());  // the test has neighbours to compare
}

TEST(PairList, GivesWhatTheGridSearchGivesOnAnyThreadCount) {
  const KernelWendland k(0.05);
  const GridGeometry g =
      GridGeometry::covering({0, 0, 0}, {1, 1, 0.5}, k.support(), {false, false, false});
  const Cloud fluid(g, random_points(6000, 3, 0.0, 0.5));
  for (int threads : {1, 2, 3}) {
    PairList list;
    list.build(fluid.pos, fluid.grid, fluid.pos, k, threads);
    expect_list_matches_grid(list, fluid.pos, fluid, k);
  }
}

// A set's own pairs searched once, from the lower index, and turned round for the other side:
// what the search from every point gives, to the bit, on one to three threads (whose blocks
// share pairs across their edges), with cells of one support and of half a support.
TEST(PairList, OwnPairsSearchedOnceAreWhatTheSearchFromEachSideGives) {
  const KernelWendland k(0.05);
  for (int reach : {1, 2}) {
    const GridGeometry g =
        GridGeometry::covering({0, 0, 0}, {1, 1, 0.5}, k.support(), {false, false, false}, reach);
    const Cloud fluid(g, random_points(6000, 7, 0.0, 0.5));
    for (int threads : {1, 2, 3}) {
      PairList list;
      ASSERT_TRUE(list.build_own(fluid.grid, fluid.pos, k, threads));
      expect_list_matches_grid(list, fluid.pos, fluid, k);
    }
  }
  const GridGeometry periodic =
      GridGeometry::covering({0, 0, 0}, {0.6, 0.5, 0.3}, k.support(), {true, false, false});
  const Cloud wrapped(periodic, random_points(500, 5, 0.0, 0.3));
  PairList list;
  EXPECT_FALSE(list.build_own(wrapped.grid, wrapped.pos, k, 2));
}

// A periodic axis: the neighbours across it come with the image's r.
TEST(PairList, GivesThePeriodicImageAsTheGridDoes) {
  const KernelWendland k(0.04);
  const GridGeometry g =
      GridGeometry::covering({0, 0, 0}, {0.6, 0.5, 0.3}, k.support(), {true, true, false});
  std::vector<Eigen::Vector3d> raw = random_points(5000, 5, 0.0, 0.3);
  for (auto& p : raw) p = Eigen::Vector3d(2 * p.x(), 1.6 * p.y(), p.z());
  const Cloud fluid(g, raw);
  PairList list;
  list.build(fluid.pos, fluid.grid, fluid.pos, k, 2);
  expect_list_matches_grid(list, fluid.pos, fluid, k);
  int across = 0;  // pairs whose r is not x_i - x_j: the image was used
  for (std::size_t i = 0; i < fluid.pos.size(); ++i)
    list.for_each(i, fluid.pos[i], fluid.pos,
                  [&](std::uint32_t j, const Eigen::Vector3d& r, double, double) {
                    across += (fluid.pos[i] - fluid.pos[j] - r).norm() > 0.1 ? 1 : 0;
                  });
  EXPECT_GT(across, 100);
  PairList turned;
  EXPECT_FALSE(turned.build_transposed(list, fluid.pos.size()));
}

// Walls near a fluid: the walls' fluid neighbours turned round from the fluid's wall
// neighbours are the walls' own search of the fluid, to the bit.
TEST(PairList, TurnedRoundIsTheOtherSidesSearch) {
  const KernelWendland k(0.05);
  const GridGeometry g = GridGeometry::covering({-0.1, -0.1, -0.1}, {1.1, 1.1, 0.6}, k.support(),
                                                {false, false, false});
  const Cloud fluid(g, random_points(5000, 11, 0.0, 0.5));
  std::vector<Eigen::Vector3d> wall_raw;
  for (double x = -0.04; x < 0.6; x += 0.02)
    for (double y = -0.04; y < 0.6; y += 0.02)
      for (double z : {-0.04, -0.02, 0.0}) wall_raw.emplace_back(x, y, z);
  const Cloud wall(g, wall_raw);
  PairList fluid_wall, wall_fluid;
  fluid_wall.build(fluid.pos, wall.grid, wall.pos, k, 2);
  ASSERT_TRUE(wall_fluid.build_transposed(fluid_wall, wall.pos.size()));
  EXPECT_EQ(wall_fluid.pairs(), fluid_wall.pairs());
  expect_list_matches_grid(wall_fluid, wall.pos, fluid, k);
}

TEST(BicgstabFloat, SolvesWhatEigensBicgstabSolvesInTheSameIterations) {
  const TestSystem sys(24);
  Eigen::VectorXd x_eigen, x_float;
  BicgstabWorkspace w;
  const LinearSolve e = solve_bicgstab(sys.A, sys.b, x_eigen, 1e-8, 2000);
  const LinearSolve f = solve_bicgstab_float(sys.A, sys.b, x_float, 1e-8, 2000, 2, w);
  ASSERT_TRUE(e.converged);
  ASSERT_TRUE(f.converged) << f.residual;
  EXPECT_LE(f.residual, 1e-8);
  EXPECT_GT(f.iterations, 5);
  EXPECT_LE(std::abs(f.iterations - e.iterations), 2)
      << f.iterations << " against " << e.iterations;
  // The matrix rounded to float is a relative change of 3e-8 in each coefficient: the two
  // answers differ by that order, far below the solve's tolerance on a pressure.
  EXPECT_LT((x_float - x_eigen).norm() / x_eigen.norm(), 1e-6);
  EXPECT_LT((x_float - sys.exact).norm() / sys.exact.norm(), 1e-6);
  // A warm start from the answer needs at most one iteration.
  EXPECT_LE(solve_bicgstab_float(sys.A, sys.b, x_float, 1e-8, 2000, 2, w).iterations, 1);
}

TEST(BicgstabFloat, GivesTheSameBitsOnOneTwoAndThreeThreads) {
  const TestSystem sys(20);
  BicgstabWorkspace w;
  Eigen::VectorXd x1, x2, x3;
  const LinearSolve s1 = solve_bicgstab_float(sys.A, sys.b, x1, 1e-9, 2000, 1, w);
  const LinearSolve s2 = solve_bicgstab_float(sys.A, sys.b, x2, 1e-9, 2000, 2, w);
  const LinearSolve s3 = solve_bicgstab_float(sys.A, sys.b, x3, 1e-9, 2000, 3, w);
  ASSERT_TRUE(s1.converged);
  EXPECT_EQ(s1.iterations, s2.iterations);
  EXPECT_EQ(s1.iterations, s3.iterations);
  EXPECT_TRUE(same_bits(s1.residual, s2.residual) && same_bits(s1.residual, s3.residual));
  EXPECT_EQ(std::memcmp(x1.data(), x2.data(), sizeof(double) * x1.size()), 0);
  EXPECT_EQ(std::memcmp(x1.data(), x3.data(), sizeof(double) * x1.size()), 0);
}

TEST(BicgstabFloat, SaysWhenItHasNotConvergedAndSolvesTheZeroRightHandSide) {
  const TestSystem sys(12);
  BicgstabWorkspace w;
  Eigen::VectorXd x;
  const LinearSolve short_of = solve_bicgstab_float(sys.A, sys.b, x, 1e-10, 2, 2, w);
  EXPECT_FALSE(short_of.converged);
  EXPECT_EQ(short_of.iterations, 2);
  EXPECT_GT(short_of.residual, 1e-9);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.b.size());
  const LinearSolve none = solve_bicgstab_float(sys.A, zero, x, 1e-10, 100, 2, w);
  EXPECT_TRUE(none.converged);
  EXPECT_EQ(x.norm(), 0.0);
}

// The floating box under isph (walls, a moving hull whose velocity is an unknown, the surface):
// the lists change no bit of the run; the single-precision solve moves the hull's load by far
// less than the 1e-6 tolerance of the solve does over these steps, and neither depends on the
// thread count.
struct BoxRun {
  std::vector<Eigen::Vector3d> pos;
  std::vector<double> p;
  Eigen::Vector3d body_force{0, 0, 0};
  long steps = 0;
};

BoxRun run_box(bool lists, bool float_operator, int threads) {
  const Scene s = test::load_scene("floating_box", {"/fluid/scheme=\"isph\"", "/time/end=0.06"});
  RunOptions opt;
  opt.threads = threads;
  opt.isph_pair_lists = lists;
  opt.isph_float_operator = float_operator;
  Simulation sim(s, opt);
  while (!sim.done()) sim.step();
  const SimState& st = sim.state();
  EXPECT_FALSE(st.unstable) << st.unstable->reason;
  return {st.fluid.pos, st.fluid.p, st.body_force, st.step};
}

TEST(IsphFastPath, ListsChangeNoBitAndTheFloatSolveStaysWithinTheTolerance) {
  const BoxRun old_path = run_box(false, false, 2);
  const BoxRun lists = run_box(true, false, 2);
  ASSERT_EQ(old_path.steps, lists.steps);
  ASSERT_GT(old_path.steps, 10);
  ASSERT_EQ(old_path.pos.size(), lists.pos.size());
  EXPECT_EQ(std::memcmp(old_path.pos.data(), lists.pos.data(),
                        sizeof(Eigen::Vector3d) * lists.pos.size()),
            0);
  EXPECT_EQ(std::memcmp(old_path.p.data(), lists.p.data(), sizeof(double) * lists.p.size()), 0);
  EXPECT_TRUE(same_bits(old_path.body_force.z(), lists.body_force.z()));

  const BoxRun fast = run_box(true, true, 2);
  const BoxRun fast_one = run_box(true, true, 1);
  EXPECT_EQ(fast.steps, old_path.steps);
  EXPECT_EQ(
      std::memcmp(fast.pos.data(), fast_one.pos.data(), sizeof(Eigen::Vector3d) * fast.pos.size()),
      0);
  EXPECT_TRUE(same_bits(fast.body_force.z(), fast_one.body_force.z()));
  // The hull's load and the pressures against the old path.
  EXPECT_LT((fast.body_force - old_path.body_force).norm(), 1e-4 * old_path.body_force.norm())
      << fast.body_force.transpose() << " against " << old_path.body_force.transpose();
  double dp2 = 0, p2 = 0;
  for (std::size_t i = 0; i < fast.p.size(); ++i) {
    dp2 += (fast.p[i] - old_path.p[i]) * (fast.p[i] - old_path.p[i]);
    p2 += old_path.p[i] * old_path.p[i];
  }
  EXPECT_LT(std::sqrt(dp2 / p2), 1e-4);
}

// The fixed rectangle of the seed through the start of the bore's impact, on the default path
// (the single-precision solve): the lists give every pass the bits a search of the grids gives,
// the hull's pairs included, so the two runs end on the same particles and the same load.
TEST(IsphFastPath, ListsGiveTheGridsBitsThroughTheImpactOnAFixedHull) {
  auto run = [](bool lists) {
    const Scene s = test::load_scene("paper_rect_fixed_quick", {"/time/end=0.5"});
    RunOptions opt;
    opt.threads = 2;
    opt.isph_pair_lists = lists;
    Simulation sim(s, opt);
    double fx_largest = 0;
    while (!sim.done()) {
      sim.step();
      fx_largest = std::max(fx_largest, std::abs(sim.state().body_force.x()));
    }
    const SimState& st = sim.state();
    EXPECT_FALSE(st.unstable) << st.unstable->reason;
    return std::tuple(st.fluid.pos, st.body_force, fx_largest, st.step);
  };
  const auto [grid_pos, grid_force, grid_fx, grid_steps] = run(false);
  const auto [list_pos, list_force, list_fx, list_steps] = run(true);
  EXPECT_GT(grid_fx, 1.0);  // the bore has reached the hull
  ASSERT_EQ(grid_steps, list_steps);
  ASSERT_EQ(grid_pos.size(), list_pos.size());
  EXPECT_EQ(
      std::memcmp(grid_pos.data(), list_pos.data(), sizeof(Eigen::Vector3d) * grid_pos.size()), 0);
  EXPECT_TRUE(same_bits(grid_force.x(), list_force.x()) && same_bits(grid_fx, list_fx))
      << grid_force.x() << " against " << list_force.x();
}

// The memory a run reports holds what the incompressible scheme keeps besides the particles:
// its neighbour lists and its Poisson system (a designer plans the finer runs by it).
TEST(IsphMemory, TheReportedBytesHoldTheListsAndThePoissonSystem) {
  const Scene isph = test::load_scene("floating_box", {"/fluid/scheme=\"isph\"", "/time/end=0.02"});
  const Scene wcsph =
      test::load_scene("floating_box", {"/fluid/scheme=\"wcsph\"", "/time/end=0.02"});
  RunOptions opt;
  opt.threads = 2;
  const RunResult ri = run_scene(isph, opt);
  const RunResult rw = run_scene(wcsph, opt);
  ASSERT_EQ(ri.status, RunStatus::Ok) << ri.reason;
  ASSERT_EQ(rw.status, RunStatus::Ok) << rw.reason;
  const double n = static_cast<double>(ri.particles.fluid + ri.particles.wall);
  const double lists = ri.numerics.at("isph_pair_list_bytes_max");
  const double nonzeros = ri.numerics.at("ppe_nonzeros_max");
  ASSERT_GT(lists, 0);
  ASSERT_GT(nonzeros, 0);
  // The lists, the matrix in double (value and column) and its float copy, at the least.
  EXPECT_GE(ri.bytes_per_particle * n, lists + 16 * nonzeros);
  // And the difference from the weakly compressible run is that storage, not the particles.
  EXPECT_GE((ri.bytes_per_particle - rw.bytes_per_particle) * n, lists + 16 * nonzeros);
  EXPECT_LT(rw.bytes_per_particle * n, lists);
}

}  // namespace
}  // namespace shelter
