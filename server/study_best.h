#pragma once
/// A study's `best` as GET /api/studies/{id} shows it: for an optimisation, the
/// answer trial of its stored report with design, objective, constraint margins and refined
/// figures; for a sweep, the trial with the best value of one metric, the direction stated.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "store/study_store.h"

namespace shelter {

/// How a sweep's best trial is chosen (query ?best_by=METRIC&best_direction=min|max).
struct BestQuery {
  std::string metric;             ///< "" = the study's first recorded metric
  std::string direction = "min";  ///< "min" or "max"
};

/// The best query of a request's parameters; throws ApiError 400 naming ?best_by or
/// ?best_direction when a value is not one this study can use.
BestQuery best_query(const StudyRecord& study, const std::string& best_by,
                     const std::string& direction);

/// The study's best, null when there is none yet (or, for a sweep, no metric to rank by).
nlohmann::json study_best(const StudyRecord& study, const std::vector<TrialRecord>& trials,
                          const BestQuery& query);

}  // namespace shelter
