#include "job_queue.h"

#include <algorithm>
#include <chrono>

namespace shelter {

JobQueue::JobQueue(int workers, std::size_t max_waiting, int threads_per_trial, LeaseTerms lease,
                   RunFn run, DoneFn done)
    : max_waiting_(max_waiting),
      threads_per_trial_(threads_per_trial),
      lease_(lease),
      run_(std::move(run)),
      done_(std::move(done)) {
  for (int i = 0; i < std::max(1, workers); ++i) threads_.emplace_back([this] { run_jobs(); });
}

JobQueue::~JobQueue() {
  stop(0);
}

bool JobQueue::push(std::int64_t id, bool force) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return false;
    if (running_.count(id) || std::find(waiting_.begin(), waiting_.end(), id) != waiting_.end())
      return true;
    if (!force && waiting_.size() >= max_waiting_) return false;
    waiting_.push_back(id);
  }
  wake_.notify_one();
  return true;
}

JobPlace JobQueue::cancel(std::int64_t id) {
  std::lock_guard lock(mutex_);
  if (const auto it = std::find(waiting_.begin(), waiting_.end(), id); it != waiting_.end()) {
    waiting_.erase(it);
    return JobPlace::Waiting;
  }
  if (const auto it = running_.find(id); it != running_.end()) {
    it->second->by_request = true;
    it->second->cancel = true;
    return JobPlace::Running;
  }
  return JobPlace::None;
}

bool JobQueue::push_again(std::int64_t id) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return false;
    const auto running = running_.find(id);
    if (running != running_.end()) {
      running->second->again = true;
      return true;
    }
  }
  return push(id, true);
}

JobPlace JobQueue::place(std::int64_t id) const {
  std::lock_guard lock(mutex_);
  if (running_.count(id)) return JobPlace::Running;
  if (std::find(waiting_.begin(), waiting_.end(), id) != waiting_.end()) return JobPlace::Waiting;
  return JobPlace::None;
}

std::size_t JobQueue::waiting() const {
  std::lock_guard lock(mutex_);
  return waiting_.size();
}

int JobQueue::busy() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(running_.size());
}

bool JobQueue::full() const {
  std::lock_guard lock(mutex_);
  return stopping_ || waiting_.size() >= max_waiting_;
}

void JobQueue::run_jobs() {
  for (;;) {
    std::int64_t id = 0;
    std::shared_ptr<Running> job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !waiting_.empty(); });
      if (stopping_) return;
      id = waiting_.front();
      waiting_.pop_front();
      job = std::make_shared<Running>();
      running_[id] = job;
    }
    JobControl control;
    control.cancel = &job->cancel;
    control.drain = &job->drain;
    control.threads_per_trial = threads_per_trial_;
    control.lease = lease_;
    try {
      run_(id, control);
    } catch (...) {  // the run function reports its own errors; a worker never dies of one
    }
    JobEnd end = JobEnd::Finished;
    {
      std::lock_guard lock(mutex_);
      if (job->by_request)
        end = JobEnd::Cancelled;
      else if (job->drain || job->cancel)
        end = JobEnd::Stopped;
    }
    done_(id, end);
    std::lock_guard lock(mutex_);
    running_.erase(id);
    if (job->again && !stopping_ && !job->by_request) {
      waiting_.push_back(id);  // this worker takes it at the top of the loop
    }
  }
}

void JobQueue::stop(double grace_s) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
    for (auto& [id, job] : running_) job->drain = true;
  }
  wake_.notify_all();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (running_.empty()) break;
      if (std::chrono::steady_clock::now() >= deadline)
        for (auto& [id, job] : running_) job->cancel = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (auto& t : threads_) t.join();
  threads_.clear();
}

}  // namespace shelter
