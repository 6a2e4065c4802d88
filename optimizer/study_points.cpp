#include "study_points.h"

#include "scene/json_reader.h"
#include "scene_resolution.h"

namespace shelter {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxReported = 20;  // point problems listed before "... and more"

/// The base scene document with the study's overrides applied.
json base_document(const json& base_scene, const std::vector<Override>& overrides,
                   const SceneLoader& load, std::vector<InputProblem>& problems) {
  json doc;
  if (base_scene.is_string()) {
    try {
      doc = load(base_scene.get<std::string>());
    } catch (const InputError& e) {
      for (const auto& p : e.problems())
        problems.push_back({"/base_scene", p.path.empty() ? p.message : p.path + ": " + p.message});
      return doc;
    }
  } else {
    doc = base_scene;
  }
  for (const auto& o : overrides) {
    try {
      apply_overrides(doc, {o});
    } catch (const InputError& e) {
      for (const auto& p : e.problems())
        problems.push_back({"/overrides/" + pointer_escape(o.pointer), p.message});
    }
  }
  return doc;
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

StudyBase load_study_base(const json& base_scene, const std::vector<Override>& overrides,
                          const SceneLoader& load, const SceneLimits& limits) {
  std::vector<InputProblem> problems;
  StudyBase base;
  base.document = base_document(base_scene, overrides, load, problems);
  if (!problems.empty()) throw InputError(problems);
  try {
    base.scene = parse_scene(base.document, limits);
  } catch (const InputError& e) {
    for (const auto& p : e.problems()) problems.push_back(base_problem(base_scene, overrides, p));
    throw InputError(problems);
  }
  base.resolved = scene_to_json(base.scene);
  return base;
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

std::string describe(const json& params) {
  std::string s;
  for (const auto& [k, v] : params.items()) s += (s.empty() ? "" : ", ") + k + "=" + v.dump();
  return s;
}

}  // namespace

ResolvedStudy resolve_study(const StudySpec& spec, const SceneLoader& load,
                            const SceneLimits& limits) {
  std::vector<InputProblem> problems;
  const StudyBase b = load_study_base(spec.base_scene, spec.overrides, load, limits);
  const json& doc = b.document;
  const Scene& base = b.scene;
  for (const auto& axis : spec.grid)
    if (!study_field_exists(b, axis.pointer))
      problems.push_back(
          {"/grid/" + pointer_escape(axis.pointer), "does not name a field of the base scene"});
  if (!problems.empty()) throw InputError(problems);

  ResolvedStudy study{spec, "", {}};
  std::size_t total = 1;
  for (const auto& axis : spec.grid) total *= axis.values.size();
  std::size_t failed_points = 0;
  for (std::size_t n = 0; n < total; ++n) {
    TrialPoint point;
    point.number = static_cast<int>(n);
    point.params = json::object();
    std::size_t rest = n;
    for (auto axis = spec.grid.rbegin(); axis != spec.grid.rend(); ++axis) {
      point.params[axis->pointer] = axis->values[rest % axis->values.size()];
      rest /= axis->values.size();
    }
    try {
      ResolvedScene r = resolve_scene(doc, point.params, Fidelity{}, limits);
      point.scene = std::move(r.resolved);
      point.scene_hash = r.scene.hash;
      point.fidelity_dp = r.scene.resolution.dp;
      point.parsed = std::move(r.scene);
      study.points.push_back(std::move(point));
    } catch (const InputError& e) {
      if (++failed_points > kMaxReported) continue;
      for (const auto& p : e.problems()) {
        std::string where = "/grid";
        for (const auto& axis : spec.grid)
          if (p.path.rfind(axis.pointer, 0) == 0) where = "/grid/" + pointer_escape(axis.pointer);
        problems.push_back({where, "point " + std::to_string(n) + " (" + describe(point.params) +
                                       "): " + (p.path.empty() ? "/" : p.path) + ": " + p.message});
      }
    }
  }
  if (failed_points > kMaxReported)
    problems.push_back({"/grid", "... and " + std::to_string(failed_points - kMaxReported) +
                                     " more invalid points"});
  if (!problems.empty()) throw InputError(problems);
  study.spec_hash = sha256_hex(spec.source.dump() + "\n" + base.hash);
  return study;
}

}  // namespace shelter
