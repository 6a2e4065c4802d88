#include "search/optimize_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "search/design_score.h"
#include "search/scenario_evaluator.h"
#include "search/simulation_evaluator.h"
#include "store/lease_keeper.h"
#include "store/lease_owner.h"
#include "store/search_trials.h"

namespace shelter {

using nlohmann::json;

namespace {

json design_json(const Evaluation& e, const OptimizeSpec& spec) {
  json margins = json::array();
  for (const auto& c : spec.constraints) {
    const auto m = constraint_margin(c, e.metrics);
    margins.push_back(
        {{"constraint", c.text}, {"margin", m ? json(*m) : json(nullptr)}, {"met", m && *m >= 0}});
  }
  json out = {{"trial", e.trial},
              {"phase", e.phase},
              {"params", e.params},
              {"status", state_name(e.status)},
              {"objective", e.objective},
              {"feasible", e.feasible},
              {"fidelity_dp", e.fidelity_dp},
              {"metrics", e.metrics},
              {"constraints", margins}};
  // With scenarios: the scenario whose trial set the objective's worst case (its "trial").
  const auto worst = e.metrics.find("scenario_worst");
  if (worst != e.metrics.end() && worst->second >= 0 &&
      worst->second < static_cast<double>(spec.scenarios.size()))
    out["worst_scenario"] = spec.scenarios[static_cast<std::size_t>(worst->second)].name;
  return out;
}

template <class F>
auto with_optimize(StoreWriter& writer, F&& f) {
  return writer.with([&](StudyStore& s) {
    SearchTrials o(s);
    return f(s, o);
  });
}

}  // namespace

json optimize_report_json(const OptimizeReport& r, const OptimizeSpec& spec) {
  json out = {{"status", state_name(r.status)},
              {"status_text", r.status_text},
              {"wall_s", r.wall_s},
              {"evaluations", r.evaluations.size()}};
  if (r.answer >= 0) out["answer"] = design_json(r.evaluations[r.answer], spec);
  if (r.best_search >= 0) out["best_search"] = design_json(r.evaluations[r.best_search], spec);
  out["refined"] = json::array();
  for (int i : r.refined) out["refined"].push_back(design_json(r.evaluations[i], spec));
  if (r.verification) {
    out["verification"] = verification_json(*r.verification, spec);
    if (out.contains("answer") && !r.verification->designs.empty() &&
        r.verification->designs[0].ok &&
        r.verification->designs[0].params == r.evaluations[r.answer].params) {
      const VerifiedBand& u = r.verification->designs[0].objective;
      out["answer"]["uncertainty"] =
          std::isfinite(u.uncertainty) ? json(u.uncertainty) : json(nullptr);
      out["answer"]["verified_objective"] = u.value;
      out["answer"]["verdict"] = r.verification->verdict;
    }
  }
  out["runs"] = json::array();
  for (const auto& run : r.runs)
    out["runs"].push_back({{"choice", run.choice},
                           {"start", run.start},
                           {"result", run.result},
                           {"evaluations", run.evaluations},
                           {"best_trial", run.best >= 0 ? r.evaluations[run.best].trial : -1}});
  return out;
}

OptimizeRun run_optimize_study(StoreWriter& writer, const ResolvedOptimizeStudy& study,
                               const OptimizeRunOptions& options) {
  const OptimizeSpec& spec = study.spec;
  const std::string owner = this_lease_owner();
  OptimizeRun run;
  with_optimize(writer, [&](StudyStore& s, SearchTrials& o) {
    run.study_id = o.open_study(spec.name, spec.source, study.spec_hash, study.parameters,
                                spec.record, run.created);
    s.requeue_stale(run.study_id, lease_clock_now());  // trials of a dead or lapsed owner
    return 0;
  });
  if (options.on_open) options.on_open(run.study_id, run.created);
  SimulationEvaluatorConfig config;
  config.study_id = run.study_id;
  config.study = &study;
  config.owner = owner;
  config.lease_s = options.lease.lease_s;
  config.prune_metric = spec.prune_factor ? spec.single_metric() : "";
  config.threads = options.threads;
  config.cancel = options.cancel;
  config.remote = options.remote;
  if (spec.max_wall_s)
    config.deadline = std::chrono::steady_clock::now() +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(*spec.max_wall_s));
  SimulationEvaluator simulation(writer, config);
  // With scenarios, each design is one trial per scenario (scenario_evaluator.h).
  std::unique_ptr<DesignEvaluator> scenarios;
  if (!spec.scenarios.empty()) scenarios = std::make_unique<ScenarioEvaluator>(simulation, spec);
  DesignEvaluator& per_design = scenarios ? *scenarios : simulation;
  std::unique_ptr<DesignEvaluator> wrapped;
  if (options.wrap_evaluator) wrapped = options.wrap_evaluator(per_design);
  DesignEvaluator& evaluator = wrapped ? *wrapped : per_design;
  OptimizeOptions loop_options;
  loop_options.cancel = options.cancel;
  loop_options.parallel = std::max(1, options.jobs);
  loop_options.on_evaluation = options.on_evaluation;
  try {
    LeaseKeeper keeper(writer, run.study_id, owner, options.lease);
    run.report = run_optimization(spec, study.initial, evaluator, loop_options);
  } catch (const StudyHeldError&) {  // another process runs it: its status is that one's
    writer.with(
        [&](StudyStore& s) { return s.release_all(run.study_id, owner, "held elsewhere"); });
    throw;
  } catch (const std::exception& e) {
    const std::string message = e.what();
    with_optimize(writer, [&](StudyStore& s, SearchTrials&) {
      s.release_all(run.study_id, owner, "the study failed: " + message);
      s.set_study_status(run.study_id, StudyState::Failed, message);
      return 0;
    });
    throw StudyFailedError(message);
  }
  run.replayed = simulation.replayed();
  run.runner_lost = simulation.runner_lost();
  with_optimize(writer, [&](StudyStore&, SearchTrials& o) {
    o.set_status(run.study_id, run.report.status, run.report.status_text,
                 optimize_report_json(run.report, spec));
    return 0;
  });
  return run;
}

}  // namespace shelter
