#include "api_views.h"

#include <algorithm>
#include <cmath>

#include "api_error.h"
#include "store/study_export.h"

namespace shelter {

using nlohmann::json;

namespace {

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

}  // namespace

json progress_view(const TrialCounts& c, double mean_trial_s) {
  json p = {{"total", c.total},
            {"finished", c.finished()},
            {"queued", c.queued},
            {"running", c.running},
            {"complete", c.complete},
            {"unstable", c.unstable},
            {"failed", c.failed},
            {"cancelled", c.cancelled},
            {"cache_hits", c.cache_hits},
            {"fraction", c.total > 0 ? static_cast<double>(c.finished()) / c.total : 1.0},
            {"eta_s", nullptr}};
  if (mean_trial_s > 0 && c.queued + c.running > 0)
    p["eta_s"] = mean_trial_s * (c.total - c.finished());
  return p;
}

double mean_trial_seconds(const std::vector<TrialRecord>& trials) {
  double sum = 0;
  int n = 0;
  for (const auto& t : trials)
    if (!t.cache_hit && std::isfinite(t.wall_s) && t.wall_s > 0) {
      sum += t.wall_s;
      ++n;
    }
  return n > 0 ? sum / n : 0;
}

bool study_has_ended(const std::string& status) {
  const auto s = study_state_named(status);
  return s == StudyState::Complete || s == StudyState::Cancelled || s == StudyState::OutOfTime ||
         s == StudyState::Failed;
}

json study_summary_view(const StudyRecord& s, const TrialCounts& c, const TrialTimes& times,
                        const std::string& status) {
  return {{"id", s.id},
          {"name", s.name},
          {"kind", s.kind},
          {"status", status},
          {"progress", progress_view(c, 0)},
          {"created_at", s.created_at},
          {"started_at", number_or_null(times.first_started_at)},
          {"finished_at",
           study_has_ended(status) ? number_or_null(times.last_finished_at) : json(nullptr)}};
}

json study_view(const StudyRecord& s, const TrialCounts& c, const TrialTimes& times,
                const std::string& status, double mean_trial_s) {
  json v = study_summary_view(s, c, times, status);
  v["progress"] = progress_view(c, mean_trial_s);
  v["spec_hash"] = s.spec_hash;
  v["parameters"] = s.parameters;
  v["record"] = s.record;
  v["spec"] = s.spec;
  v["status_text"] = s.status_text;
  v["error"] = s.status == StudyState::Failed ? json(s.status_text) : json(nullptr);
  v["best"] = nullptr;  // filled by the handler (study_best.h)
  return v;
}

json trial_view(const StudyRecord& study, const TrialRecord& trial) {
  json v = export_json(study, {trial})["trials"][0];
  v["id"] = trial.id;
  v["study_id"] = study.id;
  return v;
}

json series_view(const TrialRecord& t, const std::vector<std::string>& names) {
  std::vector<std::string> wanted = names.empty() ? t.series_names : names;
  if (!t.series_names.empty() && t.series_names[0] == "t" &&
      std::find(wanted.begin(), wanted.end(), "t") == wanted.end())
    wanted.insert(wanted.begin(), "t");
  std::vector<InputProblem> problems;
  json series = json::object();
  for (const auto& n : wanted) {
    const auto it = std::find(t.series_names.begin(), t.series_names.end(), n);
    if (it == t.series_names.end()) {
      problems.push_back({"?names", "trial " + std::to_string(t.id) + " has no series \"" + n +
                                        "\" (it has " + json(t.series_names).dump() + ")"});
      continue;
    }
    const auto col = static_cast<std::size_t>(it - t.series_names.begin());
    json values = json::array();
    for (const auto& row : t.series) values.push_back(number_or_null(row[col]));
    series[n] = std::move(values);
  }
  if (!problems.empty()) throw ApiError(400, "unknown series name", problems);
  return {{"trial", t.id}, {"names", wanted}, {"series", series}};
}

}  // namespace shelter
