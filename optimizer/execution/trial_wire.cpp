#include "execution/trial_wire.h"

#include <cmath>
#include <limits>

#include "scene/scene_error.h"

namespace shelter {

using nlohmann::json;

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& message) {
  throw InputError(std::vector<InputProblem>{{path, message}});
}

const json& field(const json& doc, const char* key, const char* path) {
  if (!doc.is_object()) refuse("/", "must be an object");
  if (!doc.contains(key)) refuse(path, "is required");
  return doc[key];
}

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

double read_number(const json& v, const std::string& path) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) refuse(path, "must be a number or null");
  return v.get<double>();
}

}  // namespace

json trial_to_wire(const ClaimedTrial& t) {
  json doc = {{"trial", t.id},
              {"number", t.number},
              {"params", t.params},
              {"scene", t.scene},
              {"scene_hash", t.scene_hash}};
  if (t.prune) doc["prune"] = {{"metric", t.prune->metric}, {"above", t.prune->above}};
  return doc;
}

ClaimedTrial trial_from_wire(const json& doc) {
  ClaimedTrial t;
  const json& id = field(doc, "trial", "/trial");
  if (!id.is_number_integer()) refuse("/trial", "must be an integer");
  t.id = id.get<std::int64_t>();
  const json& number = field(doc, "number", "/number");
  if (!number.is_number_integer()) refuse("/number", "must be an integer");
  t.number = number.get<int>();
  t.params = field(doc, "params", "/params");
  t.scene = field(doc, "scene", "/scene");
  if (!t.scene.is_object()) refuse("/scene", "must be an object");
  const json& hash = field(doc, "scene_hash", "/scene_hash");
  if (!hash.is_string()) refuse("/scene_hash", "must be a string");
  t.scene_hash = hash.get<std::string>();
  if (doc.contains("prune")) {
    const json& prune = doc["prune"];
    const json& metric = field(prune, "metric", "/prune/metric");
    if (!metric.is_string() || metric.get<std::string>().empty())
      refuse("/prune/metric", "must be a metric name");
    const json& above = field(prune, "above", "/prune/above");
    if (!above.is_number() || !std::isfinite(above.get<double>()))
      refuse("/prune/above", "must be a finite number");
    t.prune = PruneRule{metric.get<std::string>(), above.get<double>()};
  }
  return t;
}

json outcome_to_wire(const TrialOutcome& o) {
  json metrics = json::object();
  for (const auto& [k, v] : o.metrics) metrics[k] = number_or_null(v);
  json rows = json::array();
  for (const auto& row : o.series) {
    json r = json::array();
    for (double v : row) r.push_back(number_or_null(v));
    rows.push_back(std::move(r));
  }
  return {{"status", state_name(o.status)},
          {"reason", o.reason},
          {"wall_s", o.wall_s},
          {"metrics", std::move(metrics)},
          {"series_names", o.series_names},
          {"series", std::move(rows)},
          {"summary", o.summary_json.empty() ? json(nullptr) : json::parse(o.summary_json)}};
}

TrialOutcome outcome_from_wire(const json& doc) {
  TrialOutcome o;
  const json& status = field(doc, "status", "/status");
  if (!status.is_string()) refuse("/status", "must be a string");
  const std::string name = status.get<std::string>();
  const auto state = trial_state_named(name);
  if (!state || !is_final(*state))
    refuse("/status", "must be \"complete\", \"unstable\", \"failed\" or \"pruned\", not \"" +
                          name + "\"");
  o.status = *state;
  const json& reason = field(doc, "reason", "/reason");
  if (!reason.is_string()) refuse("/reason", "must be a string");
  o.reason = reason.get<std::string>();
  const json& wall = field(doc, "wall_s", "/wall_s");
  if (!wall.is_number() || !(wall.get<double>() >= 0)) refuse("/wall_s", "must be a number >= 0");
  o.wall_s = wall.get<double>();
  const json& metrics = field(doc, "metrics", "/metrics");
  if (!metrics.is_object()) refuse("/metrics", "must be an object");
  for (const auto& [k, v] : metrics.items()) o.metrics[k] = read_number(v, "/metrics/" + k);
  const json& names = field(doc, "series_names", "/series_names");
  if (!names.is_array()) refuse("/series_names", "must be an array of strings");
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!names[i].is_string()) refuse("/series_names/" + std::to_string(i), "must be a string");
    o.series_names.push_back(names[i].get<std::string>());
  }
  const json& rows = field(doc, "series", "/series");
  if (!rows.is_array()) refuse("/series", "must be an array of rows");
  o.series.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string path = "/series/" + std::to_string(i);
    if (!rows[i].is_array() || rows[i].size() != o.series_names.size())
      refuse(path, "must be a row of " + std::to_string(o.series_names.size()) + " values");
    std::vector<double> row;
    row.reserve(rows[i].size());
    for (std::size_t j = 0; j < rows[i].size(); ++j)
      row.push_back(read_number(rows[i][j], path + "/" + std::to_string(j)));
    o.series.push_back(std::move(row));
  }
  const json& summary = field(doc, "summary", "/summary");
  if (!summary.is_null() && !summary.is_object()) refuse("/summary", "must be an object or null");
  if (summary.is_object()) o.summary_json = summary.dump();
  return o;
}

TrialOutcome accepted_remote_outcome(const ClaimedTrial& sent, TrialOutcome o) {
  if (o.status != TrialState::Pruned) return o;
  std::string wrong;
  if (!sent.prune) {
    wrong = "the runner reported the trial pruned, but no prune rule was sent with it";
  } else {
    const std::string key = pruned_bound_metric(sent.prune->metric);
    const auto it = o.metrics.find(key);
    if (it == o.metrics.end() || !(it->second > sent.prune->above))
      wrong = "the runner reported the trial pruned without " + key + " above " +
              std::to_string(sent.prune->above);
  }
  if (wrong.empty()) return o;
  TrialOutcome failed;
  failed.status = TrialState::Failed;
  failed.reason = wrong;
  failed.wall_s = o.wall_s;
  return failed;
}

}  // namespace shelter
