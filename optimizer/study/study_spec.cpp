#include "study/study_spec.h"

#include <algorithm>
#include <set>

#include "scene/json_reader.h"

namespace shelter {

using nlohmann::json;

void read_study_overrides(const json& doc, std::vector<InputProblem>& problems,
                          std::vector<Override>& overrides) {
  if (!doc.contains("overrides")) return;
  const json& o = doc["overrides"];
  if (!o.is_object()) {
    problems.push_back({"/overrides", "must be an object of {\"/json/pointer\": value}"});
    return;
  }
  for (const auto& [ptr, value] : o.items()) {
    if (ptr.empty() || ptr[0] != '/')
      problems.push_back(
          {"/overrides/" + pointer_escape(ptr), "must be a JSON pointer starting with '/'"});
    else
      overrides.push_back({ptr, value});
  }
}

void require_study_object(const json& doc, std::vector<InputProblem>& problems,
                          const std::set<std::string>& allowed) {
  JsonReader reader(problems);
  if (!reader.object(doc, "", allowed))
    throw InputError(problems.empty() ? std::vector<InputProblem>{{"", "must be an object"}}
                                      : problems);
}

void read_study_name(const json& doc, std::vector<InputProblem>& problems, std::string& name,
                     std::string& description) {
  JsonReader reader(problems);
  if (!doc.contains("name"))
    problems.push_back({"/name", "required"});
  else if (reader.string(doc, "name", "", name) && name.empty())
    problems.push_back({"/name", "must not be empty"});
  reader.string(doc, "description", "", description);
}

void read_base_scene(const json& doc, std::vector<InputProblem>& problems, json& base,
                     const std::string& when_absent) {
  if (!doc.contains("base_scene")) {
    if (!when_absent.empty()) problems.push_back({"/base_scene", when_absent});
  } else if (!doc["base_scene"].is_string() && !doc["base_scene"].is_object())
    problems.push_back({"/base_scene", "must be a preset name, a scene file or an inline scene"});
  else
    base = doc["base_scene"];
}

namespace {

void read_grid(const json& doc, std::vector<InputProblem>& problems, StudySpec& spec) {
  if (!doc.contains("grid")) {
    if (!doc.contains("variants")) problems.push_back({"/grid", "required (or /variants)"});
    return;
  }
  const json& g = doc["grid"];
  if (!g.is_object() || g.empty()) {
    problems.push_back({"/grid", "must be a non-empty object of {\"/json/pointer\": values}"});
    return;
  }
  double points = 1;
  for (const auto& [ptr, values] : g.items()) {
    spec.grid.push_back(parse_grid_axis(ptr, values, "/grid/" + pointer_escape(ptr), problems));
    points *= static_cast<double>(spec.grid.back().values.size());
  }
  points *= std::max<double>(1, static_cast<double>(spec.variants.size()));
  if (points > static_cast<double>(kMaxGridPoints))
    problems.push_back({"/grid", "has " + std::to_string(static_cast<long long>(points)) +
                                     " points, more than the limit of " +
                                     std::to_string(kMaxGridPoints)});
}

void read_variant_labels(const json& v, const std::string& path,
                         std::vector<InputProblem>& problems, StudyVariant& variant) {
  variant.labels = json::object();
  if (!v.contains("labels")) return;
  const json& l = v["labels"];
  if (!l.is_object()) {
    problems.push_back({path + "/labels", "must be an object of {name: string or number}"});
    return;
  }
  for (const auto& [key, value] : l.items()) {
    const std::string at = path + "/labels/" + pointer_escape(key);
    if (key.empty() || key[0] == '/' || key == "variant")
      problems.push_back({at, "a label name must not be empty, start with '/' or be \"variant\""});
    else if (!value.is_string() && !value.is_number())
      problems.push_back({at, "must be a string or a number"});
    else
      variant.labels[key] = value;
  }
}

void read_variants(const json& doc, std::vector<InputProblem>& problems, StudySpec& spec) {
  if (!doc.contains("variants")) return;
  const json& list = doc["variants"];
  if (!list.is_array() || list.empty()) {
    problems.push_back({"/variants", "must be a non-empty list of {name, base_scene, overrides}"});
    return;
  }
  JsonReader reader(problems);
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "/variants/" + std::to_string(i);
    const json& v = list[i];
    if (!reader.object(v, path, {"name", "base_scene", "overrides", "labels"})) continue;
    StudyVariant variant;
    if (!v.contains("name"))
      problems.push_back({path + "/name", "required"});
    else if (reader.string(v, "name", path + "/name", variant.name) &&
             (variant.name.empty() || !names.insert(variant.name).second))
      problems.push_back({path + "/name", variant.name.empty()
                                              ? "must not be empty"
                                              : "duplicate variant name " + variant.name});
    if (v.contains("base_scene")) {
      if (!v["base_scene"].is_string() && !v["base_scene"].is_object())
        problems.push_back(
            {path + "/base_scene", "must be a preset name, a scene file or an inline scene"});
      else
        variant.base_scene = v["base_scene"];
    }
    std::vector<InputProblem> override_problems;
    read_study_overrides(v, override_problems, variant.overrides);
    for (auto& p : override_problems) problems.push_back({path + p.path, p.message});
    read_variant_labels(v, path, problems, variant);
    spec.variants.push_back(std::move(variant));
  }
}

void read_record(const json& doc, std::vector<InputProblem>& problems, StudySpec& spec) {
  if (!doc.contains("record")) return;
  const json& r = doc["record"];
  if (!r.is_array()) {
    problems.push_back({"/record", "must be a list of metric names"});
    return;
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const std::string path = "/record/" + std::to_string(i);
    if (!r[i].is_string() || r[i].get<std::string>().empty())
      problems.push_back({path, "must be a metric name"});
    else if (!seen.insert(r[i].get<std::string>()).second)
      problems.push_back({path, "duplicate metric " + r[i].get<std::string>()});
    else
      spec.record.push_back(r[i].get<std::string>());
  }
}

}  // namespace

StudySpec parse_study_spec(const json& doc) {
  std::vector<InputProblem> problems;
  require_study_object(
      doc, problems,
      {"kind", "name", "description", "base_scene", "overrides", "grid", "variants", "record"});
  StudySpec spec;
  spec.source = doc;
  JsonReader reader(problems);
  reader.string(doc, "kind", "", spec.kind);
  if (spec.kind != "sweep")
    problems.push_back({"/kind", spec.kind == "optimize"
                                     ? "is \"optimize\": run it with `shelter optimize`"
                                     : "must be \"sweep\""});
  read_study_name(doc, problems, spec.name, spec.description);
  read_variants(doc, problems, spec);
  const bool every_variant_has_base =
      !spec.variants.empty() &&
      std::all_of(spec.variants.begin(), spec.variants.end(),
                  [](const StudyVariant& v) { return !v.base_scene.is_null(); });
  read_base_scene(doc, problems, spec.base_scene,
                  every_variant_has_base ? "" : "required (unless every variant names its own)");
  read_study_overrides(doc, problems, spec.overrides);
  read_grid(doc, problems, spec);
  read_record(doc, problems, spec);
  if (!problems.empty()) throw InputError(problems);
  return spec;
}

}  // namespace shelter
