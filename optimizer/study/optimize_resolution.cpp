#include "study/optimize_resolution.h"

#include <algorithm>

#include "scene/json_reader.h"
#include "search/design_score.h"
#include "search/nlopt_search.h"
#include "study/scene_resolution.h"

namespace shelter {

using nlohmann::json;

namespace {

void check_metric(const std::string& metric, const std::string& path,
                  std::vector<InputProblem>& problems) {
  if (!is_known_metric(metric))
    problems.push_back(
        {path, "unknown metric \"" + metric + "\" (known: " + known_metric_names() + ")"});
}

/// The initial values a named scene gives the variables; problems under /initial.
std::vector<double> initial_from_scene(const OptimizeSpec& spec, const SceneLoader& load,
                                       const SceneLimits& limits,
                                       std::vector<InputProblem>& problems) {
  if (spec.initial == "center") return initial_point(spec);
  json resolved;
  try {
    resolved = resolve_scene(load(spec.initial), json::object(), Fidelity{}, limits).resolved;
  } catch (const InputError& e) {
    problems.push_back({"/initial", spec.initial + ": " + e.what()});
    return {};
  }
  auto start = [&](const std::string& ptr) -> std::optional<double> {
    const json::json_pointer p(ptr);
    if (resolved.contains(p) && resolved[p].is_number()) return resolved[p].get<double>();
    return std::nullopt;
  };
  for (const auto& v : spec.variables) {
    const auto s = start(v.pointer);
    if (v.initial) continue;
    if (!s)
      problems.push_back({"/initial", spec.initial + " has no number at " + v.pointer});
    else if (*s < v.min || *s > v.max)
      problems.push_back({"/initial", spec.initial + " puts " + v.pointer + " at " +
                                          json(*s).dump() + ", outside its bounds"});
  }
  return initial_point(spec, start);
}

}  // namespace

Fidelity phase_fidelity(const OptimizeSpec& spec, const std::string& phase, int level) {
  if (phase == "refine") return spec.refine;
  if (phase == "verify") return spec.verify_fidelity(level);
  return spec.fidelity;
}

ResolvedScene design_scene(const ResolvedOptimizeStudy& study, const json& params,
                           const std::string& phase, const SceneLimits& limits, int level) {
  json pointers = json::object();  // a label such as "scenario" names no field
  for (const auto& [key, value] : params.items())
    if (!key.empty() && key[0] == '/') pointers[key] = value;
  return resolve_scene(study.base_scene, pointers, phase_fidelity(study.spec, phase, level),
                       limits);
}

json with_scenario(json params, const Scenario& scenario) {
  params["scenario"] = scenario.name;
  for (const auto& o : scenario.overrides) params[o.pointer] = o.value;
  return params;
}

ResolvedOptimizeStudy resolve_optimize_study(const OptimizeSpec& spec, const SceneLoader& load,
                                             const SceneLimits& limits) {
  const StudyBase base = load_study_base(spec.base_scene, spec.overrides, load, limits);
  std::vector<InputProblem> problems;
  ResolvedOptimizeStudy study{spec, base.document, {}, "", {}, {}, {}, {}};
  for (const auto& v : spec.variables) {
    study.parameters.push_back(v.pointer);
    if (!study_field_exists(base, v.pointer))
      problems.push_back(
          {"/variables/" + pointer_escape(v.pointer), "does not name a field of the base scene"});
  }
  for (const auto& c : spec.choices) {
    study.parameters.push_back(c.pointer);
    if (!study_field_exists(base, c.pointer))
      problems.push_back(
          {"/variables/" + pointer_escape(c.pointer), "does not name a field of the base scene"});
  }
  for (std::size_t i = 0; i < spec.objective.size(); ++i)
    check_metric(spec.objective[i].metric,
                 spec.source["objective"].is_string()
                     ? "/objective"
                     : "/objective/" + std::to_string(i) + "/metric",
                 problems);
  for (std::size_t i = 0; i < spec.constraints.size(); ++i)
    check_metric(spec.constraints[i].metric, "/constraints/" + std::to_string(i), problems);
  for (std::size_t i = 0; i < spec.record.size(); ++i)
    check_metric(spec.record[i], "/record/" + std::to_string(i), problems);
  if (!problems.empty()) throw InputError(problems);
  study.initial = initial_from_scene(spec, load, limits, problems);
  if (!problems.empty()) throw InputError(problems);

  // The initial design with each combination of choices, at both fidelities, must be a scene.
  const std::size_t combos = spec.combinations();
  for (std::size_t n = 0; n < combos && problems.empty(); ++n) {
    const json params = initial_design(spec, study.initial, n);
    for (const std::string phase : {"search", "refine"}) {
      if (phase == "refine" && spec.refine_best <= 0) continue;
      const Fidelity& f = phase == "search" ? spec.fidelity : spec.refine;
      const std::string where =
          phase == "refine" ? "/refine" : (f.dp || f.dp_body ? "/fidelity" : "/variables");
      try {
        study.initial_scenes.push_back(trial_point(
            static_cast<int>(n), params, resolve_scene(study.base_scene, params, f, limits)));
      } catch (const InputError& e) {
        for (const auto& p : e.problems()) {
          std::string path = where;
          for (const auto& [pointer, value] : params.items())
            if (p.path.rfind(pointer, 0) == 0) path = "/variables/" + pointer_escape(pointer);
          problems.push_back({path, "the initial design (combination " + std::to_string(n) +
                                        ") is not a valid scene: " +
                                        (p.path.empty() ? "/" : p.path) + ": " + p.message});
        }
      }
    }
  }
  // The initial design at each verify run: a spacing the scene refuses (below its limits,
  // too many particles) is refused here, not after the search has run.
  for (int l = 0; l < spec.verify_levels() && problems.empty(); ++l) {
    const json params = initial_design(spec, study.initial, 0);
    try {
      study.verify_scenes.push_back(trial_point(
          l, params, resolve_scene(study.base_scene, params, spec.verify_fidelity(l), limits)));
    } catch (const InputError& e) {
      const int spacing = std::min(l, static_cast<int>(spec.verify.size()) - 1);
      for (const auto& p : e.problems())
        problems.push_back(
            {l == spacing ? "/verify/dp/" + std::to_string(spacing) : "/verify/scatter",
             "the initial design at this spacing is not a valid scene: " +
                 (p.path.empty() ? "/" : p.path) + ": " + p.message});
    }
  }
  // The initial design in each scenario: a scenario that sets a variable, or whose overrides do
  // not make a scene, is refused by its path before anything runs.
  for (std::size_t k = 0; k < spec.scenarios.size() && problems.empty(); ++k) {
    const Scenario& sc = spec.scenarios[k];
    const std::string at = "/scenarios/" + std::to_string(k);
    for (const auto& o : sc.overrides)
      for (const auto& pointer : study.parameters)
        if (o.pointer == pointer)
          problems.push_back({at + "/overrides/" + pointer_escape(o.pointer),
                              "sets a variable of the study: a scenario may not fix a design "
                              "variable"});
    if (!problems.empty()) break;
    const json params = with_scenario(initial_design(spec, study.initial, 0), sc);
    try {
      study.scenario_scenes.push_back(
          trial_point(static_cast<int>(k), params, design_scene(study, params, "search", limits)));
    } catch (const InputError& e) {
      for (const auto& p : e.problems()) {
        std::string path = at;
        for (const auto& o : sc.overrides)
          if (p.path.rfind(o.pointer, 0) == 0)
            path = at + "/overrides/" + pointer_escape(o.pointer);
        problems.push_back({path, "the initial design in scenario \"" + sc.name +
                                      "\" is not a valid scene: " +
                                      (p.path.empty() ? "/" : p.path) + ": " + p.message});
      }
    }
  }
  if (!problems.empty()) throw InputError(problems);
  study.spec_hash = sha256_hex(spec.source.dump() + "\n" + base.scene.hash);
  return study;
}

}  // namespace shelter
