#pragma once
/// Where a coordinator's trials run when they do not run on its own threads: runners in other
/// processes (MPI ranks, HTTP workers). The coordinator alone claims trials in the store,
/// holds their leases and writes their results; a runner only receives a resolved
/// scene and sends back what the run gave. A runner that goes silent loses its trial, which the
/// coordinator sends back to the queue.
#include <atomic>
#include <functional>
#include <string>

#include "store/study_store.h"

namespace shelter {

/// How a remote run ended.
enum class RemoteEnd {
  Done,       ///< the runner sent an outcome
  Lost,       ///< the runner died or went silent past its lease: the trial goes back to the queue
  Cancelled,  ///< the coordinator's cancel flag was set: the runner was told to stop
};

/// A pool of remote runners, shared by every sweep of a coordinator process; thread-safe.
class RemoteRunners {
 public:
  virtual ~RemoteRunners() = default;

  /// Blocks until a runner is free and reserves it; returns its handle, or -1 when
  /// `give_up()` turns true first (checked a few times a second) or no runner will ever come.
  virtual int reserve(const std::function<bool()>& give_up) = 0;
  /// Frees a reserved runner that was given nothing to run.
  virtual void unreserve(int runner) = 0;
  /// Runs `trial` on the reserved runner and waits for it; the reservation ends with the call.
  /// `outcome` is filled when Done; `why` names the runner and says what happened when Lost.
  virtual RemoteEnd run(int runner, const ClaimedTrial& trial, const std::atomic<bool>* cancel,
                        TrialOutcome& outcome, std::string& why) = 0;
};

}  // namespace shelter
