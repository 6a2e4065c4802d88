// `shelter run SCENE --out DIR [--set k=v]... [--threads N] [--vtk-every S]`
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <limits>

#include "calibration_report.h"
#include "commands.h"
#include "core/float_passes.h"
#include "cost_display.h"
#include "io/run_output.h"
#include "progress_bar.h"
#include "run/simulation.h"
#include "scene/scene_json.h"
#include "scene_files.h"
#include "store/calibration_store.h"
#include "study/scene_resolution.h"

namespace shelter::cli {

namespace {

std::atomic<bool> g_interrupted{false};  // set by SIGINT/SIGTERM; the only process-wide state
extern "C" void on_signal(int) {
  g_interrupted.store(true);
}

struct RunArgs {
  std::string scene;
  std::string out;
  std::vector<std::string> sets;
  int threads = 0;
  double vtk_every = -1;
  double max_particles = 5.0e6;
  bool quiet = false;
  bool estimate = false;          // predict the cost and stop
  std::string db;  // store whose runs calibrate the estimate, and that keeps tsunami calibrations
  bool isph_grid_search = false;  // the ISPH passes without neighbour lists (to measure against)
  bool isph_eigen_solve = false;  // the ISPH solve by Eigen's BiCGSTAB in double (the same)
  bool isph_sweep_solve = false;  // the ISPH solve with the Gauss-Seidel sweep (to measure)
  bool isph_diagonal_solve = false;  // the ISPH solve with the diagonal alone (to measure against)
  bool isph_two_level_solve = false;  // the ISPH two-grid cycle at every size (to measure)
  std::string float_build;        // the build of the float passes ("" = the fastest)
  bool body_force_pass = false;   // WCSPH: the hull's load by its own pass (to measure against)
  bool shifting_pass = false;     // shifting's gradient by its own pass (to measure against)
};

void print_problems(const InputError& e) {
  for (const auto& p : e.problems())
    std::fprintf(stderr, "error: %s: %s\n", p.path.empty() ? "/" : p.path.c_str(),
                 p.message.c_str());
}

void print_summary(const RunResult& r, const Scene& s) {
  std::printf("scene     %s (%s)\n", s.name.c_str(), r.scene_hash.substr(0, 12).c_str());
  std::printf("status    %s%s%s\n", status_name(r.status).c_str(), r.reason.empty() ? "" : ": ",
              r.reason.c_str());
  std::printf("particles fluid %zu, wall %zu, removed by outflow %zu\n", r.particles.fluid,
              r.particles.wall, r.particles.removed_by_outflow);
  std::printf("time      %.4g s simulated in %ld steps, %.3g s wall on %d thread(s)\n", r.sim_time,
              r.steps, r.wall_s, r.threads);
  std::printf("effects   ");
  for (const auto& e : r.effects_ran)
    std::printf("%s%s ", e.name.c_str(),
                e.fused_into.empty()
                    ? ("(" + std::to_string(static_cast<int>(100 * e.share + 0.5)) + "%)").c_str()
                    : "(fused)");
  std::printf("\nskipped   ");
  for (const auto& e : r.effects_skipped) std::printf("%s ", e.name.c_str());
  std::printf("\n");
  for (const auto& [k, v] : r.metrics) std::printf("metric    %s = %.6g\n", k.c_str(), v);
}

/// A design tsunami's column from the store's calibration, made there first when it has none;
/// throws InputError when the calibration cannot reach its target.
void calibrate_column(const RunArgs& a, ResolvedScene& resolved) {
  StudyStore store(a.db);
  bool reused = false;
  const TsunamiCalibration c = calibration_for(
      store, resolved.document, calibration_runner(a.threads, &g_interrupted), &reused);
  print_calibration(c, reused);
  resolved = resolve_scene(reached_scene(resolved.document, c), std::vector<Override>{}, Fidelity{},
                           SceneLimits{a.max_particles});
}

int run(const RunArgs& a) {
  ResolvedScene resolved;
  try {
    std::vector<Override> overrides;
    for (const auto& s : a.sets) overrides.push_back(parse_override(s));
    if (a.vtk_every >= 0) overrides.push_back({"/output/vtk_every", a.vtk_every});
    resolved = resolve_scene(read_json_file(resolve_scene_path(a.scene)), overrides, Fidelity{},
                             SceneLimits{a.max_particles});
  } catch (const InputError& e) {
    print_problems(e);
    return kExitBadInput;
  }
  if (a.threads < 0) {
    std::fprintf(stderr, "error: --threads: must be >= 0 (0 = all cores)\n");
    return kExitBadInput;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (!a.estimate && needs_calibration(resolved.document)) {
    if (a.db.empty()) {
      std::fprintf(stderr,
                   "note: the design tsunami's column is Ritter's first guess; give --db FILE to "
                   "calibrate it from short runs (kept in that store)\n");
    } else {
      try {
        calibrate_column(a, resolved);
      } catch (const InputError& e) {
        print_problems(e);
        return kExitBadInput;
      } catch (const StoreError& e) {
        std::fprintf(stderr, "error: --db: %s\n", e.what());
        return kExitError;
      }
      if (g_interrupted.load()) return kExitCancelled;
    }
  }
  const Scene& scene = resolved.scene;
  if (a.estimate) {
    const int threads = resolve_threads(a.threads);
    std::printf("scene     %s (%s)\n", scene.name.c_str(), scene.hash.substr(0, 12).c_str());
    print_prediction(cost_model_for(a.db).predict(scene, threads), threads);
    return kExitOk;
  }
  if (a.out.empty()) {
    std::fprintf(stderr, "error: --out: required (an output directory), or --estimate\n");
    return kExitBadInput;
  }
  if (!a.float_build.empty() && !float_build_named(a.float_build)) {
    std::fprintf(stderr, "error: --float-build: '%s' is not a build this CPU runs (%s)\n",
                 a.float_build.c_str(), float_build_names().c_str());
    return kExitBadInput;
  }
  RunOptions opt;
  opt.threads = a.threads;
  opt.output_dir = a.out;
  opt.cancel = &g_interrupted;
  opt.isph_pair_lists = !a.isph_grid_search;
  opt.isph_float_operator = !a.isph_eigen_solve;
  opt.isph_sweep = a.isph_sweep_solve;
  if (a.isph_diagonal_solve) opt.isph_two_level_from = std::numeric_limits<long>::max();
  if (a.isph_two_level_solve) opt.isph_two_level_from = 0;
  opt.float_build = a.float_build;
  opt.body_force_pass = a.body_force_pass;
  opt.shifting_pass = a.shifting_pass;
  ProgressBar bar(ProgressBar::stderr_is_terminal());
  opt.progress_every_s = ProgressBar::stderr_is_terminal() ? 0.25 : 5.0;
  if (!a.quiet)
    opt.on_progress = [&](const Progress& p) {
      char status[128];
      std::snprintf(status, sizeof(status), "t = %.4f / %.4g s, %ld steps, %.0f steps/s", p.t,
                    p.t_end, p.steps, p.wall_s > 0 ? p.steps / p.wall_s : 0.0);
      bar.update(p.t / p.t_end, p.wall_s, status);
    };
  RunResult result = run_scene(scene, opt);
  bar.done();
  try {
    write_run_outputs(a.out, result, scene);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: writing results to %s: %s\n", a.out.c_str(), e.what());
    return kExitError;
  }
  print_summary(result, scene);
  std::printf("wrote     %s/summary.json, %s/series.csv\n", a.out.c_str(), a.out.c_str());
  switch (result.status) {
    case RunStatus::Ok:
      return kExitOk;
    case RunStatus::Unstable:
      return kExitUnstable;
    case RunStatus::Timeout:
      return kExitTimeout;
    case RunStatus::Cancelled:
      return kExitCancelled;
  }
  return kExitError;
}

}  // namespace

Runner add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd =
      app.add_subcommand("run", "Simulate one scene and write summary.json, series.csv");
  cmd->add_option("scene", args->scene, "Scene file, or the name of a preset")->required();
  cmd->add_option("--out", args->out, "Output directory (required unless --estimate)");
  cmd->add_option("--set", args->sets, "Override a scene field: /json/pointer=value (repeatable)");
  cmd->add_option("--threads", args->threads, "OpenMP threads (0 = all cores)");
  cmd->add_option("--vtk-every", args->vtk_every, "VTK snapshot interval in seconds (0 = none)");
  cmd->add_option("--max-particles", args->max_particles,
                  "Refuse scenes estimated above this many particles");
  cmd->add_flag("--quiet", args->quiet, "No progress output");
  cmd->add_flag("--isph-grid-search", args->isph_grid_search,
                "ISPH: every pass searches the cell grids instead of the step's neighbour lists "
                "(the older, slower path with the same results; for speed comparisons)");
  cmd->add_flag(
      "--isph-eigen-solve", args->isph_eigen_solve,
      "ISPH: the Poisson solve by Eigen's BiCGSTAB in double instead of the "
      "single-precision matrix on the run's threads (the older path; for speed comparisons)");
  cmd->add_flag("--isph-sweep-solve", args->isph_sweep_solve,
                "ISPH: the single-precision Poisson solve preconditioned by a symmetric "
                "Gauss-Seidel sweep instead of the diagonal (half the iterations, not yet faster; "
                "for speed comparisons)");
  cmd->add_flag("--isph-diagonal-solve", args->isph_diagonal_solve,
                "ISPH: the single-precision Poisson solve preconditioned by the diagonal alone "
                "at every size, not by the two-grid cycle from 100,000 unknowns on (the older "
                "path; for speed comparisons)");
  cmd->add_flag("--isph-two-level-solve", args->isph_two_level_solve,
                "ISPH: the two-grid cycle at every size, below 100,000 unknowns too (for speed "
                "comparisons)")
      ->excludes("--isph-diagonal-solve");
  cmd->add_flag("--body-force-pass", args->body_force_pass,
                "WCSPH: the hull's load by its own search round each hull particle instead of "
                "the reaction the pair loop keeps (the older path, the same sum in another "
                "order; for speed comparisons)");
  cmd->add_flag("--shifting-pass", args->shifting_pass,
                "Particle shifting: its concentration gradient by a pass of its own over the "
                "neighbours instead of in the divergence pass that flags the free surface (the "
                "older path, the same sums; for speed comparisons)");
  cmd->add_option("--float-build", args->float_build,
                  "Single precision: the build of the float passes (avx512, avx2, neon, portable, "
                  "avx512-intrinsics: the older hand-written one), to compare them; default the "
                  "fastest this CPU runs");
  cmd->add_flag("--estimate", args->estimate,
                "Print the predicted particles, steps, memory and wall time; do not simulate");
  cmd->add_option("--db", args->db,
                  "A store: with --estimate, its runs calibrate the rate (else the built-in one); "
                  "for a design tsunami, where its column's calibration is kept (made there once)");
  return [args, cmd]() -> int { return *cmd ? run(*args) : -1; };
}

}  // namespace shelter::cli
