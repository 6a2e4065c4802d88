#pragma once
/// The study store: studies, trials, metrics and series in one SQLite file,
/// written by one connection per process (store_writer.h); each finished trial is one
/// transaction. Sweep and optimisation trials share one lease model: claimed or started with a
/// lease, renewed by heartbeat, requeued per study when the lease runs out or the owner dies.
#include <cstdint>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "store/sqlite_db.h"
#include "study/prune_rule.h"
#include "study/states.h"
#include "study/study_resolution.h"

namespace shelter {

/// The state a stored trial's status column holds; throws StoreError for any other text.
TrialState stored_trial_state(const std::string& text);

/// Thrown by a study's runner after it has stored the study `failed` with this message: the
/// caller reports it and writes nothing more (a retry may already have queued the study again).
class StudyFailedError : public StoreError {
 public:
  /// Builds the error from the stored message.
  explicit StudyFailedError(const std::string& message) : StoreError(message) {}
};

/// A study as stored.
struct StudyRecord {
  std::int64_t id = 0;                  ///< row id
  std::string name;                     ///< from the spec
  std::string kind;                     ///< "sweep" or "optimize"
  std::string spec_hash;                ///< identifies the spec
  nlohmann::json spec;                  ///< the study document
  std::vector<std::string> parameters;  ///< grid or variable pointers, in order
  std::vector<std::string> record;      ///< metrics to show (empty = all)
  double created_at = 0;                ///< unix seconds
  std::optional<StudyState> status;  ///< empty for a study stored before studies had one
  std::string status_text;  ///< how it ended in words; a failed study's error message
  nlohmann::json result;    ///< optimisation: the stored report (result_json), else null
};

/// Trials of a study by state.
struct TrialCounts {
  int total = 0, queued = 0, running = 0, complete = 0, unstable = 0, failed = 0, cancelled = 0;
  int pruned = 0;      ///< optimisation trials stopped early or skipped by a design constraint
  int cache_hits = 0;  ///< trials whose result was copied from an earlier trial of the same scene
  /// Trials in a final state.
  int finished() const { return complete + unstable + failed + pruned; }
};

/// When a study's trials ran, in unix seconds (NaN when no trial has).
struct TrialTimes {
  double first_started_at = std::numeric_limits<double>::quiet_NaN();  ///< earliest trial start
  double last_finished_at = std::numeric_limits<double>::quiet_NaN();  ///< latest trial end
};

/// A trial handed to a worker.
struct ClaimedTrial {
  std::int64_t id = 0;     ///< row id
  int number = 0;          ///< grid position
  nlohmann::json params;   ///< {pointer: value}
  nlohmann::json scene;    ///< the resolved scene
  std::string scene_hash;  ///< sha256 of the scene
  bool cached = false;     ///< already completed from a stored result of the same scene
  /// An optimisation's search trial sent to a remote runner: stop the run under this rule and
  /// report it "pruned" with its bound (pruned_bound_metric). Never set for a sweep's trial.
  std::optional<PruneRule> prune;
};

/// What a finished run leaves in the store.
struct TrialOutcome {
  TrialState status = TrialState::Failed;   ///< complete, unstable, failed or pruned
  std::string reason;                       ///< why, when not complete
  double wall_s = 0;                        ///< run wall time (s)
  std::map<std::string, double> metrics;    ///< named metrics
  std::vector<std::string> series_names;    ///< series columns
  std::vector<std::vector<double>> series;  ///< series rows
  std::string summary_json;                 ///< the run's summary.json
};

/// A stored trial with its results, for show and export.
struct TrialRecord {
  std::int64_t id = 0;                      ///< row id
  int number = 0;                           ///< grid position
  nlohmann::json params;                    ///< {pointer: value}
  std::string scene_hash;                   ///< sha256 of the scene
  double fidelity_dp = 0;                   ///< particle spacing (m)
  TrialState status = TrialState::Queued;   ///< trial state
  std::string reason;                       ///< why, when not complete
  bool cache_hit = false;                   ///< result copied from an earlier trial
  int attempts = 0;                         ///< times it was claimed
  double wall_s = 0;                        ///< run wall time (s), NaN when not run
  std::map<std::string, double> metrics;    ///< named metrics (NaN stored as NULL)
  std::string phase;                        ///< "grid", "search" or "refine"
  double objective = 0;                     ///< optimisation: value given to NLopt (NaN: none)
  bool feasible = false;                    ///< optimisation: met every constraint
  std::vector<std::string> series_names;    ///< filled when asked for series
  std::vector<std::vector<double>> series;  ///< filled when asked for series
};

/// One trial with the study it belongs to, its summary and its series (one-trial views).
struct TrialDetail {
  std::int64_t study_id = 0;  ///< the study's row id
  TrialRecord trial;          ///< the trial, with metrics and series
  std::string summary_json;   ///< the run's summary.json ("" when not run)
  nlohmann::json scene;       ///< the resolved scene it runs (every default filled in)
};

/// The store, one connection; not thread-safe (the coordinator serialises access).
class StudyStore {
 public:
  /// Opens or creates the file and migrates its schema; throws StoreError.
  explicit StudyStore(const std::string& file);

