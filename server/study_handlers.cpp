// The study endpoints: list, submit, show, cancel, retry, and a study's trials.
#include <algorithm>

#include "api_error.h"
#include "api_handlers.h"
#include "api_views.h"
#include "request_params.h"
#include "study_best.h"

namespace shelter {

using nlohmann::json;

namespace {

}  // namespace

void get_studies(StudyService& s, const httplib::Request&, httplib::Response& res) {
  json out = json::array();
  s.store().with([&](StudyStore& store) {
    for (const auto& study : store.studies()) {
      const TrialCounts c = store.counts(study.id);
      out.push_back(
          study_summary_view(study, c, store.trial_times(study.id), study_status(study, c)));
    }
    return 0;
  });
  reply_json(res, 200, {{"studies", out}});
}

void post_study(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  const SubmitResult r = s.submit(req.body);
  res.set_header("Location", "/api/studies/" + std::to_string(r.id));
  reply_json(res, r.created ? 201 : 200,
             {{"id", r.id},
              {"created", r.created},
              {"status", r.status},
              {"estimate", estimate_json(r.estimate, r.predicted)}});
}

void post_study_estimate(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  const SubmitResult r = s.estimate(req.body);
  reply_json(res, 200,
             {{"status", r.status}, {"estimate", estimate_json(r.estimate, r.predicted)}});
}

void get_study(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  const std::int64_t id = path_id(req, "study");
  const json v = s.store().with([&](StudyStore& store) -> json {
    const auto study = store.study(id);
    if (!study) return nullptr;
    const TrialCounts c = store.counts(id);
    const auto trials = store.trials(id, false);
    const BestQuery q =
        best_query(*study, req.get_param_value("best_by"), req.get_param_value("best_direction"));
    const double mean_s = mean_trial_seconds(trials);
    json v = study_view(*study, c, store.trial_times(id), study_status(*study, c), mean_s);
    v["progress"]["eta_basis"] = mean_s > 0 ? json("measured") : json();
    if (mean_s <= 0 && c.queued + c.running > 0) {  // no trial's own rate yet: the cost model's
      const double predicted = s.predicted_remaining_s(store, id);
      if (predicted > 0) {
        v["progress"]["eta_s"] = predicted;
        v["progress"]["eta_basis"] = "predicted";
      }
    }
    v["best"] = study_best(*study, trials, q);
    return v;
  });
  if (v.is_null()) throw ApiError(404, "no study " + std::to_string(id));
  reply_json(res, 200, v);
}

void post_cancel(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  const std::int64_t id = path_id(req, "study");
  const std::string status = s.cancel(id);
  reply_json(res, status == "cancelling" ? 202 : 200, {{"id", id}, {"status", status}});
}

void post_retry(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  const std::int64_t id = path_id(req, "study");
  reply_json(res, 200, {{"id", id}, {"status", s.retry(id)}});
}

void get_study_trials(StudyService& s, const httplib::Request& req, httplib::Response& res) {
  const std::int64_t id = path_id(req, "study");
  const auto after = query_int(req, "after", -1);
  std::vector<TrialState> statuses;
  std::vector<InputProblem> problems;
  for (const auto& st : query_list(req, "status")) {
    if (const auto state = trial_state_named(st))
      statuses.push_back(*state);
    else
      problems.push_back({"?status", "unknown trial status \"" + st +
                                         "\" (queued, running, complete, unstable, failed, "
                                         "pruned, cancelled)"});
  }
  if (!problems.empty()) throw ApiError(400, "bad query parameter", problems);
  const json v = s.store().with([&](StudyStore& store) -> json {
    const auto study = store.study(id);
    if (!study) return nullptr;
    json trials = json::array();
    for (const auto& t : store.trials(id, false)) {
      if (after && t.number <= *after) continue;
      if (!statuses.empty() &&
          std::find(statuses.begin(), statuses.end(), t.status) == statuses.end())
        continue;
      trials.push_back(trial_view(*study, t));
    }
    return {{"study", id}, {"trials", trials}};
  });
  if (v.is_null()) throw ApiError(404, "no study " + std::to_string(id));
  reply_json(res, 200, v);
}

}  // namespace shelter
