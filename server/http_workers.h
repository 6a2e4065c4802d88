#pragma once
/// The `shelter worker` processes of one server, as remote runners of its
/// sweeps: a worker asks for a trial by a long poll, heartbeats while it runs it and posts the
/// outcome; the server alone writes the store. Each handed-out trial carries a lease key that
/// only its worker knows: heartbeats and results for a trial must present it, and a trial whose
/// worker stays silent past the lease goes back to the study's queue.
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "execution/remote_runners.h"
#include "store/lease_terms.h"

namespace shelter {

/// A trial as handed to a worker.
struct WorkerAssignment {
  nlohmann::json trial;  ///< trial_to_wire()
  std::string lease;     ///< the key its heartbeats and result must carry
  LeaseTerms terms;      ///< its lease (a worker silent this long loses it) and heartbeat
};

/// What a heartbeat or a result post found.
enum class WorkerReply {
  Accepted,  ///< the worker holds the trial
  NotHeld,   ///< no such trial out, another worker's, or taken back (lost or cancelled)
};

/// The server's pool of HTTP workers; thread-safe (request threads and sweep threads).
class HttpWorkers : public RemoteRunners {
 public:
  /// A trial is taken back from a worker silent for the lease of `terms`.
  explicit HttpWorkers(LeaseTerms terms) : terms_(terms) {}

  /// A worker's long poll: waits up to `wait_s` for a sweep to hand it a trial.
  std::optional<WorkerAssignment> claim(const std::string& worker, double wait_s);
  /// Renews the lease of a trial.
  WorkerReply heartbeat(std::int64_t trial_id, const std::string& lease);
  /// Hands a trial's outcome to the sweep that waits for it.
  WorkerReply finish(std::int64_t trial_id, const std::string& lease, TrialOutcome outcome);
  /// A stopping worker hands its trial back: it returns to the study's queue at once.
  WorkerReply release(std::int64_t trial_id, const std::string& lease);
  /// Workers polling now, and trials out with workers.
  std::pair<int, int> load() const;
  /// Wakes every poll and every waiting sweep: polls return empty, reservations end.
  void stop();

  int reserve(const std::function<bool()>& give_up) override;
  void unreserve(int runner) override;
  RemoteEnd run(int runner, const ClaimedTrial& trial, const std::atomic<bool>* cancel,
                TrialOutcome& outcome, std::string& why) override;

 private:
  struct WaitingWorker {
    std::string worker;
    bool reserved = false;
    std::optional<WorkerAssignment> given;
  };
  struct HandedOutTrial {
    std::string worker;
    std::string lease;
    double last_seen = 0;
    bool released = false;
    std::optional<TrialOutcome> outcome;
  };

  /// The trial out under this key and still waiting for its worker; nullptr otherwise (the
  /// caller holds the mutex).
  HandedOutTrial* handed_out(std::int64_t trial_id, const std::string& lease);

  const LeaseTerms terms_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  int next_waiting_ = 0;
  bool stopping_ = false;
  std::map<int, std::shared_ptr<WaitingWorker>> waiting_;
  std::map<std::int64_t, std::shared_ptr<HandedOutTrial>> handed_out_;
};

}  // namespace shelter
