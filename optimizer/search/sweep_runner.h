#pragma once
/// Runs the queued trials of a study: a few worker threads that hand every store access to the
/// process's one writer (store_writer.h), leases renewed by a LeaseKeeper, clean stop on
/// cancellation, and the study's status (running, complete, cancelled, queued, failed) stored.
#include <atomic>
#include <functional>
#include <optional>

#include "execution/remote_runners.h"
#include "store/lease_terms.h"
#include "store/store_writer.h"

namespace shelter {

/// Something that happened during a sweep, reported to the caller (serialised).
struct SweepEvent {
  enum class Kind { TrialFinished, TrialRequeued, Tick };
  Kind kind = Kind::Tick;               ///< what happened
  std::optional<ClaimedTrial> trial;    ///< the trial (TrialFinished)
  std::optional<TrialOutcome> outcome;  ///< its outcome (TrialFinished, not cached)
  std::string message;                  ///< TrialRequeued: which runner lost it and why
  TrialCounts counts;                   ///< the study's counts after the event
  int computed = 0;                     ///< trials run by this sweep so far
  int cache_hits = 0;                   ///< trials completed from stored results so far
  double elapsed_s = 0;                 ///< wall time since the sweep started
};

/// How a sweep runs.
struct SweepOptions {
  int jobs = 1;                                     ///< trials run at once (threads)
  int threads_per_job = 1;                          ///< OpenMP threads of each trial
  LeaseTerms lease;                                 ///< lease and heartbeat of a running trial
  double tick_s = 0.25;                             ///< how often a Tick event is sent
  const std::atomic<bool>* cancel = nullptr;        ///< set to stop: running trials end cancelled
  const std::atomic<bool>* drain = nullptr;         ///< set to stop claiming: running trials finish
  std::function<void(const SweepEvent&)> on_event;  ///< optional progress callback
  /// Optional: run trials on these remote runners instead of this process's threads (`jobs`
  /// is then how many may be out at once); this process still claims and writes every trial.
  RemoteRunners* remote = nullptr;
};

/// What a sweep did.
struct SweepReport {
  TrialCounts counts;      ///< the study's counts at the end
  int requeued = 0;        ///< stale or cancelled trials sent back to the queue at the start
  int computed = 0;        ///< trials run
  int cache_hits = 0;      ///< trials completed from stored results (including already final)
  int lease_lost = 0;      ///< results not stored because their lease had run out
  int runner_lost = 0;     ///< trials sent back to the queue because their remote runner was lost
  bool cancelled = false;  ///< stopped by the cancel flag
  double wall_s = 0;       ///< wall time of the sweep
};

/// Runs every queued trial of `study_id` until none is left or the sweep is cancelled; a
/// store error ends the study `failed` with the message and is rethrown.
SweepReport run_sweep(StoreWriter& writer, std::int64_t study_id, const SweepOptions& options);

}  // namespace shelter
