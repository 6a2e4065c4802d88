#include "study/study_resolution.h"

#include "scene/json_reader.h"
#include "study/params_text.h"
#include "study/scene_resolution.h"

namespace shelter {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxReported = 20;  // point problems listed before "... and more"

/// The base scene document the study names (a preset or a file) or holds inline.
json base_document(const json& base_scene, const SceneLoader& load) {
  if (!base_scene.is_string()) return base_scene;
  try {
    return load(base_scene.get<std::string>());
  } catch (const InputError& e) {
    std::vector<InputProblem> problems;
    for (const auto& p : e.problems())
      problems.push_back({"/base_scene", p.path.empty() ? p.message : p.path + ": " + p.message});
    throw InputError(problems);
  }
}

/// Where a scene problem of the base scene is reported in the study file.
InputProblem base_problem(const json& base_scene, const std::vector<Override>& overrides,
                          const InputProblem& p) {
  for (const auto& o : overrides)
    if (p.path == o.pointer) return {"/overrides/" + pointer_escape(o.pointer), p.message};
  if (base_scene.is_object()) return {"/base_scene" + p.path, p.message};
  return {"/base_scene", base_scene.get<std::string>() + ": " + (p.path.empty() ? "/" : p.path) +
                             ": " + p.message};
}

}  // namespace

TrialPoint trial_point(int number, json params, ResolvedScene resolved) {
  TrialPoint p;
  p.number = number;
  p.params = std::move(params);
  p.scene = std::move(resolved.resolved);
  p.scene_hash = resolved.scene.hash;
  p.fidelity_dp = resolved.scene.resolution.dp;
  p.parsed = std::move(resolved.scene);
  return p;
}

StudyBase load_study_base(const json& base_scene, const std::vector<Override>& overrides,
                          const SceneLoader& load, const SceneLimits& limits) {
  const json document = base_document(base_scene, load);
  try {
    ResolvedScene r = resolve_scene(document, overrides, Fidelity{}, limits);
    return {std::move(r.document), std::move(r.scene), std::move(r.resolved)};
  } catch (const InputError& e) {
    std::vector<InputProblem> problems;
    for (const auto& p : e.problems()) problems.push_back(base_problem(base_scene, overrides, p));
    throw InputError(problems);
  }
}

bool study_field_exists(const StudyBase& base, const std::string& pointer) {
  auto resolves = [&](const json& doc) {
    try {
      return doc.contains(json::json_pointer(pointer));
    } catch (const json::exception&) {
      return false;
    }
  };
  return resolves(base.document) || resolves(base.resolved);
}

namespace {

/// One case of a study: the implicit one (no variants) or a named variant.
struct StudyCase {
  const StudyVariant* variant = nullptr;  ///< null: the study's base scene as it is
  std::string path;                       ///< where its own fields are in the study file
};

/// Moves a problem of a variant's base scene to the variant's place in the study file.
InputProblem variant_problem(const StudyCase& c, const InputProblem& p) {
  if (!c.variant) return p;
  for (const auto& o : c.variant->overrides)
    if (p.path == "/overrides/" + pointer_escape(o.pointer)) return {c.path + p.path, p.message};
  if (p.path.rfind("/base_scene", 0) == 0 && !c.variant->base_scene.is_null())
    return {c.path + p.path, p.message};
  return {p.path, c.variant->name + ": " + p.message};
}

/// The case's base scene: its own or the study's, with the study's then its own overrides.
StudyBase load_case_base(const StudySpec& spec, const StudyCase& c, const SceneLoader& load,
                         const SceneLimits& limits) {
  if (!c.variant) return load_study_base(spec.base_scene, spec.overrides, load, limits);
  std::vector<Override> overrides = spec.overrides;
  overrides.insert(overrides.end(), c.variant->overrides.begin(), c.variant->overrides.end());
  const json& base = c.variant->base_scene.is_null() ? spec.base_scene : c.variant->base_scene;
  try {
    return load_study_base(base, overrides, load, limits);
  } catch (const InputError& e) {
    std::vector<InputProblem> problems;
    for (const auto& p : e.problems()) problems.push_back(variant_problem(c, p));
    throw InputError(problems);
  }
}

}  // namespace

ResolvedStudy resolve_study(const StudySpec& spec, const SceneLoader& load,
                            const SceneLimits& limits) {
  std::vector<StudyCase> cases;
  if (spec.variants.empty()) cases.push_back({});
  for (std::size_t i = 0; i < spec.variants.size(); ++i)
    cases.push_back({&spec.variants[i], "/variants/" + std::to_string(i)});

  std::vector<InputProblem> problems;
  std::vector<StudyBase> bases;
  for (const auto& c : cases) {
    try {
      bases.push_back(load_case_base(spec, c, load, limits));
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
      bases.emplace_back();
      continue;
    }
    for (const auto& axis : spec.grid)
      if (!study_field_exists(bases.back(), axis.pointer))
        problems.push_back({"/grid/" + pointer_escape(axis.pointer),
                            "does not name a field of the base scene" +
                                (c.variant ? " of variant " + c.variant->name : std::string())});
  }
  if (!problems.empty()) throw InputError(problems);

  ResolvedStudy study{spec, "", {}};
  std::size_t grid_total = 1;
  for (const auto& axis : spec.grid) grid_total *= axis.values.size();
  std::size_t failed_points = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const StudyCase& c = cases[k];
    for (std::size_t g = 0; g < grid_total; ++g) {
      const std::size_t n = k * grid_total + g;
      TrialPoint point;
      point.number = static_cast<int>(n);
      json grid_params = json::object();
      std::size_t rest = g;
      for (auto axis = spec.grid.rbegin(); axis != spec.grid.rend(); ++axis) {
        grid_params[axis->pointer] = axis->values[rest % axis->values.size()];
        rest /= axis->values.size();
      }
      point.params = json::object();
      if (c.variant) {
        point.params["variant"] = c.variant->name;
        for (const auto& [key, value] : c.variant->labels.items()) point.params[key] = value;
      }
      point.params.update(grid_params);
      try {
        ResolvedScene r = resolve_scene(bases[k].document, grid_params, Fidelity{}, limits);
        study.points.push_back(trial_point(point.number, point.params, std::move(r)));
      } catch (const InputError& e) {
        if (++failed_points > kMaxReported) continue;
        for (const auto& p : e.problems()) {
          std::string where = c.variant ? c.path : "/grid";
          for (const auto& axis : spec.grid)
            if (p.path.rfind(axis.pointer, 0) == 0) where = "/grid/" + pointer_escape(axis.pointer);
          problems.push_back({where, "point " + std::to_string(n) + " (" + params_text(point.params) +
                                         "): " + (p.path.empty() ? "/" : p.path) + ": " +
                                         p.message});
        }
      }
    }
  }
  if (failed_points > kMaxReported)
    problems.push_back({"/grid", "... and " + std::to_string(failed_points - kMaxReported) +
                                     " more invalid points"});
  if (!problems.empty()) throw InputError(problems);
  // Without variants the hash is the one stores already hold (the study's identity).
  std::string bases_text = bases.front().scene.hash;
  for (std::size_t k = 1; k < bases.size(); ++k) bases_text += "\n" + bases[k].scene.hash;
  study.spec_hash = sha256_hex(spec.source.dump() + "\n" + bases_text);
  return study;
}

}  // namespace shelter
