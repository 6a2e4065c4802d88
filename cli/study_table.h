#pragma once
/// A study's trials as an aligned table for a terminal (`shelter studies show ID --table`,
/// `make demo`): one row per trial, its parameters by their short names, then its metrics.
#include <string>
#include <vector>

#include "store/study_store.h"

namespace shelter::cli {

/// "/mooring/stiffness" -> "stiffness"; "variant" stays as it is.
std::string short_name(const std::string& pointer);

/// The table's text: a header, a rule and one line per trial.
std::string trial_table(const StudyRecord& s, const std::vector<TrialRecord>& trials,
                        const std::vector<std::string>& metrics);

}  // namespace shelter::cli
