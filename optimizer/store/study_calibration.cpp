#include "store/study_calibration.h"

#include "scene/json_reader.h"
#include "scene/scene_error.h"

namespace shelter {

namespace {

bool varies_the_bore(const std::string& pointer) {
  for (const char* root : {"/tsunami", "/scale", "/fluid/columns"}) {
    const std::string r(root);
    if (pointer == r || pointer.rfind(r + "/", 0) == 0) return true;
  }
  return false;
}

}  // namespace

nlohmann::json calibrate_study_base(const nlohmann::json& base_scene,
                                    const std::vector<Override>& overrides,
                                    const std::vector<VariedPointer>& varied,
                                    const SceneLoader& load, const StoreOpener& store,
                                    const BoreRunner& run, const std::string& path,
                                    BaseCalibration& done) {
  const StudyBase base = load_study_base(base_scene, overrides, load);
  if (!needs_calibration(base.document)) return nullptr;
  std::vector<InputProblem> problems;
  for (const auto& [pointer, where] : varied)
    if (varies_the_bore(pointer))
      problems.push_back({where,
                          "varies the design tsunami's bore, which a study calibrates once "
                          "for each base scene: give each tsunami as a variant of a sweep, "
                          "or as a scenario of an optimisation (each is calibrated once)"});
  if (!problems.empty()) throw InputError(problems);
  done.calibration = calibration_for(store(), base.document, run, &done.reused);
  try {
    return reached_scene(base.document, done.calibration)["tsunami"]["column"];
  } catch (const InputError& e) {
    throw InputError(std::vector<InputProblem>{{path, e.problems().front().message}});
  }
}

std::vector<BaseCalibration> calibrate_study_document(nlohmann::json& doc, const SceneLoader& load,
                                                      const StoreOpener& store,
                                                      const BoreRunner& run) {
  const std::string kind = doc.is_object() && doc.contains("kind") && doc["kind"].is_string()
                               ? doc["kind"].get<std::string>()
                               : "sweep";
  std::vector<BaseCalibration> done;
  std::vector<VariedPointer> varied;
  // One case: its base scene and overrides, where a refusal points, and where its column goes.
  auto calibrate_case = [&](const nlohmann::json& base_scene,
                            const std::vector<Override>& overrides, const std::string& path,
                            const std::string& where, nlohmann::json& at) {
    BaseCalibration c;
    c.where = where;
    const auto column =
        calibrate_study_base(base_scene, overrides, varied, load, store, run, path, c);
    if (column.is_null()) return;
    if (!at.contains("overrides")) at["overrides"] = nlohmann::json::object();
    at["overrides"]["/tsunami/column"] = column;
    done.push_back(c);
  };
  if (kind == "optimize") {
    const OptimizeSpec spec = parse_optimize_spec(doc);
    for (const auto& v : spec.variables)
      varied.push_back({v.pointer, "/variables/" + pointer_escape(v.pointer)});
    for (const auto& v : spec.choices)
      varied.push_back({v.pointer, "/variables/" + pointer_escape(v.pointer)});
    if (spec.scenarios.empty()) {
      calibrate_case(spec.base_scene, spec.overrides, "/base_scene", "", doc);
      return done;
    }
    // Each scenario is its own bore (a design tsunami apiece): each is calibrated, once.
    for (std::size_t k = 0; k < spec.scenarios.size(); ++k) {
      std::vector<Override> overrides = spec.overrides;
      const Scenario& sc = spec.scenarios[k];
      overrides.insert(overrides.end(), sc.overrides.begin(), sc.overrides.end());
      calibrate_case(spec.base_scene, overrides, "/scenarios/" + std::to_string(k), sc.name,
                     doc["scenarios"][k]);
    }
    return done;
  }
  if (kind != "sweep") return done;
  const StudySpec spec = parse_study_spec(doc);
  for (const auto& axis : spec.grid)
    varied.push_back({axis.pointer, "/grid/" + pointer_escape(axis.pointer)});
  if (spec.variants.empty())
    calibrate_case(spec.base_scene, spec.overrides, "/base_scene", "", doc);
  for (std::size_t i = 0; i < spec.variants.size(); ++i) {
    const StudyVariant& v = spec.variants[i];
    std::vector<Override> overrides = spec.overrides;
    overrides.insert(overrides.end(), v.overrides.begin(), v.overrides.end());
    calibrate_case(v.base_scene.is_null() ? spec.base_scene : v.base_scene, overrides,
                   "/variants/" + std::to_string(i), v.name, doc["variants"][i]);
  }
  return done;
}

}  // namespace shelter
