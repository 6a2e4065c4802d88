#include "study_kinds.h"

#include "study_spec.h"
#include "sweep_runner.h"

namespace shelter {

namespace {

StudyPlan plan_sweep(const nlohmann::json& doc, const SceneLoader& load) {
  // No particle cap here: the server's cost cap (422) is the one gate on size.
  auto study = std::make_shared<ResolvedStudy>(
      resolve_study(parse_study_spec(doc), load, SceneLimits{1e300}));
  StudyPlan plan;
  plan.name = study->spec.name;
  plan.points = study->points;
  plan.create = [study](StudyStore& store, bool& created) {
    return store.open_study(*study, created);
  };
  return plan;
}

void run_sweep_job(StudyStore& store, std::int64_t id, const JobControl& control) {
  SweepOptions options;
  options.jobs = 1;
  options.threads_per_job = control.threads_per_trial;
  options.lease_s = control.lease_s;
  options.heartbeat_s = control.lease_s / 4;
  options.cancel = control.cancel;
  options.drain = control.drain;
  run_sweep(store, id, options);
}

}  // namespace

/// The registry: one row per kind. Issue 6 adds {"optimize", plan_optimize, run_optimize_job}.
const std::vector<StudyKind>& study_kinds() {
  static const std::vector<StudyKind> table = {
      {"sweep", plan_sweep, run_sweep_job},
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
  if (kind == "optimize")
    throw InputError(
        std::vector<InputProblem>{{"/kind",
                                   "\"optimize\" studies are not available in this server yet (the "
                                   "optimiser is not built in); this server runs: " +
                                       known}});
  throw InputError(std::vector<InputProblem>{
      {"/kind", "unknown study kind \"" + kind + "\"; this server runs: " + known}});
}

}  // namespace shelter
