#pragma once
/// A study's trials as CSV (one row per trial) or JSON, optionally with their series.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "store/study_store.h"

namespace shelter {

/// Metric columns of an export: the study's record list, else every metric seen, sorted.
std::vector<std::string> export_metric_names(const StudyRecord& study,
                                             const std::vector<TrialRecord>& trials);

/// One row per trial: trial, status, reason, scene_hash, fidelity_dp, cache_hit, wall_s,
/// (optimisation studies: phase, objective, feasible), then each parameter, then each metric.
std::string export_csv(const StudyRecord& study, const std::vector<TrialRecord>& trials);

/// The series of every trial in long form: trial, then the series columns.
std::string export_series_csv(const std::vector<TrialRecord>& trials);

/// The study and its trials (with series when they were loaded).
nlohmann::json export_json(const StudyRecord& study, const std::vector<TrialRecord>& trials);

/// A CSV field, quoted when it holds a comma, quote or newline.
std::string csv_field(const std::string& text);

}  // namespace shelter
