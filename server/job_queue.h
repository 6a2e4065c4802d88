#pragma once
/// The server's job queue: studies wait in FIFO order (bounded for new submissions) and a
/// fixed number of worker threads run them, one study per worker. A study can be cancelled
/// while waiting or running; stop() drains the running ones for a grace period.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "study_kinds.h"

namespace shelter {

/// How a job ended, for the runner's clean-up.
enum class JobEnd { Finished, Cancelled, Stopped };

/// Where a study stands in the queue.
enum class JobPlace { None, Waiting, Running };

/// Bounded FIFO of studies and the workers that run them.
class JobQueue {
 public:
  /// Runs one study under `control`; called on a worker thread (reports its own errors).
  using RunFn = std::function<void(std::int64_t id, const JobControl& control)>;
  /// Called on the worker thread after a job, with how it ended (clean-up of the store).
  using DoneFn = std::function<void(std::int64_t id, JobEnd end)>;

  /// Starts `workers` threads; at most `max_waiting` studies may wait for a new push.
  JobQueue(int workers, std::size_t max_waiting, int threads_per_trial, LeaseTerms lease, RunFn run,
           DoneFn done);
  /// Stops with no grace period.
  ~JobQueue();
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;

  /// Queues a study unless it is already waiting or running; false when the queue is full
  /// (a resumed study passes `force` to be queued regardless) or the queue is stopping.
  bool push(std::int64_t id, bool force = false);
  /// Queues a study to run again (a retry): like push(), but when it is running now (a failed
  /// run still winding down) it is queued once that run has ended, not dropped.
  bool push_again(std::int64_t id);
  /// Cancels a waiting study (removed at once) or a running one (its trials end now).
  JobPlace cancel(std::int64_t id);
  /// Where the study is.
  JobPlace place(std::int64_t id) const;
  /// Studies waiting for a worker.
  std::size_t waiting() const;
  /// Workers running a study.
  int busy() const;
  /// Worker threads.
  int workers() const { return static_cast<int>(threads_.size()); }
  /// True when no more studies may be pushed (the queue is at its bound).
  bool full() const;
  /// Starts nothing more; running studies stop claiming trials, and those still running
  /// after `grace_s` are cancelled; joins the workers. Waiting studies stay in the store.
  void stop(double grace_s);

 private:
  struct Running {
    std::atomic<bool> cancel{false};
    std::atomic<bool> drain{false};
    bool by_request = false;
    bool again = false;  // push_again() while running: queue it once this run ends
  };
  void run_jobs();  // one worker thread: runs studies until the queue stops

  const std::size_t max_waiting_;
  const int threads_per_trial_;
  const LeaseTerms lease_;
  RunFn run_;
  DoneFn done_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::int64_t> waiting_;
  std::map<std::int64_t, std::shared_ptr<Running>> running_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace shelter
