#include "study_spec.h"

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

namespace {

void read_grid(const json& doc, std::vector<InputProblem>& problems, StudySpec& spec) {
  if (!doc.contains("grid")) {
    problems.push_back({"/grid", "required"});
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
  if (points > static_cast<double>(kMaxGridPoints))
    problems.push_back({"/grid", "has " + std::to_string(static_cast<long long>(points)) +
                                     " points, more than the limit of " +
                                     std::to_string(kMaxGridPoints)});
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
  StudySpec spec;
  spec.source = doc;
  JsonReader reader(problems);
  if (!reader.object(doc, "",
                     {"kind", "name", "description", "base_scene", "overrides", "grid", "record"}))
    throw InputError(problems.empty() ? std::vector<InputProblem>{{"", "must be an object"}}
                                      : problems);
  reader.string(doc, "kind", "", spec.kind);
  if (spec.kind != "sweep")
    problems.push_back({"/kind", spec.kind == "optimize"
                                     ? "is \"optimize\": run it with `shelter optimize`"
                                     : "must be \"sweep\""});
  if (!doc.contains("name"))
    problems.push_back({"/name", "required"});
  else if (reader.string(doc, "name", "", spec.name) && spec.name.empty())
    problems.push_back({"/name", "must not be empty"});
  reader.string(doc, "description", "", spec.description);
  if (!doc.contains("base_scene"))
    problems.push_back({"/base_scene", "required"});
  else if (!doc["base_scene"].is_string() && !doc["base_scene"].is_object())
    problems.push_back({"/base_scene", "must be a preset name, a scene file or an inline scene"});
  else
    spec.base_scene = doc["base_scene"];
  read_study_overrides(doc, problems, spec.overrides);
  read_grid(doc, problems, spec);
  read_record(doc, problems, spec);
  if (!problems.empty()) throw InputError(problems);
  return spec;
}

}  // namespace shelter
