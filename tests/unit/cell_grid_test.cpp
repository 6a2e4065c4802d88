// The cell grid finds exactly the neighbours that brute force finds.
#include "core/cell_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <set>

#include "core/candidate_scan.h"

namespace shelter {
namespace {

using Pairs = std::set<std::pair<std::uint32_t, std::uint32_t>>;

Pairs grid_pairs(const GridGeometry& g, std::vector<Eigen::Vector3d> pos, double radius,
                 std::vector<Eigen::Vector3d>& sorted) {
  std::vector<std::uint32_t> order, cells, counts;
  CellGrid::sort_order(g, pos, order, cells, counts);
  sorted.resize(pos.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = pos[order[k]];
  CellGrid grid;
  grid.bin_sorted(g, sorted);
  Pairs out;
  for (std::uint32_t i = 0; i < sorted.size(); ++i)
    grid.for_each_near(sorted[i], radius, sorted,
                       [&](std::uint32_t j, const Eigen::Vector3d& r, double r2) {
                         EXPECT_NEAR(r.squaredNorm(), r2, 1e-15);
                         if (i != j) out.insert({order[i], order[j]});
                       });
  return out;
}

Pairs brute_pairs(const std::vector<Eigen::Vector3d>& pos, double radius,
                  const Eigen::Vector3d& period, std::array<bool, 3> periodic) {
  Pairs out;
  for (std::uint32_t i = 0; i < pos.size(); ++i)
    for (std::uint32_t j = 0; j < pos.size(); ++j) {
      if (i == j) continue;
      Eigen::Vector3d r = pos[i] - pos[j];
      for (int a = 0; a < 3; ++a)
        if (periodic[a]) r[a] -= period[a] * std::round(r[a] / period[a]);
      if (r.squaredNorm() < radius * radius) out.insert({i, j});
    }
  return out;
}

TEST(CellGrid, MatchesBruteForceIncludingCellFacesAndOutsiders) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 1.1);  // some particles outside [0, 1]
  const double radius = 0.13;
  const GridGeometry g =
      GridGeometry::covering({0, 0, 0}, {1, 1, 1}, radius, {false, false, false});
  std::vector<Eigen::Vector3d> pos;
  for (int i = 0; i < 1500; ++i) pos.emplace_back(u(rng), u(rng), u(rng));
  // Particles exactly on cell faces and corners.
  for (int i = 0; i <= g.n[0]; ++i) pos.emplace_back(i * g.cell.x(), 0.5, (i % 3) * g.cell.z());
  std::vector<Eigen::Vector3d> sorted;
  const Pairs got = grid_pairs(g, pos, radius, sorted);
  const Pairs want = brute_pairs(pos, radius, {0, 0, 0}, {false, false, false});
  EXPECT_EQ(got.size(), want.size());
  EXPECT_TRUE(got == want);
}

TEST(CellGrid, PeriodicAxisWrapsNeighbours) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(0, 1), uy(0, 0.45);
  const double radius = 0.15;
  const std::array<bool, 3> periodic{false, true, false};
  const GridGeometry g = GridGeometry::covering({0, 0, 0}, {1, 0.45, 1}, radius, periodic);
  ASSERT_EQ(g.n[1], 3);
  std::vector<Eigen::Vector3d> pos;
  for (int i = 0; i < 800; ++i) pos.emplace_back(ux(rng), uy(rng), ux(rng));
  pos.emplace_back(0.5, 0.0, 0.5);
  pos.emplace_back(0.5, 0.449, 0.5);  // neighbour of the previous one through the period
  std::vector<Eigen::Vector3d> sorted;
  const Pairs got = grid_pairs(g, pos, radius, sorted);
  const Pairs want = brute_pairs(pos, radius, {0, 0.45, 0}, periodic);
  EXPECT_TRUE(got == want);
  const std::uint32_t a = static_cast<std::uint32_t>(pos.size() - 2);
  EXPECT_TRUE(got.count({a, a + 1}));
}

