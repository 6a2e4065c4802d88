#pragma once
/// The one loop of a process that runs trials for a coordinator elsewhere (an MPI rank, a
/// `shelter worker` over HTTP): take a trial from the link, simulate it on a thread while the
/// link keeps its hold on it, then send back what the run gave, or hand the trial back when
/// the worker was stopped. The coordinator alone writes the store. What differs between MPI and
/// HTTP (how a trial arrives, how a heartbeat goes, how a result is sent) is a TrialLink.
#include <optional>

#include "store/study_store.h"

namespace shelter {

/// A trial as a worker received it, with the threads to run it on.
struct HandedTrial {
  ClaimedTrial trial;  ///< the trial and its resolved scene (trial_wire.h)
  int threads = 1;     ///< OpenMP threads of its run
};

/// How a worker talks to its coordinator.
class TrialLink {
 public:
  virtual ~TrialLink() = default;
  /// Waits a while for the next trial; empty when none came (or when the worker stops).
  virtual std::optional<HandedTrial> next() = 0;
  /// Called a few times a second while a trial runs: heartbeats and listens. False once the
  /// coordinator took the trial back (cancelled it, or gave it to another worker): its run is
  /// stopped and nothing is sent.
  virtual bool keep(const HandedTrial& trial) = 0;
  /// Sends the outcome of a run that ended by itself.
  virtual void report(const HandedTrial& trial, const TrialOutcome& outcome) = 0;
  /// The worker stopped the trial's run itself (stopping()): hands the trial back.
  virtual void hand_back(const HandedTrial& trial) = 0;
  /// True once the worker must stop: a signal, a stop from the coordinator, an idle limit.
  virtual bool stopping() const = 0;
};

/// Runs trials from `link` until it is stopping; returns how many were reported.
int run_handed_trials(TrialLink& link);

}  // namespace shelter