  /// The study with this spec hash, created with all its trials queued when new.
  std::int64_t open_study(const ResolvedStudy& study, bool& created);
  /// Sends the running trials of `study_id` whose lease ran out or whose owner is dead, and
  /// its cancelled trials, back to the queue; no other study's trials; returns how many.
  int requeue_stale(std::int64_t study_id, double now);
  /// Claims the next queued trial (UPDATE ... RETURNING); a trial whose scene is already
  /// complete elsewhere is completed from that result at once (cached = true).
  std::optional<ClaimedTrial> claim(std::int64_t study_id, const std::string& owner, double now,
                                    double lease_s);
  /// Renews the leases of the owner's running trials of one study.
  void heartbeat(std::int64_t study_id, const std::string& owner, double now, double lease_s);
  /// Writes a finished trial in one transaction; false when the owner no longer holds it, in
  /// which case nothing of the outcome is written but the trial's lease_lost count grows.
  bool finish(std::int64_t trial_id, const std::string& owner, const TrialOutcome& outcome,
              double now);
  /// Ends the owner's hold on a trial that did not finish: cancelled (its finished_at the
  /// time of the cancel) or queued.
  void release(std::int64_t trial_id, const std::string& owner, TrialState status,
               const std::string& reason);

  /// Ends the owner's hold on every running trial of a study (after a failed run): queued.
  int release_all(std::int64_t study_id, const std::string& owner, const std::string& reason);
  /// Stores a study's status and its text (a failed study's error message).
  void set_study_status(std::int64_t study_id, StudyState status, const std::string& text);

  /// Marks the queued trials of a study cancelled with `reason` (finished_at now); returns how
  /// many.
  int cancel_queued(std::int64_t study_id, const std::string& reason);

  /// Trial counts of a study.
  TrialCounts counts(std::int64_t study_id);
  /// The first start and the last finish among a study's trials (a cache hit starts and
  /// finishes when it is claimed, a cancelled trial finishes when it is cancelled).
  TrialTimes trial_times(std::int64_t study_id);
  /// All studies, oldest first.
  std::vector<StudyRecord> studies();
  /// One study; empty when there is none with this id.
  std::optional<StudyRecord> study(std::int64_t id);
  /// The trials of a study in grid order, with metrics (and series when asked).
  std::vector<TrialRecord> trials(std::int64_t study_id, bool with_series);
  /// One trial by row id, with metrics, series and summary; empty when there is none.
  std::optional<TrialDetail> trial(std::int64_t trial_id);
  /// The resolved scene of each trial of a study, by trial row id.
  std::map<std::int64_t, nlohmann::json> trial_scenes(std::int64_t study_id);
  /// True when a trial of any study holds a complete result of this scene (a cache hit).
  bool has_complete(const std::string& scene_hash);
  /// The connection, for the search's statements (search_trials.h).
  SqliteDb& db() { return db_; }

 private:
  bool complete_from_cache(const ClaimedTrial& t, const std::string& owner, double now);
  SqliteDb db_;
};

}  // namespace shelter
