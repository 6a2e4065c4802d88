#pragma once
/// The wire form of what a remote runner receives and sends back (MPI ranks and HTTP workers
/// alike): a trial to run as JSON, and a run's outcome as JSON, checked field by field when
/// read so that a bad or forged reply is refused by name and nothing of it is stored.
#include <nlohmann/json.hpp>

#include "study_store.h"

namespace shelter {

/// {"trial": id, "number": n, "params": {...}, "scene": {...}, "scene_hash": "..."}.
nlohmann::json trial_to_wire(const ClaimedTrial& trial);
/// The trial of trial_to_wire; throws InputError naming the field.
ClaimedTrial trial_from_wire(const nlohmann::json& doc);

/// {"status", "reason", "wall_s", "metrics": {name: value|null}, "series_names": [...],
/// "series": [[...]], "summary": {...}|null}; a NaN becomes null.
nlohmann::json outcome_to_wire(const TrialOutcome& outcome);
/// The outcome of outcome_to_wire; throws InputError naming the field (a status other than
/// complete, unstable or failed, a metric that is not a number, a series row of the wrong
/// length ...).
TrialOutcome outcome_from_wire(const nlohmann::json& doc);

}  // namespace shelter