TEST(CellGrid, SortPutsParticlesInCellOrder) {
  const GridGeometry g = GridGeometry::covering({0, 0, 0}, {1, 1, 1}, 0.25, {false, false, false});
  std::vector<Eigen::Vector3d> pos = {
      {0.9, 0.9, 0.9}, {0.1, 0.1, 0.1}, {0.6, 0.1, 0.1}, {0.1, 0.1, 0.12}};
  std::vector<std::uint32_t> order, cells, counts;
  CellGrid::sort_order(g, pos, order, cells, counts);
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order[0], 1u);  // stable: 1 before 3, same cell
  EXPECT_EQ(order[1], 3u);
  EXPECT_EQ(order[2], 2u);
  EXPECT_EQ(order[3], 0u);
}

TEST(CellGrid, ReachTwoAndACrowdedBoxMatchBruteForce) {
  // A reach-2 grid (the searches of the lists and the hull's load) with a cluster dense enough
  // that a box holds more candidates than one scan's buffer: both of its paths are taken.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1), c(0.40, 0.52);
  const double radius = 0.12;
  const GridGeometry g =
      GridGeometry::covering({0, 0, 0}, {1, 1, 1}, radius, {false, false, false}, 2);
  ASSERT_EQ(g.reach, 2);
  std::vector<Eigen::Vector3d> pos;
  for (int i = 0; i < 1200; ++i) pos.emplace_back(u(rng), u(rng), u(rng));
  for (int i = 0; i < 1500; ++i) pos.emplace_back(c(rng), c(rng), c(rng));
  std::vector<Eigen::Vector3d> sorted;
  const Pairs got = grid_pairs(g, pos, radius, sorted);
  const Pairs want = brute_pairs(pos, radius, {0, 0, 0}, {false, false, false});
  EXPECT_EQ(got.size(), want.size());
  EXPECT_TRUE(got == want);
}

TEST(CandidateScan, TheVectorTestGivesTheScalarTestsHitsAndBits) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<Eigen::Vector3d> pos;
  for (int i = 0; i < 997; ++i) pos.emplace_back(u(rng), u(rng), u(rng));
  const double* xyz = pos.data()->data();
  const auto n = static_cast<std::uint32_t>(pos.size());
  std::uniform_int_distribution<std::uint32_t> at(0, n);
  std::vector<std::uint64_t> idx_v(n + kScanSlack), idx_s(n + kScanSlack);
  std::vector<double> r2_v(n + kScanSlack), r2_s(n + kScanSlack);
  std::size_t total = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::uint32_t b = at(rng), e = at(rng);
    if (b > e) std::swap(b, e);
    if (trial % 4 == 0) e = n;                           // ends at the array's end
    if (trial % 4 == 1) e = std::min(n, b + trial % 9);  // shorter than a vector
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const double r2max = 0.02 + 0.001 * (trial % 50);
    const std::uint32_t hv = scan_candidates(xyz, pos.size(), b, e, p.x(), p.y(), p.z(), r2max,
                                             idx_v.data(), r2_v.data());
    const std::uint32_t hs =
        scan_candidates_scalar(xyz, b, e, p.x(), p.y(), p.z(), r2max, idx_s.data(), r2_s.data());
    ASSERT_EQ(hv, hs) << "range [" << b << ", " << e << ")";
    for (std::uint32_t k = 0; k < hv; ++k) {
      ASSERT_EQ(idx_v[k], idx_s[k]);
      ASSERT_EQ(std::memcmp(&r2_v[k], &r2_s[k], sizeof(double)), 0) << "r^2 of " << idx_v[k];
      const Eigen::Vector3d& x = pos[idx_v[k]];
      const double want = squared_distance(p.x() - x.x(), p.y() - x.y(), p.z() - x.z());
      ASSERT_EQ(std::memcmp(&r2_v[k], &want, sizeof(double)), 0);
      ASSERT_LT(r2_v[k], r2max);
    }
    total += hv;
  }
  EXPECT_GT(total, 1000u);  // the ranges held neighbours to compare
}

}  // namespace
}  // namespace shelter
