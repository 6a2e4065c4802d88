// `shelter sweep STUDY.json --db FILE [--jobs N] [--threads-per-job M] | --dry-run`
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "calibration_report.h"
#include "commands.h"
#include "cost/study_time.h"
#include "cost_display.h"
#include "progress_bar.h"
#include "scene/scene_json.h"
#include "scene_files.h"
#include "search/sweep_runner.h"
#include "store/store_writer.h"
#include "study/params_text.h"
#include "study/study_resolution.h"
#include "sweep_plan.h"

namespace shelter::cli {

namespace {

std::atomic<bool> g_interrupted{false};  // set by SIGINT/SIGTERM; the only process-wide state
extern "C" void on_sweep_signal(int) {
  g_interrupted.store(true);
}

// Measured on the 2-core development machine (tiny dam break, 1.2 s a trial): two jobs of one
// thread give 11% more trials per hour than one job of two threads when idle, and far more
// when the machine is busy; see docs/performance.md.
constexpr int kDefaultJobs = 2;
constexpr int kDefaultThreadsPerJob = 1;

struct SweepArgs {
  std::string study;
  std::string db;
  int jobs = 0;
  int threads_per_job = 0;
  LeaseTerms lease;
  bool quiet = false;
  bool json = false;  // --estimate as JSON
  bool dry_run = false;
  bool estimate = false;
};

void print_problems(const InputError& e) {
  for (const auto& p : e.problems())
    std::fprintf(stderr, "error: %s: %s\n", p.path.empty() ? "/" : p.path.c_str(),
                 p.message.c_str());
}

void print_trial(const SweepEvent& e, const std::vector<std::string>& record) {
  const ClaimedTrial& t = *e.trial;
  std::printf("trial %-4d %s -> ", t.number, params_text(t.params, " ").c_str());
  if (!e.outcome) {
    std::printf("complete (cached)\n");
  } else {
    const TrialOutcome& o = *e.outcome;
    std::printf("%s %.2f s", state_name(o.status), o.wall_s);
    for (const auto& [k, v] : o.metrics)
      if (record.empty() || std::find(record.begin(), record.end(), k) != record.end())
        std::printf(" %s=%.6g", k.c_str(), v);
    if (!o.reason.empty()) std::printf(" (%s)", o.reason.c_str());
    std::printf("\n");
  }
  std::fflush(stdout);
}

int sweep(const SweepArgs& a, MpiJob& mpi) {
  ResolvedStudy study;
  try {
    nlohmann::json doc = read_json_file(a.study);
    const SceneLoader loader = study_scene_loader(a.study);
    parse_study_spec(doc);  // a malformed study is refused before anything runs
    if (!a.db.empty() && !a.dry_run && !a.estimate) {  // a design tsunami: its column first
      std::optional<StudyStore> store;                 // opened only when a tsunami needs it
      const StoreOpener open = [&]() -> StudyStore& {
        if (!store) store.emplace(a.db);
        return *store;
      };
      print_base_calibrations(calibrate_study_document(
          doc, loader, open, calibration_runner(a.threads_per_job, &g_interrupted)));
    }
    study = resolve_study(parse_study_spec(doc), loader);
  } catch (const InputError& e) {
    print_problems(e);
    return kExitBadInput;
  } catch (const StoreError& e) {
    std::fprintf(stderr, "error: --db %s: %s\n", a.db.c_str(), e.what());
    return kExitError;
  }
  if (a.dry_run && !a.estimate) {
    print_sweep_plan(study);
    return kExitOk;
  }
  if (a.jobs < 0 || a.threads_per_job < 0 || !(a.lease.lease_s > 0)) {
    std::fprintf(stderr,
                 "error: --jobs, --threads-per-job: must be >= 1 (0 = default); "
                 "--lease-s: must be > 0\n");
    return kExitBadInput;
  }
  SweepPlanCost plan_cost;
  const CostModel model = cost_model_for(a.db);
  plan_cost.model = &model;
  plan_cost.jobs = a.jobs > 0 ? a.jobs : kDefaultJobs;
  plan_cost.threads_per_job = a.threads_per_job > 0 ? a.threads_per_job : kDefaultThreadsPerJob;
  if (!a.db.empty() && std::filesystem::is_regular_file(a.db)) {
    try {
      StudyStore store(a.db);
      plan_cost.stored = complete_scenes(store, study);
    } catch (const StoreError& e) {
      std::fprintf(stderr, "error: --db %s: %s\n", a.db.c_str(), e.what());
      return kExitError;
    }
  }
  if (a.estimate && a.json) {
    std::printf("%s\n", prediction_json(predict_sweep_time(study, model, plan_cost.threads_per_job,
                                                           plan_cost.jobs, plan_cost.stored))
                            .dump(2)
                            .c_str());
    return kExitOk;
  }
  if (a.estimate) {
    print_sweep_plan(study, &plan_cost);
    return kExitOk;
  }
  if (a.db.empty()) {
    std::fprintf(stderr,
                 "error: --db: required (a SQLite store; or --dry-run to list the trials)\n");
    return kExitBadInput;
  }
  SweepOptions opt;
  opt.jobs = a.jobs > 0 ? a.jobs : kDefaultJobs;
  opt.threads_per_job = a.threads_per_job > 0 ? a.threads_per_job : kDefaultThreadsPerJob;
  opt.lease = a.lease;
  opt.cancel = &g_interrupted;
  const char* where = "job(s)";
  if (RemoteRunners* ranks = mpi.runners(opt.threads_per_job)) {  // under mpirun
    opt.remote = ranks;
    opt.jobs = mpi.worker_ranks();
    where = "rank(s)";
  }
  long long failed_id = 0;
  try {
    StoreWriter writer(a.db);  // this process's one writing connection
    bool created = false;
    const std::int64_t id =
        writer.with([&](StudyStore& s) { return s.open_study(study, created); });
    failed_id = static_cast<long long>(id);
    const TrialCounts start = writer.with([&](StudyStore& s) { return s.counts(id); });
    const int to_run = start.total - start.finished();
    std::printf("study %lld %s: %d trials, %d to run (%s), %d %s x %d thread(s)\n",
                static_cast<long long>(id), study.spec.name.c_str(), start.total, to_run,
                created ? "new" : "resumed", opt.jobs, where, opt.threads_per_job);
    std::fflush(stdout);
    std::signal(SIGINT, on_sweep_signal);
    std::signal(SIGTERM, on_sweep_signal);
    const bool interactive = ProgressBar::stderr_is_terminal();
    ProgressBar bar(interactive);
    // Until a trial is done, the time to go is the prediction.
    bar.set_predicted_s(predict_sweep_time(study, model, plan_cost.threads_per_job, plan_cost.jobs,
                                           plan_cost.stored)
                            .wall_s);
    const int already = start.finished();
    opt.on_event = [&](const SweepEvent& e) {
      if (e.kind == SweepEvent::Kind::TrialRequeued) {
        std::printf("trial %-4d lost (%s): back in the queue\n", e.trial->number,
                    e.message.c_str());
        std::fflush(stdout);
        return;
      }
      const bool finished = e.kind == SweepEvent::Kind::TrialFinished;
      if (finished && interactive) std::fprintf(stderr, "\r\033[K");
      if (finished && !a.quiet) print_trial(e, study.spec.record);
      if (a.quiet || (!interactive && !finished)) return;
      char status[160];
      std::snprintf(status, sizeof(status), "done %d/%d, running %d, failed %d, unstable %d",
                    e.counts.finished(), e.counts.total, e.counts.running, e.counts.failed,
                    e.counts.unstable);
      const int done = e.counts.finished() - already;
      bar.update(to_run > 0 ? static_cast<double>(done) / to_run : 1.0, e.elapsed_s, status);
    };
    const SweepReport r = run_sweep(writer, id, opt);
    bar.done();
    std::printf(
        "study %lld %s: %d trials: %d complete, %d unstable, %d failed, %d queued; computed %d, "
        "cache hits %d, re-queued %d, lost with a runner %d, in %.2f s%s\n",
        static_cast<long long>(id), study.spec.name.c_str(), r.counts.total, r.counts.complete,
        r.counts.unstable, r.counts.failed, r.counts.queued + r.counts.cancelled, r.computed,
        r.cache_hits, r.requeued, r.runner_lost, r.wall_s,
        r.cancelled ? " (interrupted; re-run to resume)" : "");
    if (r.cancelled) return kExitCancelled;
    if (opt.remote && r.counts.queued > 0) {  // every rank was lost before the end
      std::printf(
          "study %lld %s: no rank is left to run the %d queued trial(s); run the same "
          "command again to resume\n",
          static_cast<long long>(id), study.spec.name.c_str(), r.counts.queued);
      return kExitError;
    }
    return kExitOk;
  } catch (const StoreError& e) {
    if (failed_id > 0)  // stored as the study's error: `studies show` and the API say the same
      std::printf("study %lld %s: failed: %s\n", failed_id, study.spec.name.c_str(), e.what());
    std::fprintf(stderr, "error: --db %s: %s\n", a.db.c_str(), e.what());
    return kExitError;
  }
}

}  // namespace

Runner add_sweep_command(CLI::App& app, MpiJob& mpi) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd =
      app.add_subcommand("sweep", "Run every grid point of a study into a SQLite store");
  cmd->add_option("study", args->study, "Study file (*.study.json)")->required();
  cmd->add_option("--db", args->db, "SQLite store (created when absent; not with --dry-run)");
  cmd->add_option("--jobs", args->jobs, "Trials run at once (0 = default, 2 on this machine)");
  cmd->add_option("--threads-per-job", args->threads_per_job,
                  "OpenMP threads per trial (0 = default)");
  cmd->add_option("--lease-s", args->lease.lease_s, "Lease of a running trial in seconds");
  cmd->add_flag("--quiet", args->quiet, "No per-trial lines or progress bar");
  add_estimate_flags(
      *cmd, args->estimate, args->json,
      "The plan with each trial's predicted wall time and memory and the study's "
      "wall time (calibrated by the runs in --db when given); nothing stored or run");
  cmd->add_flag("--dry-run", args->dry_run,
                "List the trials (scene hash, dp, estimated particles and steps, repeated "
                "scenes) without a store or a run");
  return [args, cmd, &mpi]() -> int { return *cmd ? sweep(*args, mpi) : -1; };
}

}  // namespace shelter::cli
