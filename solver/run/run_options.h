#pragma once
/// How a run is driven: threads, output directory, progress and cancellation.
#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>

namespace shelter {

/// Progress of a running simulation, reported to the caller.
struct Progress {
  double t = 0;       ///< simulated time (s)
  double t_end = 0;   ///< end time (s)
  long steps = 0;     ///< steps so far
  double wall_s = 0;  ///< wall time so far (s)
};

struct SimState;
struct PressureSystem;

/// Asked after every step with the state reached: a reason to end the run there (status
/// cancelled, with that reason), or nothing to go on.
using StopHook = std::function<std::optional<std::string>(const SimState&)>;

/// Options of one run that are not part of the scene (and so not part of its hash).
struct RunOptions {
  int threads = 0;                                   ///< OpenMP threads; 0 = all cores
  std::string output_dir;                            ///< where VTK snapshots go ("" = no files)
  double progress_every_s = 0.5;                     ///< wall seconds between progress callbacks
  std::function<void(const Progress&)> on_progress;  ///< optional progress callback
  const std::atomic<bool>* cancel = nullptr;         ///< set to true to stop the run
  /// Past this instant the run ends cancelled, as if the cancel flag were set.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  StopHook stop_after_step;  ///< optional: asked after the budget checks of each step
  /// ISPH: the passes of a step read neighbour lists found once (false: each pass searches the
  /// cell grids, the path before the lists, kept to measure against; the results are the same)
  bool isph_pair_lists = true;
  /// ISPH: the Poisson solve streams its matrix in single precision on the run's threads
  /// (false: Eigen's BiCGSTAB in double, the path before it, kept to measure against)
  bool isph_float_operator = true;
  /// ISPH: that single-precision solve preconditioned by a symmetric Gauss-Seidel sweep
  /// (solve_bicgstab_sgs: half the iterations, no faster yet, docs/performance.md) instead of
  /// by the diagonal
  bool isph_sweep = false;
  /// ISPH: that single-precision solve is preconditioned by the two-grid cycle over the coarse
  /// space of its matrix (core/coarse_space.h) for systems of at least this many unknowns, by
  /// the diagonal alone below (where the cycle's set-up costs more than it saves,
  /// docs/performance.md); 0: every system; std::numeric_limits<long>::max(): none, the path
  /// before it, kept to measure against
  long isph_two_level_from = 100000;
  /// WCSPH: the hull's load by its own pass over the hull's particles and their fluid neighbours
  /// (the path before the pair loop kept the hull's reaction, kept to measure against; the same
  /// sum in another order, and in double where the pair loop is in float)
  bool body_force_pass = false;
  /// Particle shifting: its concentration gradient by a pass of its own over the neighbours
  /// (the path before the divergence pass that flags the free surface summed it too, kept to
  /// measure against; the same sums, bit for bit)
  bool shifting_pass = false;
  /// Single precision: the build of the float passes to run, by name ("avx2", "avx512",
  /// "portable", ...: float_build_named in core/float_passes.h); empty = the fastest this CPU runs
  std::string float_build;
  /// ISPH: called with each step's Poisson system before it is solved (for benchmarks that time
  /// solvers on the same systems, and for analysis); none by default
  std::function<void(const PressureSystem&)> on_pressure_system;
};

/// What the effect registry may look at when deciding and building effects.
struct Scene;
/// The scene and the run options, together.
struct RunContext {
  const Scene& scene;         ///< the validated scene
  const RunOptions& options;  ///< options of this run
};

}  // namespace shelter
