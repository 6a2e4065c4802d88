#include "optimize_study.h"

#include "design_score.h"
#include "optimize_loop.h"
#include "scene/json_reader.h"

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
    resolved = scene_to_json(parse_scene(load(spec.initial), limits));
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

json fidelity_doc(json doc, const Fidelity& f) {
  if (f.dp) doc["resolution"]["dp"] = *f.dp;
  if (f.dp_body) doc["resolution"]["dp_body"] = *f.dp_body;
  return doc;
}

}  // namespace

ResolvedOptimizeStudy resolve_optimize_study(const OptimizeSpec& spec, const SceneLoader& load,
                                             const SceneLimits& limits) {
  const StudyBase base = load_study_base(spec.base_scene, spec.overrides, load, limits);
  std::vector<InputProblem> problems;
  ResolvedOptimizeStudy study{spec, base.document, {}, "", {}};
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
  std::size_t combos = spec.combinations();
  for (std::size_t n = 0; n < combos; ++n) {
    std::vector<Override> overrides;
    for (std::size_t i = 0; i < spec.variables.size(); ++i)
      overrides.push_back({spec.variables[i].pointer, study.initial[i]});
    std::size_t rest = n;
    for (auto it = spec.choices.rbegin(); it != spec.choices.rend(); ++it) {
      overrides.push_back({it->pointer, it->choices[rest % it->choices.size()]});
      rest /= it->choices.size();
    }
    json doc = base.document;
    try {
      apply_overrides(doc, overrides);
    } catch (const InputError& e) {
      problems.push_back({"/variables", e.what()});
      break;
    }
    const bool refine = spec.refine_best > 0;
    for (int phase = 0; phase < (refine ? 2 : 1); ++phase) {
      const std::string where =
          phase == 0 ? (spec.fidelity.dp || spec.fidelity.dp_body ? "/fidelity" : "/variables")
                     : "/refine";
      try {
        parse_scene(fidelity_doc(doc, phase == 0 ? spec.fidelity : spec.refine), limits);
      } catch (const InputError& e) {
        for (const auto& p : e.problems()) {
          std::string path = where;
          for (const auto& o : overrides)
            if (p.path.rfind(o.pointer, 0) == 0) path = "/variables/" + pointer_escape(o.pointer);
          problems.push_back({path, "the initial design (combination " + std::to_string(n) +
                                        ") is not a valid scene: " +
                                        (p.path.empty() ? "/" : p.path) + ": " + p.message});
        }
      }
    }
    if (!problems.empty()) break;
  }
  if (!problems.empty()) throw InputError(problems);
  study.spec_hash = sha256_hex(spec.source.dump() + "\n" + base.scene.hash);
  return study;
}

}  // namespace shelter
