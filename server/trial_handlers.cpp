// The trial endpoints: one trial, its series as JSON, its series as CSV.
#include "api_error.h"
#include "api_handlers.h"
#include "api_views.h"
#include "request_params.h"
#include "store/study_export.h"

namespace shelter {

using nlohmann::json;

namespace {

/// The trial and its study, read under one hold of the connection; ApiError 404 when absent.
std::pair<StudyRecord, TrialDetail> load_trial(StudyService& s, const httplib::Request& req) {
  const std::int64_t id = path_id(req, "trial");
  auto found = s.store().with([&](StudyStore& store) {
    std::optional<std::pair<StudyRecord, TrialDetail>> out;
    if (auto d = store.trial(id))
      if (auto study = store.study(d->study_id)) out.emplace(std::move(*study), std::move(*d));
    return out;
  });
  if (!found) throw ApiError(404, "no trial " + std::to_string(id));
  return std::move(*found);
}

}  // namespace

void get_trial(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  auto [study, detail] = load_trial(s, req);
  detail.trial.series_names.clear();
  detail.trial.series.clear();
  json v = trial_view(study, detail.trial);
  v["summary"] = detail.summary_json.empty() ? json(nullptr) : json::parse(detail.summary_json);
  v["scene"] = detail.scene.is_discarded() ? json(nullptr) : detail.scene;
  reply_json(res, 200, v);
}

void get_trial_series(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  const auto [study, detail] = load_trial(s, req);
  reply_json(res, 200, series_view(detail.trial, query_list(req, "names")));
}

void get_trial_series_csv(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  const auto [study, detail] = load_trial(s, req);
  res.status = 200;
  res.set_content(export_series_csv({detail.trial}), "text/csv");
}

}  // namespace shelter
