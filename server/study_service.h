#pragma once
/// The server's studies: submission (checked in full before anything is written), the job
/// queue that runs them, cancellation, retry of a failed study, resumption at start and the
/// graceful stop. Every write of the process goes through its one StoreWriter.
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "cost/cost_model.h"
#include "cost/scene_cost.h"
#include "cost/study_time.h"
#include "http_workers.h"
#include "job_queue.h"
#include "server_config.h"
#include "store/store_writer.h"
#include "study/scene_presets.h"

namespace shelter {

/// The estimate as the API shows it: the size of the costliest trial and the study's predicted
/// wall time on this server (study_time.h, the cost model fitted to the store's runs).
nlohmann::json estimate_json(const CostEstimate& e, const StudyTime& predicted);

/// What a submission did.
struct SubmitResult {
  std::int64_t id = 0;        ///< the study's row id
  bool created = false;       ///< a new study (false: the same spec was stored before)
  std::string status;         ///< its status after the submission
  CostEstimate estimate;      ///< the estimate of its costliest trial
  StudyTime predicted;        ///< its predicted wall time on this server's slots
};

/// A study's status as the API shows it: the stored status (queued, running, complete,
/// cancelled, failed, out of time); for a study stored before studies had a status, one
/// derived from its trial counts (complete, cancelled, interrupted).
std::string study_status(const StudyRecord& study, const TrialCounts& counts);

/// Studies, store and job queue of one server process.
class StudyService {
 public:
  /// Opens the store, starts the workers and queues every unfinished study again.
  explicit StudyService(const ServerConfig& config);
  /// Stops with no grace period.
  ~StudyService();

  /// Checks a study document and queues it; throws ApiError (400, 422, 429) or InputError.
  SubmitResult submit(const std::string& body);
  /// Checks a study document as submit does and returns its estimate; writes nothing.
  SubmitResult estimate(const std::string& body);
  /// Cancels a study; throws ApiError 404 (unknown) or 409 (already finished). Returns its
  /// status: "cancelled", or "cancelling" while its running trials end.
  std::string cancel(std::int64_t id);
  /// Queues a failed study again (its error cleared); throws ApiError 404, 409 (not failed)
  /// or 429 (queue full). Returns its status: "queued".
  std::string retry(std::int64_t id);
  /// Studies re-queued at start.
  int resumed() const { return resumed_; }
  /// Stops the workers: running trials may finish for `grace_s`, the rest is re-queued.
  void stop(double grace_s);

  /// The process's one writing connection (request threads read through it too).
  StoreWriter& store() { return writer_; }
  /// The job queue.
  const JobQueue& queue() const { return *queue_; }
  /// The pool of `shelter worker` processes; nullptr when trials run on this process's threads.
  HttpWorkers* http_workers() { return http_workers_.get(); }
  /// The preset scenes.
  const ScenePresets& presets() const { return presets_; }
  /// The settings.
  const ServerConfig& config() const { return config_; }
  /// The cost model as last fitted to the store's runs (at start and at each submission).
  CostModel cost_model() const {
    std::lock_guard lock(model_mutex_);
    return model_;
  }
  /// A study's predicted remaining seconds from the model (its unfinished trials, one after
  /// another): the ETA until one of its trials has run and its own rate is known.
  double predicted_remaining_s(StudyStore& store, std::int64_t id) const;

 private:
  void run_job(std::int64_t id, const JobControl& control);
  void job_done(std::int64_t id, JobEnd end);
  StudyPlan checked_plan(const std::string& body, CostEstimate& estimate,
                         StudyTime& predicted);
  CostEstimate check_cost(const StudyPlan& plan, const CostModel& model,
                          const StudyTime& predicted) const;
  StudyTime predict(const StudyPlan& plan, const CostModel& model);

  ServerConfig config_;
  StoreWriter writer_;
  ScenePresets presets_;
  std::mutex submit_mutex_;
  mutable std::mutex model_mutex_;
  CostModel model_;
  int resumed_ = 0;
  std::unique_ptr<HttpWorkers> http_workers_;  // before the queue: its jobs use it
  std::unique_ptr<JobQueue> queue_;
};

}  // namespace shelter
