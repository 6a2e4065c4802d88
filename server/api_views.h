#pragma once
/// The JSON the API answers with, built from stored records. A trial's numbers are those of
/// `shelter studies export` (the same export functions make both).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "store/study_store.h"

namespace shelter {

/// A study's progress: counts by state, done fraction and, when `mean_trial_s` > 0 and
/// trials are left, an ETA of mean trial time x trials left (one trial at a time).
nlohmann::json progress_view(const TrialCounts& counts, double mean_trial_s);

/// Mean wall time of the trials that ran (not cache hits); 0 when none did.
double mean_trial_seconds(const std::vector<TrialRecord>& trials);

/// True for the statuses a study ends in: complete, cancelled, out of time, failed.
bool study_has_ended(const std::string& status);

/// One study in a list: id, name, kind, status, progress and its times in unix seconds:
/// created_at, started_at (its first trial's start; null before any) and finished_at (its last
/// trial's end once the study has ended; null before).
nlohmann::json study_summary_view(const StudyRecord& study, const TrialCounts& counts,
                                  const TrialTimes& times, const std::string& status);

/// One study in full: the summary plus status_text, error (a failed study's message),
/// parameters, record, spec and best (null here; study_best.h fills it).
nlohmann::json study_view(const StudyRecord& study, const TrialCounts& counts,
                          const TrialTimes& times, const std::string& status, double mean_trial_s);

/// One trial as exported (trial number, status, params, metrics...) plus its id and study.
nlohmann::json trial_view(const StudyRecord& study, const TrialRecord& trial);

/// Named series columns of a trial: {"trial", "names", "series": {name: [values]}}; "t" is
/// always included. Throws ApiError 400 naming `?names` for a column the trial lacks.
nlohmann::json series_view(const TrialRecord& trial, const std::vector<std::string>& names);

}  // namespace shelter
