#include "optimize_runner.h"

#include <chrono>

#include "optimize_store.h"
#include "simulation_evaluator.h"

namespace shelter {

using nlohmann::json;

namespace {

json design_json(const Evaluation& e) {
  return {{"trial", e.trial},
          {"phase", e.phase},
          {"params", e.params},
          {"status", e.status},
          {"objective", e.objective},
          {"feasible", e.feasible},
          {"fidelity_dp", e.fidelity_dp},
          {"metrics", e.metrics}};
}

}  // namespace

json optimize_report_json(const OptimizeReport& r) {
  json out = {{"status", r.status},
              {"status_text", r.status_text},
              {"wall_s", r.wall_s},
              {"evaluations", r.evaluations.size()}};
  if (r.answer >= 0) out["answer"] = design_json(r.evaluations[r.answer]);
  if (r.best_search >= 0) out["best_search"] = design_json(r.evaluations[r.best_search]);
  out["refined"] = json::array();
  for (int i : r.refined) out["refined"].push_back(design_json(r.evaluations[i]));
  out["runs"] = json::array();
  for (const auto& run : r.runs)
    out["runs"].push_back({{"choice", run.choice},
                           {"result", run.result},
                           {"evaluations", run.evaluations},
                           {"best_trial", run.best >= 0 ? r.evaluations[run.best].trial : -1}});
  return out;
}

OptimizeRun run_optimize_study(StudyStore& store, const ResolvedOptimizeStudy& study,
                               const OptimizeRunOptions& options) {
  const OptimizeSpec& spec = study.spec;
  OptimizeStore ostore(store);
  OptimizeRun run;
  run.study_id = ostore.open_study(spec.name, spec.source, study.spec_hash, study.parameters,
                                   spec.record, run.created);
  if (options.on_open) options.on_open(run.study_id, run.created);
  SimulationEvaluatorConfig config;
  config.study_id = run.study_id;
  config.base_scene = study.base_scene;
  config.search = spec.fidelity;
  config.refine = spec.refine;
  config.prune_metric = spec.prune_factor ? spec.single_metric() : "";
  config.threads = options.threads;
  config.cancel = options.cancel;
  if (spec.max_wall_s)
    config.deadline = std::chrono::steady_clock::now() +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(*spec.max_wall_s));
  SimulationEvaluator evaluator(store, config);
  OptimizeOptions loop_options;
  loop_options.cancel = options.cancel;
  loop_options.on_evaluation = options.on_evaluation;
  run.report = run_optimization(spec, study.initial, evaluator, loop_options);
  run.replayed = evaluator.replayed();
  ostore.set_status(run.study_id, run.report.status, run.report.status_text,
                    optimize_report_json(run.report));
  return run;
}

}  // namespace shelter
