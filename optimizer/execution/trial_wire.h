#pragma once
/// The wire form of what a remote runner receives and sends back (MPI ranks and HTTP workers
/// alike): a trial to run as JSON, and a run's outcome as JSON, checked field by field when
/// read so that a bad or forged reply is refused by name and nothing of it is stored.
#include <nlohmann/json.hpp>

#include "store/study_store.h"

namespace shelter {

/// {"trial": id, "number": n, "params": {...}, "scene": {...}, "scene_hash": "..."}, with
/// "prune": {"metric": name, "above": value} for an optimisation's pruned search.
nlohmann::json trial_to_wire(const ClaimedTrial& trial);
/// The trial of trial_to_wire; throws InputError naming the field.
ClaimedTrial trial_from_wire(const nlohmann::json& doc);

/// {"status", "reason", "wall_s", "metrics": {name: value|null}, "series_names": [...],
/// "series": [[...]], "summary": {...}|null}; a NaN becomes null.
nlohmann::json outcome_to_wire(const TrialOutcome& outcome);
/// The outcome of outcome_to_wire; throws InputError naming the field (a status other than
/// complete, unstable, failed or pruned, a metric that is not a number, a series row of the
/// wrong length ...). Whether "pruned" may stand is for the coordinator, which knows the rule
/// it sent (accepted_remote_outcome).
TrialOutcome outcome_from_wire(const nlohmann::json& doc);

/// A remote runner's outcome for `sent`, as the coordinator may store it: a "pruned" outcome
/// stands only for a trial sent with a prune rule and with its bound above the threshold, else
/// it becomes "failed" with the reason.
TrialOutcome accepted_remote_outcome(const ClaimedTrial& sent, TrialOutcome outcome);

}  // namespace shelter
