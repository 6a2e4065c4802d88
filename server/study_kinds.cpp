#include "study_kinds.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "scene/scene_json.h"
#include "search/optimize_runner.h"
#include "search/sweep_runner.h"
#include "store/calibration_store.h"
#include "store/search_trials.h"
#include "study/optimize_resolution.h"
#include "study/optimize_spec.h"
#include "study/study_spec.h"

namespace shelter {

namespace {

/// The server runs no calibration of its own: a study whose design tsunami has no column yet is
/// refused, with how to make one, rather than run on Ritter's first guess.
void refuse_uncalibrated(const std::vector<TrialPoint>& points) {
  for (const auto& p : points)
    if (needs_calibration(p.scene))
      throw InputError(std::vector<InputProblem>{
          {"/base_scene",
           "asks for a design tsunami whose column is not calibrated, and the server runs no "
           "calibration: run the study once with `shelter sweep` or `shelter optimize` and "
           "--db on this store (or `shelter run SCENE --db`), or give the column as the "
           "override /tsunami/column {height_m, gate_x_m}"}});
}

StudyPlan plan_sweep(const nlohmann::json& doc, const SceneLoader& load) {
  // No particle cap here: the server's cost cap (422) is the one gate on size.
  auto study = std::make_shared<ResolvedStudy>(
      resolve_study(parse_study_spec(doc), load, SceneLimits::unlimited()));
  refuse_uncalibrated(study->points);
  StudyPlan plan;
  plan.name = study->spec.name;
  plan.points = study->points;
  plan.create = [study](StudyStore& store, bool& created) {
    return store.open_study(*study, created);
  };
  plan.predict = [study](StudyStore& store, const CostModel& model, int threads, int jobs) {
    return predict_sweep_time(*study, model, threads, jobs, complete_scenes(store, *study));
  };
  return plan;
}

void run_sweep_job(StoreWriter& writer, std::int64_t id, const JobControl& control,
                   const SceneLoader&) {
  SweepOptions options;
  options.jobs = 1;
  options.threads_per_job = control.threads_per_trial;
  options.lease = control.lease;
  options.cancel = control.cancel;
  options.drain = control.drain;
  if (control.remote) {
    options.remote = control.remote;
    options.jobs = std::max(1, control.remote_slots);
  }
  run_sweep(writer, id, options);
}

bool sweep_needs_run(StudyStore& store, const StudyRecord& s) {
  const TrialCounts c = store.counts(s.id);
  return s.status != StudyState::Failed &&
         c.finished() < c.total;  // a failed one waits for a retry
}

bool sweep_interrupted(StudyStore& store, const StudyRecord& s) {
  const TrialCounts c = store.counts(s.id);
  return s.status != StudyState::Failed && c.queued + c.running > 0;
}

StudyPlan plan_optimize(const nlohmann::json& doc, const SceneLoader& load) {
  auto study = std::make_shared<ResolvedOptimizeStudy>(
      resolve_optimize_study(parse_optimize_spec(doc), load));
  refuse_uncalibrated(study->initial_scenes);
  refuse_uncalibrated(study->scenario_scenes);
  StudyPlan plan;
  plan.name = study->spec.name;
  // The cost cap judges the very scenes the first evaluations run: the initial design of each
  // combination at the search fidelity and, when refining, at the refine fidelity, and the
  // initial design at each verify spacing.
  plan.points = study->initial_scenes;
  plan.points.insert(plan.points.end(), study->verify_scenes.begin(), study->verify_scenes.end());
  plan.points.insert(plan.points.end(), study->scenario_scenes.begin(),
                     study->scenario_scenes.end());
  plan.create = [study](StudyStore& store, bool& created) {
    return SearchTrials(store).open_study(study->spec.name, study->spec.source, study->spec_hash,
                                          study->parameters, study->spec.record, created);
  };
  plan.predict = [study](StudyStore&, const CostModel& model, int threads, int jobs) {
    return predict_optimize_time(*study, model, threads, jobs);
  };
  return plan;
}

/// NLopt's loop has no "finish this evaluation, then stop": a drain (server shutdown) becomes a
/// cancel after the evaluation that is running, and the study is left "queued" so the next
/// start resumes it (its stored trials are replayed, not recomputed).
void run_optimize_job(StoreWriter& writer, std::int64_t id, const JobControl& control,
                      const SceneLoader& load) {
  const auto record = writer.with([&](StudyStore& s) { return s.study(id); });
  if (!record) return;
  const ResolvedOptimizeStudy study =
      resolve_optimize_study(parse_optimize_spec(record->spec), load);
  std::atomic<bool> stop{false};
  std::atomic<bool> drained{false};
  OptimizeRunOptions options;
  options.threads = control.threads_per_trial;
  options.cancel = &stop;
  options.lease = control.lease;
  options.wrap_evaluator = control.wrap_evaluator;
  if (control.remote) {  // the evaluations go to `shelter worker` processes, side by side
    options.remote = control.remote;
    options.jobs = std::max(1, control.remote_slots);
  }
  options.on_evaluation = [&](const Evaluation&, const OptimizeProgress&) {
    if (control.drain && control.drain->load()) drained = stop = true;
  };
  std::thread watch([&] {  // a cancel request ends the running evaluation at once
    while (!stop.load()) {
      if (control.cancel && control.cancel->load()) stop = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  try {
    run_optimize_study(writer, study, options);
  } catch (...) {
    stop = true;
    watch.join();
    throw;
  }
  const bool by_drain = drained.load() && !(control.cancel && control.cancel->load());
  stop = true;
  watch.join();
  if (by_drain)
    writer.with([&](StudyStore& s) {
      SearchTrials(s).set_status(id, StudyState::Queued,
                                 "stopped by a server shutdown; resumes at the next start",
                                 nlohmann::json::object());
      return 0;
    });
}

bool optimize_needs_run(StudyStore&, const StudyRecord& s) {
  return s.status != StudyState::Complete && s.status != StudyState::Failed;
}

bool optimize_interrupted(StudyStore&, const StudyRecord& s) {
  return s.status == StudyState::Running || s.status == StudyState::Queued;
}

}  // namespace

/// The registry: one row per kind.
const std::vector<StudyKind>& study_kinds() {
  static const std::vector<StudyKind> table = {
      {"sweep", plan_sweep, run_sweep_job, sweep_needs_run, sweep_interrupted},
      {"optimize", plan_optimize, run_optimize_job, optimize_needs_run, optimize_interrupted},
  };
  return table;
}

const StudyKind* find_study_kind(const std::string& name) {
  for (const auto& k : study_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

const StudyKind& study_kind_of(const nlohmann::json& doc) {
  std::string kind = "sweep";
  if (doc.is_object() && doc.contains("kind")) {
    if (!doc["kind"].is_string())
      throw InputError(std::vector<InputProblem>{{"/kind", "must be a string"}});
    kind = doc["kind"].get<std::string>();
  }
  if (const StudyKind* k = find_study_kind(kind)) return *k;
  std::string known;
  for (const auto& k : study_kinds()) known += (known.empty() ? "\"" : ", \"") + k.name + "\"";
  throw InputError(std::vector<InputProblem>{
      {"/kind", "unknown study kind \"" + kind + "\"; this server runs: " + known}});
}

}  // namespace shelter
