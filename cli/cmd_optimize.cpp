// `shelter optimize STUDY.json --db FILE [--threads N] [--quiet]`
#include <atomic>
#include <csignal>
#include <cstdio>

#include "commands.h"
#include "optimize_report.h"
#include "optimize_runner.h"
#include "progress_bar.h"
#include "scene_files.h"
#include "store_writer.h"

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
  bool quiet = false;
};

int optimize(const OptimizeArgs& a) {
  ResolvedOptimizeStudy study;
  try {
    const auto loader = study_scene_loader(a.study);
    study = resolve_optimize_study(parse_optimize_spec(read_json_file(a.study)), loader);
  } catch (const InputError& e) {
    for (const auto& p : e.problems())
      std::fprintf(stderr, "error: %s: %s\n", p.path.empty() ? "/" : p.path.c_str(),
                   p.message.c_str());
    return kExitBadInput;
  }
  if (a.threads < 0) {
    std::fprintf(stderr, "error: --threads: must be >= 1 (0 = all cores)\n");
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
    OptimizeRunOptions options;
    options.threads = a.threads;
    options.cancel = &g_stop;
    options.on_open = [&](std::int64_t id, bool created) {
      study_id = static_cast<long long>(id);
      std::printf("study %lld %s (%s): %s, %zu run(s) of at most %d evaluations, refine %d\n",
                  static_cast<long long>(id), spec.name.c_str(), created ? "new" : "resumed",
                  spec.algorithm.c_str(), spec.combinations(),
                  spec.variables.empty() ? 1 : spec.max_evals, spec.refine_best);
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
    return run.report.status == "cancelled" ? kExitCancelled : kExitOk;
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

Runner add_optimize_command(CLI::App& app) {
  auto args = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "optimize", "Optimise a design with NLopt, every evaluation a trial in a SQLite store");
  cmd->add_option("study", args->study, "Study file (*.study.json, kind optimize)")->required();
  cmd->add_option("--db", args->db, "SQLite store (created when absent)")->required();
  cmd->add_option("--threads", args->threads, "OpenMP threads per simulation (0 = all cores)");
  cmd->add_flag("--quiet", args->quiet, "No per-evaluation lines or progress bar");
  return [args, cmd]() -> int { return *cmd ? optimize(*args) : -1; };
}

}  // namespace shelter::cli
