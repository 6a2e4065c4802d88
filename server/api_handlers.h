#pragma once
/// The API's request handlers. Each answers JSON (or CSV) and throws ApiError
/// or InputError for a refused request; api_routes turns those into error replies.
#include <httplib.h>

#include <cstdint>

#include "study_service.h"

namespace shelter {

/// GET /api/health: version, queue length, workers and workers busy.
void get_health(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// GET /api/presets: each preset scene with its estimated particles, steps and cost.
void get_presets(StudyService& s, const httplib::Request& req, httplib::Response& res);

/// GET /api/studies: every study with status and progress.
void get_studies(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// POST /api/studies: submit a study document; 201 with its id (200 when already stored).
void post_study(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// POST /api/studies/estimate: the checks and estimate of POST /api/studies, nothing written.
void post_study_estimate(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// GET /api/studies/{id}?best_by=M&best_direction=min|max: status, error, progress, spec, best.
void get_study(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// POST /api/studies/{id}/cancel.
void post_cancel(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// POST /api/studies/{id}/retry: queue a failed study again.
void post_retry(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// GET /api/studies/{id}/trials?after=N&status=a,b.
void get_study_trials(StudyService& s, const httplib::Request& req, httplib::Response& res);

/// GET /api/trials/{id}: one trial with metrics and summary.
void get_trial(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// GET /api/trials/{id}/series?names=a,b: series columns as JSON.
void get_trial_series(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// GET /api/trials/{id}/series.csv: the whole series as CSV (as `studies export --series`).
void get_trial_series_csv(StudyService& s, const httplib::Request& req, httplib::Response& res);

/// POST /api/workers/claim {"worker", "wait_s"}: a trial to run (200) or none yet (204).
void post_worker_claim(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// POST /api/workers/trials/{id}/heartbeat {"lease"}: renews the lease; 409 when not held.
void post_worker_heartbeat(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// POST /api/workers/trials/{id}/release {"lease"}: a stopping worker hands the trial back
/// (requeued at once); 409 when not held.
void post_worker_release(StudyService& s, const httplib::Request& req, httplib::Response& res);
/// POST /api/workers/trials/{id}/result {"lease", "outcome"}: the run's outcome; 409 when not
/// held, 400 naming the field when the outcome is malformed.
void post_worker_result(StudyService& s, const httplib::Request& req, httplib::Response& res);

}  // namespace shelter
