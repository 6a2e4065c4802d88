// The pressure Poisson solve of the incompressible scheme on the same systems: the diagonal
// preconditioner in single precision (the default below 100,000 unknowns) against the one it
// replaced (Eigen's in double), the Gauss-Seidel sweep (solve_bicgstab_sgs) and the two-grid cycle
// over the matrix's aggregates (core/coarse_space.h, the default from 100,000 unknowns on): the
// seed's fixed rectangle (`paper_rect_fixed`, ISPH) is run to the bore's impact, every tenth step's
// system (or every KEEP_EVERY-th) (matrix, right-hand side, warm start) is kept, and each solver
// then solves every kept system from its warm start. Reported per solver: iterations and
// milliseconds per solve (the fastest of three passes over the systems), and the largest difference
// between the two answers relative to the pressure's norm.
//
// Usage: bench_ppe_solve [DP [END_S [THREADS [KEEP_EVERY]]]]   (defaults 0.02 m, 0.6 s, 2 threads,
// every 10th system)
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/bicgstab_sgs.h"
#include "core/coarse_space.h"
#include "core/sparse_rows.h"
#include "run/simulation.h"
#include "scene/scene_json.h"

namespace {

using namespace shelter;

struct Kept {
  SparseRowMatrix A;
  Eigen::VectorXd b, guess;
  SweepGroups groups;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
  const double dp = argc > 1 ? std::atof(argv[1]) : 0.02;
  const double end = argc > 2 ? std::atof(argv[2]) : 0.6;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 2;
  const long keep_every = argc > 4 ? std::max(1L, std::atol(argv[4])) : 10;
  std::ifstream in(std::string(SHELTER_SCENES_DIR) + "/paper_rect_fixed.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["resolution"]["dp"] = dp;
  j["time"]["end"] = end;
  j["fluid"]["scheme"] = "isph";
  const Scene scene = parse_scene(j);
  std::vector<Kept> kept;
  long seen = 0;
  RunOptions opt;
  opt.threads = threads;
  opt.isph_sweep = true;  // so that each system comes with its sweep's slabs
  opt.on_pressure_system = [&](const PressureSystem& s) {
    if (seen++ % keep_every == 0)
      kept.push_back({s.A, s.b, s.guess, s.groups ? *s.groups : SweepGroups{}});
  };
  const RunResult r = run_scene(scene, opt);
  std::printf(
      "paper_rect_fixed ISPH dp %.4f m to %.2f s on %d threads: %s, %ld steps, %zu systems kept\n",
      dp, end, threads, r.status == RunStatus::Ok ? "ok" : "not ok", static_cast<long>(r.steps),
      kept.size());
  if (kept.empty()) return 1;
  long unknowns = 0, nonzeros = 0;
  for (const Kept& k : kept) {
    unknowns = std::max<long>(unknowns, k.A.rows());
    nonzeros = std::max<long>(nonzeros, k.A.nonZeros());
  }
  std::printf("largest system: %ld unknowns, %ld nonzeros\n", unknowns, nonzeros);
  Eigen::setNbThreads(threads);
  BicgstabWorkspace w;
  SgsWorkspace ws;
  // Solver 0: Eigen, double, diagonal; 1: single precision, diagonal; 2: single, the sweep.
  CoarseSpace coarse;
  constexpr int kSolvers = 4;
  const char* names[kSolvers] = {
      "Eigen BiCGSTAB, diagonal, double (oldest)", "solve_bicgstab_float, diagonal",
      "solve_bicgstab_sgs, Gauss-Seidel sweep", "solve_bicgstab_float, two-level"};
  std::vector<Eigen::VectorXd> answer[kSolvers];
  for (auto& a : answer) a.resize(kept.size());
  auto pass = [&](int solver, long& iterations) {
    iterations = 0;
    const auto t = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < kept.size(); ++k) {
      Eigen::VectorXd x = kept[k].guess;
      const LinearSolve s =
          solver == 3
              ? solve_bicgstab_float(kept[k].A, kept[k].b, x, 1e-6, 2000, threads, w, &coarse)
          : solver == 2
              ? solve_bicgstab_sgs(kept[k].A, kept[k].b, x, 1e-6, 2000, threads, kept[k].groups, ws)
          : solver == 1 ? solve_bicgstab_float(kept[k].A, kept[k].b, x, 1e-6, 2000, threads, w)
                        : solve_bicgstab(kept[k].A, kept[k].b, x, 1e-6, 2000);
      if (!s.converged) std::printf("solver %d did not converge on system %zu\n", solver, k);
      iterations += s.iterations;
      answer[solver][k] = x;
    }
    return seconds_since(t);
  };
  double best[kSolvers] = {1e300, 1e300, 1e300, 1e300};
  long iterations[kSolvers] = {0, 0, 0, 0};
  for (int round = 0; round < 3; ++round)
    for (int f = 0; f < kSolvers; ++f) best[f] = std::min(best[f], pass(f, iterations[f]));
  double worst[kSolvers] = {0, 0, 0, 0};
  for (int f = 1; f < kSolvers; ++f)
    for (std::size_t k = 0; k < kept.size(); ++k)
      worst[f] = std::max(
          worst[f], (answer[f][k] - answer[0][k]).norm() / std::max(answer[0][k].norm(), 1e-300));
  const double n = static_cast<double>(kept.size());
  std::printf("%-46s %10s %10s %12s %14s\n", "solver", "iter/solve", "ms/solve", "speed-up",
              "|x - x_eigen|");
  for (int f = 0; f < kSolvers; ++f)
    std::printf("%-46s %10.1f %10.2f %11.2fx %14.2e\n", names[f], iterations[f] / n,
                1e3 * best[f] / n, best[0] / best[f], worst[f]);
  std::printf("the sweep against the single-precision diagonal solve: %.2fx\n", best[1] / best[2]);
  std::printf("the two-level against the single-precision diagonal solve: %.2fx\n",
              best[1] / best[3]);
  return 0;
}
