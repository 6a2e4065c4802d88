// `shelter optimize STUDY.json --db FILE [--jobs N] [--threads N] [--quiet]`, also under mpirun
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <optional>

#include "calibration_report.h"
#include "commands.h"
#include "cost/study_time.h"
#include "cost_display.h"
#include "optimize_report.h"
#include "progress_bar.h"
#include "run/simulation.h"
#include "scene_files.h"
#include "search/optimize_runner.h"
#include "store/store_writer.h"

namespace shelter::cli {

namespace {

std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM; the only process-wide state here
extern "C" void on_optimize_signal(int) {
  g_stop.store(true);
}

struct OptimizeArgs {
  std::string study;
  std::string db;
  int threads = 0;
  int jobs = 1;
  bool quiet = false;
  bool estimate = false;
  bool json = false;  // --estimate as JSON
};

/// The predicted cost of a whole optimisation (study_time.h); prints each combination's line
/// and the totals when `print`. Returns the expected wall time (s).
double optimize_estimate(const ResolvedOptimizeStudy& study, const CostModel& model, int threads,
                         int jobs, bool print) {
  const OptimizeSpec& spec = study.spec;
  const StudyTime t = predict_optimize_time(study, model, threads, jobs);
  if (!print) return t.expected_wall_s();
  const int per_run = evaluations_per_combination(spec);
  const std::size_t stride = spec.refine_best > 0 ? 2 : 1;  // search[, refine] per combination
  for (std::size_t i = 0; i < study.initial_scenes.size(); ++i) {
    const CostPrediction p = model.predict(study.initial_scenes[i].parsed, threads);
    if (i % stride == 0)
      std::printf("combination %zu: ~%.0f particles, ~%.0f steps, %s an evaluation x %d\n",
                  i / stride, p.size.particles, p.size.steps, predicted_text(p.seconds).c_str(),
                  per_run);
    else
      std::printf("combination %zu refined: ~%.0f particles, ~%.0f steps, %s a design\n",
                  i / stride, p.size.particles, p.size.steps, predicted_text(p.seconds).c_str());
  }
  for (const TrialPoint& p : study.scenario_scenes) {
    const CostPrediction c = model.predict(p.parsed, threads);
    std::printf(
        "scenario %s: ~%.0f particles, ~%.0f steps, %s a design (every evaluation runs "
        "each scenario)\n",
        p.params.value("scenario", std::string("?")).c_str(), c.size.particles, c.size.steps,
        predicted_text(c.seconds).c_str());
  }
  std::printf(
      "estimate: %zu combination(s) x %d evaluations: %s; refine %d design(s): %s; in all %s "
      "on %d thread(s), wall %s at %d at once, peak ~%.0f MB a simulation (rate: %s; nothing "
      "stored or run)\n",
      spec.combinations(), per_run, predicted_text(t.search_s).c_str(), spec.refine_best,
      predicted_text(t.refine_s).c_str(), predicted_text(t.total_s).c_str(), threads,
      predicted_text(t.wall_s).c_str(), jobs, t.peak_mb, t.basis.c_str());
  if (!study.verify_scenes.empty())
    std::printf(
        "          verify %d design(s) at %zu spacings%s: %s of it (the search's and the "
        "refinement's own spacings are cache hits)\n",
        spec.verify_designs, spec.verify.size(), spec.verify_scatter ? " and a scatter run" : "",
        predicted_text(t.verify_s).c_str());
  if (t.budget_s && *t.budget_s < t.wall_s)
    std::printf("          the study's max_wall_s of %s stops it sooner\n",
                format_duration(*t.budget_s).c_str());
  return t.expected_wall_s();
}

int optimize(const OptimizeArgs& a, MpiJob& mpi) {
  ResolvedOptimizeStudy study;
  try {
    const SceneLoader loader = study_scene_loader(a.study);
    nlohmann::json doc = read_json_file(a.study);
    parse_optimize_spec(doc);            // a malformed study is refused before anything runs
    if (!a.db.empty() && !a.estimate) {  // a design tsunami: its column first
      std::optional<StudyStore> store;   // opened only when a tsunami needs it
      const StoreOpener open = [&]() -> StudyStore& {
        if (!store) store.emplace(a.db);
        return *store;
      };
      print_base_calibrations(
          calibrate_study_document(doc, loader, open, calibration_runner(a.threads, &g_stop)));
    }
    study = resolve_optimize_study(parse_optimize_spec(doc), loader);
  } catch (const InputError& e) {
    for (const auto& p : e.problems())
      std::fprintf(stderr, "error: %s: %s\n", p.path.empty() ? "/" : p.path.c_str(),
                   p.message.c_str());
    return kExitBadInput;
  } catch (const StoreError& e) {
    std::fprintf(stderr, "error: --db %s: %s\n", a.db.c_str(), e.what());
    return kExitError;
  }
  if (a.threads < 0) {
    std::fprintf(stderr, "error: --threads: must be >= 1 (0 = all cores)\n");
    return kExitBadInput;
  }
  if (a.jobs < 1) {
    std::fprintf(stderr, "error: --jobs: must be >= 1\n");
    return kExitBadInput;
  }
  // Side by side, the cores are shared out unless --threads says otherwise.
  const int threads =
      a.threads > 0 ? a.threads : std::max(1, resolve_threads(0) / std::max(1, a.jobs));
  const int at_once = mpi.worker_ranks() > 0 ? mpi.worker_ranks() : a.jobs;
  if (a.estimate && a.json) {
    std::printf("%s\n", prediction_json(
                            predict_optimize_time(study, cost_model_for(a.db), threads, at_once))
                            .dump(2)
                            .c_str());
    return kExitOk;
  }
  if (a.estimate) {
    optimize_estimate(study, cost_model_for(a.db), threads, at_once, true);
    return kExitOk;
  }
  if (a.db.empty()) {
    std::fprintf(stderr, "error: --db: required (a SQLite store), or --estimate\n");
    return kExitBadInput;
  }
  const OptimizeSpec& spec = study.spec;
  long long study_id = 0;
  try {
    StoreWriter writer(a.db);  // this process's one writing connection
    std::signal(SIGINT, on_optimize_signal);
    std::signal(SIGTERM, on_optimize_signal);
    const bool interactive = ProgressBar::stderr_is_terminal();
    ProgressBar bar(interactive);
    // the model's ETA until the first evaluation has run and its own rate is known
    bar.set_predicted_s(optimize_estimate(study, cost_model_for(a.db), threads,
                                          mpi.worker_ranks() > 0 ? mpi.worker_ranks() : a.jobs,
                                          false));
    if (!a.quiet)
      bar.update(0.0, 0.0, "starting: the ETA is the cost model's until an evaluation ends");
    OptimizeRunOptions options;
    options.threads = threads;
    options.jobs = a.jobs;
    options.cancel = &g_stop;
    std::string where = std::to_string(a.jobs) + " at once";
    if (RemoteRunners* ranks = mpi.runners(threads)) {  // under mpirun
      options.remote = ranks;
      options.jobs = mpi.worker_ranks();
      where = "on " + std::to_string(options.jobs) + " rank(s)";
    }
    options.on_open = [&](std::int64_t id, bool created) {
      study_id = static_cast<long long>(id);
      std::printf(
          "study %lld %s (%s): %s, %zu run(s) of at most %d evaluations, refine %d; "
          "evaluations %s, %d thread(s) each\n",
          static_cast<long long>(id), spec.name.c_str(), created ? "new" : "resumed",
          spec.algorithm.c_str(), spec.runs(), spec.variables.empty() ? 1 : spec.max_evals,
          spec.refine_best, where.c_str(), threads);
      std::fflush(stdout);
    };
    options.on_evaluation = [&](const Evaluation& e, const OptimizeProgress& p) {
      if (interactive) std::fprintf(stderr, "\r\033[K");
      if (a.quiet) return;
      print_evaluation(e, spec);
      char status[160];
      if (p.best_feasible)
        std::snprintf(status, sizeof(status), "evaluations %d/%d, best feasible %.6g",
                      p.evaluations, p.planned, *p.best_feasible);
      else
        std::snprintf(status, sizeof(status), "evaluations %d/%d, no feasible design yet",
                      p.evaluations, p.planned);
      bar.update(static_cast<double>(p.evaluations) / p.planned, p.elapsed_s, status);
    };
    const OptimizeRun run = run_optimize_study(writer, study, options);
    bar.done();
    print_report(run.report, spec, static_cast<long long>(run.study_id), run.replayed);
    if (run.runner_lost > 0)
      std::printf("%d evaluation(s) lost with their rank and run again on another\n",
                  run.runner_lost);
    return run.report.status == StudyState::Cancelled ? kExitCancelled : kExitOk;
  } catch (const std::exception& e) {
    if (study_id == 0) {
      std::fprintf(stderr, "error: --db %s: %s\n", a.db.c_str(), e.what());
    } else {  // stored: `studies show` and the API say the same
      std::fprintf(stderr, "\n");
      std::printf("study %lld %s: failed: %s\n", study_id, spec.name.c_str(), e.what());
    }
    return kExitError;
  }
}

}  // namespace

Runner add_optimize_command(CLI::App& app, MpiJob& mpi) {
  auto args = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "optimize", "Optimise a design with NLopt, every evaluation a trial in a SQLite store");
  cmd->add_option("study", args->study, "Study file (*.study.json, kind optimize)")->required();
  cmd->add_option("--db", args->db, "SQLite store (created when absent)");
  add_estimate_flags(*cmd, args->estimate, args->json,
                     "Print the predicted wall time and memory (calibrated by the runs in --db "
                     "when given); nothing stored or run");
  cmd->add_option("--jobs", args->jobs,
                  "Evaluations run at once: the combinations' NLopt runs and the refined designs "
                  "side by side (the answer does not depend on it; under mpirun, the ranks)");
  cmd->add_option("--threads", args->threads,
                  "OpenMP threads per simulation (0 = the cores shared out over --jobs)");
  cmd->add_flag("--quiet", args->quiet, "No per-evaluation lines or progress bar");
  return [args, cmd, &mpi]() -> int {
    if (!*cmd) return -1;
    return optimize(*args, mpi);
  };
}

}  // namespace shelter::cli
