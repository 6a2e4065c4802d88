#include "store/study_export.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "study/metric_grade.h"

namespace shelter {

using nlohmann::json;

namespace {

std::string number(double v) {
  if (std::isnan(v)) return "";
  return json(v).dump();  // shortest text that reads back to the same double
}

std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return number(v.get<double>());
  return v.dump();
}

json metric_value(double v) {
  return std::isnan(v) ? json(nullptr) : json(v);
}

}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::vector<std::string> export_metric_names(const StudyRecord& study,
                                             const std::vector<TrialRecord>& trials) {
  if (!study.record.empty()) return study.record;
  std::set<std::string> names;
  for (const auto& t : trials)
    for (const auto& [k, v] : t.metrics) names.insert(k);
  return {names.begin(), names.end()};
}

std::string export_csv(const StudyRecord& study, const std::vector<TrialRecord>& trials) {
  const auto metrics = export_metric_names(study, trials);
  const bool optimize = study.kind == "optimize";
  std::string out = "trial,status,reason,scene_hash,fidelity_dp,cache_hit,wall_s";
  if (optimize) out += ",phase,objective,feasible";
  for (const auto& p : study.parameters) out += ',' + csv_field(p);
  for (const auto& m : metrics) out += ',' + csv_field(m);
  out += "\n";
  for (const auto& t : trials) {
    for (const std::string& f :
         {std::to_string(t.number), std::string(state_name(t.status)), csv_field(t.reason), t.scene_hash,
          number(t.fidelity_dp), std::string(t.cache_hit ? "1" : "0"), number(t.wall_s)}) {
      out += f;
      out += ',';
    }
    out.pop_back();
    if (optimize) out += ',' + t.phase + ',' + number(t.objective) + ',' + (t.feasible ? "1" : "0");
    for (const auto& p : study.parameters) {
      out += ',';
      if (t.params.contains(p)) out += csv_field(value_text(t.params[p]));
    }
    for (const auto& m : metrics) {
      const auto it = t.metrics.find(m);
      out += ',';
      if (it != t.metrics.end()) out += number(it->second);
    }
    out += "\n";
  }
  return out;
}

std::string export_series_csv(const std::vector<TrialRecord>& trials) {
  std::vector<std::string> columns;
  for (const auto& t : trials)
    for (const auto& c : t.series_names)
      if (std::find(columns.begin(), columns.end(), c) == columns.end()) columns.push_back(c);
  std::string out = "trial";
  for (const auto& c : columns) out += ',' + csv_field(c);
  out += "\n";
  for (const auto& t : trials)
    for (const auto& row : t.series) {
      out += std::to_string(t.number);
      for (const auto& c : columns) {
        const auto it = std::find(t.series_names.begin(), t.series_names.end(), c);
        out += ',';
        if (it != t.series_names.end())
          out += number(row[static_cast<std::size_t>(it - t.series_names.begin())]);
      }
      out += "\n";
    }
  return out;
}

json export_json(const StudyRecord& study, const std::vector<TrialRecord>& trials) {
  json out = {{"study",
               {{"id", study.id},
                {"name", study.name},
                {"kind", study.kind},
                {"spec_hash", study.spec_hash},
                {"parameters", study.parameters},
                {"record", study.record},
                {"created_at", study.created_at},
                {"spec", study.spec},
                {"status", state_text(study.status)},
                {"status_text", study.status_text}}},
              {"trials", json::array()}};
  for (const auto& t : trials) {
    json metrics = json::object();
    for (const auto& [k, v] : t.metrics) metrics[k] = metric_value(v);
    json row = {{"trial", t.number},
                {"status", state_name(t.status)},
                {"reason", t.reason},
                {"params", t.params},
                {"scene_hash", t.scene_hash},
                {"fidelity_dp", t.fidelity_dp},
                {"cache_hit", t.cache_hit},
                {"attempts", t.attempts},
                {"wall_s", metric_value(t.wall_s)},
                {"metrics", metrics},
                {"screening", screening_grade_metrics(t.metrics)}};
    if (study.kind == "optimize") {
      row["phase"] = t.phase;
      row["objective"] = metric_value(t.objective);
      row["feasible"] = t.feasible;
    }
    if (!t.series_names.empty()) {
      json rows = json::array();
      for (const auto& r : t.series) {
        json jr = json::array();
        for (double v : r) jr.push_back(metric_value(v));
        rows.push_back(jr);
      }
      row["series"] = {{"names", t.series_names}, {"rows", rows}};
    }
    out["trials"].push_back(row);
  }
  return out;
}

}  // namespace shelter
