#include "study/scenario_spec.h"

#include <cmath>
#include <set>

#include "scene/json_reader.h"

namespace shelter {

using nlohmann::json;

namespace {

void read_one(const json& v, const std::string& path, std::vector<InputProblem>& problems,
              std::set<std::string>& names, std::vector<Scenario>& scenarios) {
  JsonReader reader(problems);
  if (!reader.object(v, path, {"name", "overrides"})) return;
  Scenario s;
  if (!v.contains("name") || !v["name"].is_string() || v["name"].get<std::string>().empty()) {
    problems.push_back({path + "/name", "required: a non-empty name"});
    return;
  }
  s.name = v["name"].get<std::string>();
  if (!names.insert(s.name).second)
    problems.push_back({path + "/name", "\"" + s.name + "\" names another scenario already"});
  if (!v.contains("overrides") || !v["overrides"].is_object() || v["overrides"].empty()) {
    problems.push_back({path + "/overrides",
                        "required: a non-empty object of {\"/json/pointer\": value} that makes "
                        "the scenario"});
    return;
  }
  for (const auto& [ptr, value] : v["overrides"].items()) {
    if (ptr.empty() || ptr[0] != '/')
      problems.push_back(
          {path + "/overrides/" + pointer_escape(ptr), "must be a JSON pointer starting with '/'"});
    else
      s.overrides.push_back({ptr, value});
  }
  scenarios.push_back(std::move(s));
}

void read_aggregate(const json& doc, std::vector<InputProblem>& problems,
                    const std::vector<Scenario>& scenarios, ScenarioAggregate& aggregate) {
  if (!doc.contains("aggregate")) return;
  const json& a = doc["aggregate"];
  if (scenarios.empty()) {
    problems.push_back({"/aggregate", "aggregates over scenarios: the study names none"});
    return;
  }
  if (a.is_string() && (a == "max" || a == "mean")) {
    aggregate.kind = a.get<std::string>();
    return;
  }
  if (!a.is_object() || !a.contains("weights") || a.size() != 1 || !a["weights"].is_object()) {
    problems.push_back(
        {"/aggregate", "must be \"max\", \"mean\" or {\"weights\": {scenario: weight}}"});
    return;
  }
  aggregate.kind = "weights";
  double total = 0;
  for (const auto& [name, w] : a["weights"].items()) {
    const std::string at = "/aggregate/weights/" + pointer_escape(name);
    bool known = false;
    for (const auto& s : scenarios) known = known || s.name == name;
    if (!known) problems.push_back({at, "names no scenario of the study"});
    if (!w.is_number() || !(w.get<double>() > 0) || !std::isfinite(w.get<double>())) {
      problems.push_back({at, "must be a number > 0"});
      continue;
    }
    aggregate.weights[name] = w.get<double>();
    total += w.get<double>();
  }
  for (const auto& s : scenarios)
    if (!aggregate.weights.count(s.name))
      problems.push_back({"/aggregate/weights", "gives no weight to scenario \"" + s.name + "\""});
  if (total > 0)
    for (auto& [name, w] : aggregate.weights) w /= total;
}

}  // namespace

void read_scenarios(const json& doc, std::vector<InputProblem>& problems,
                    std::vector<Scenario>& scenarios, ScenarioAggregate& aggregate) {
  if (doc.contains("scenarios")) {
    const json& list = doc["scenarios"];
    if (!list.is_array() || list.size() < 2) {
      problems.push_back({"/scenarios",
                          "must be a list of two or more {\"name\", \"overrides\"} (one scenario "
                          "is the base scene's overrides)"});
    } else {
      std::set<std::string> names;
      for (std::size_t i = 0; i < list.size(); ++i)
        read_one(list[i], "/scenarios/" + std::to_string(i), problems, names, scenarios);
    }
  }
  read_aggregate(doc, problems, scenarios, aggregate);
}

}  // namespace shelter
