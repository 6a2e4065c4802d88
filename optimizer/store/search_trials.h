#pragma once
/// The store's side of an optimisation study: trials made one at a time as NLopt asks for
/// them, results reused by scene hash, the study's outcome in words.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "store/study_store.h"

namespace shelter {

/// A trial of an optimisation study as stored.
struct StoredTrial {
  std::int64_t id = 0;                    ///< row id
  std::string scene_hash;                 ///< sha256 of the scene
  TrialState status = TrialState::Queued;  ///< trial state
  std::string reason;                     ///< why, when not complete
  double fidelity_dp = 0;                 ///< particle spacing (m)
  double wall_s = 0;                      ///< run wall time (s)
  bool cache_hit = false;                 ///< result copied from an earlier trial
  std::string owner;                      ///< who holds it while running
  std::map<std::string, double> metrics;  ///< named metrics
};

/// A new trial: what it is and where it belongs.
struct NewTrial {
  int number = 0;          ///< position in the study's sequence
  nlohmann::json params;   ///< the design
  nlohmann::json scene;    ///< the resolved scene
  std::string scene_hash;  ///< its hash
  double fidelity_dp = 0;  ///< its particle spacing (m)
  std::string phase;       ///< "search", "refine" or "verify"
  int run = 0;             ///< NLopt run (discrete combination)
};

/// Optimisation statements on the study store's connection.
class SearchTrials {
 public:
  /// Works on `store`'s connection.
  explicit SearchTrials(StudyStore& store) : store_(store) {}

  /// The study of this spec hash, created (kind "optimize", status "running") when new.
  std::int64_t open_study(const std::string& name, const nlohmann::json& spec,
                          const std::string& spec_hash, const std::vector<std::string>& parameters,
                          const std::vector<std::string>& record, bool& created);
  /// Trial `number` of the study, when there is one.
  std::optional<StoredTrial> trial(std::int64_t study_id, int number);
  /// Removes a trial (an unfinished one from an interrupted run, before it is redone).
  void remove_trial(std::int64_t trial_id);
  /// Inserts a trial in state running, held by `owner` under a lease of `lease_s` (renewed
  /// by heartbeat like a sweep's claim); returns its id.
  std::int64_t start_trial(std::int64_t study_id, const NewTrial& t, const std::string& owner,
                           double now, double lease_s);
  /// Claims a requeued (queued or cancelled) trial again for `owner` under a new lease, one
  /// more attempt; false when it is not waiting (a live owner still holds it).
  bool restart_trial(std::int64_t trial_id, const std::string& owner, double now, double lease_s);
  /// A finished trial of the same scene in any study whose result can stand for this one:
  /// complete or unstable, or pruned above `prune_above` when given.
  std::optional<StoredTrial> reusable(const std::string& scene_hash, std::int64_t except,
                                      std::optional<double> prune_above);
  /// Completes the owner's running trial with a copy of `source`'s status, metrics, series
  /// and summary; false (nothing written) when the owner lost its lease.
  bool copy_result(std::int64_t trial_id, std::int64_t source_id, const std::string& owner,
                   double now);
  /// Stores the value given to NLopt and the feasibility of a trial.
  void judge(std::int64_t trial_id, double objective, bool feasible);
  /// Stores the study's status and its outcome in words (and the report as JSON).
  void set_status(std::int64_t study_id, StudyState status, const std::string& text,
                  const nlohmann::json& result);

 private:
  StudyStore& store_;
};

}  // namespace shelter
