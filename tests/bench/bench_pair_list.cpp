// The neighbour search of the incompressible scheme's lists: the candidate test a SIMD vector
// at a time (scan_candidates, the default) against the scalar test it replaced, over every row of
// every point's search box; and the fluid list found from both sides (PairList::build, the
// default) against each pair found once and turned round (PairList::build_own, the path before).
// The particles: a jittered lattice at spacing DP of the size of the seed's fixed rectangle's fluid
// (39,600 particles at dp 0.02 m, 66 x 30 x 20), sorted by cell on the grid the scheme uses (cells
// of h, reach 2, h = 1.3 dp). Each is timed ROUNDS times alternating, and the fastest is printed.
//
// Usage: bench_pair_list [DP [THREADS [ROUNDS]]]   (defaults 0.02 m, 2 threads, 5 rounds)
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "core/candidate_scan.h"
#include "core/cell_grid.h"
#include "core/kernel_wendland.h"
#include "core/pair_list.h"

namespace {

using namespace shelter;

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
  const double dp = argc > 1 ? std::atof(argv[1]) : 0.02;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  const int rounds = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  const double h = 1.3 * dp;
  const KernelWendland kernel(h);
  // The seed's fluid block (1.32 x 0.6 x 0.4 m) at this spacing.
  const int nx = static_cast<int>(1.32 / dp), ny = static_cast<int>(0.6 / dp),
            nz = static_cast<int>(0.4 / dp);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.1 * dp, 0.1 * dp);
  std::vector<Eigen::Vector3d> pos;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        pos.emplace_back(x * dp + jitter(rng), y * dp + jitter(rng), z * dp + jitter(rng));
  const GridGeometry g = GridGeometry::covering(
      Eigen::Vector3d::Constant(-2 * dp),
      Eigen::Vector3d(nx * dp, ny * dp, nz * dp) + Eigen::Vector3d::Constant(2 * dp),
      kernel.support(), {false, false, false}, 2);
  std::vector<std::uint32_t> order, cell_of, counts;
  CellGrid::sort_order(g, pos, order, cell_of, counts);
  std::vector<Eigen::Vector3d> sorted(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) sorted[i] = pos[order[i]];
  pos.swap(sorted);
  CellGrid grid;
  grid.bin_sorted(g, pos);
  const double r2max = kernel.support() * kernel.support();
  std::printf("%zu particles at dp %.4f m, cells %.4f m (reach %d), %d threads\n", pos.size(), dp,
              g.cell.x(), g.reach, threads);

  // Every row of every point's box, scanned by one test or the other (one thread).
  auto scan_all = [&](bool vector, std::size_t& candidates) {
    std::vector<std::uint64_t> idx(4096);
    std::vector<double> r2(4096);
    std::size_t hits = 0;
    candidates = 0;
    const int k = g.reach;
    for (const Eigen::Vector3d& p : pos) {
      const int cx = g.coord(p.x(), 0), cy = g.coord(p.y(), 1), cz = g.coord(p.z(), 2);
      const int x0 = std::max(cx - k, 0), x1 = std::min(cx + k, g.n[0] - 1);
      for (int z = std::max(cz - k, 0); z <= std::min(cz + k, g.n[2] - 1); ++z)
        for (int y = std::max(cy - k, 0); y <= std::min(cy + k, g.n[1] - 1); ++y) {
          const std::uint32_t b = grid.start(g.index(x0, y, z)),
                              e = grid.start(g.index(x1, y, z) + 1);
          candidates += e - b;
          hits += vector ? scan_candidates(pos.data()->data(), pos.size(), b, e, p.x(), p.y(),
                                           p.z(), r2max, idx.data(), r2.data())
                         : scan_candidates_scalar(pos.data()->data(), b, e, p.x(), p.y(), p.z(),
                                                  r2max, idx.data(), r2.data());
        }
    }
    return hits;
  };
  double best[4] = {1e30, 1e30, 1e30, 1e30};
  std::size_t candidates = 0, hits[2] = {0, 0}, pairs[2] = {0, 0};
  PairList own, both;
  for (int r = 0; r < rounds; ++r) {
    for (int v = 0; v < 2; ++v) {
      const auto t = std::chrono::steady_clock::now();
      hits[v] = scan_all(v == 1, candidates);
      best[v] = std::min(best[v], ms_since(t));
    }
    auto t = std::chrono::steady_clock::now();
    own.build_own(grid, pos, kernel, threads);
    best[2] = std::min(best[2], ms_since(t));
    t = std::chrono::steady_clock::now();
    both.build(pos, grid, pos, kernel, threads);
    best[3] = std::min(best[3], ms_since(t));
    pairs[0] = own.pairs();
    pairs[1] = both.pairs();
  }
  std::printf(
      "candidate test, 1 thread: scalar %.2f ms, vector %.2f ms (%.2fx); %zu candidates, "
      "%zu and %zu hits, %.2f and %.2f ns a candidate\n",
      best[0], best[1], best[0] / best[1], candidates, hits[0], hits[1],
      1e6 * best[0] / static_cast<double>(candidates),
      1e6 * best[1] / static_cast<double>(candidates));
  std::printf(
      "fluid list, %d threads: each pair once and turned round (build_own) %.2f ms, from "
      "both sides (build) %.2f ms (%.2fx); %zu and %zu pairs\n",
      threads, best[2], best[3], best[2] / best[3], pairs[0], pairs[1]);
  return 0;
}
