#include "http_workers.h"

#include <chrono>
#include <random>

#include "execution/trial_wire.h"
#include "store/lease_keeper.h"

namespace shelter {

namespace {

constexpr auto kPollTick = std::chrono::milliseconds(200);

std::string new_lease_key() {
  std::random_device rd;
  static const char* hex = "0123456789abcdef";
  std::string key;
  for (int i = 0; i < 8; ++i) {
    const unsigned v = rd();
    for (int b = 0; b < 8; ++b) key += hex[(v >> (4 * b)) & 15u];
  }
  return key;
}

bool same_key(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

}  // namespace

std::optional<WorkerAssignment> HttpWorkers::claim(const std::string& worker, double wait_s) {
  std::unique_lock lock(mutex_);
  const int id = next_waiting_++;
  auto poll = std::make_shared<WaitingWorker>();
  poll->worker = worker;
  waiting_[id] = poll;
  wake_.notify_all();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  // A reserved poll waits on past its deadline: its sweep is claiming a trial for it now.
  while (!poll->given && !stopping_ &&
         (poll->reserved || std::chrono::steady_clock::now() < deadline))
    wake_.wait_for(lock, kPollTick);
  waiting_.erase(id);
  wake_.notify_all();
  return poll->given;
}

HttpWorkers::HandedOutTrial* HttpWorkers::handed_out(std::int64_t trial_id, const std::string& lease) {
  const auto it = handed_out_.find(trial_id);
  if (it == handed_out_.end() || !same_key(it->second->lease, lease) || it->second->outcome ||
      it->second->released)
    return nullptr;
  return it->second.get();
}

WorkerReply HttpWorkers::heartbeat(std::int64_t trial_id, const std::string& lease) {
  std::lock_guard lock(mutex_);
  HandedOutTrial* out = handed_out(trial_id, lease);
  if (!out) return WorkerReply::NotHeld;
  out->last_seen = lease_clock_now();
  return WorkerReply::Accepted;
}

WorkerReply HttpWorkers::finish(std::int64_t trial_id, const std::string& lease,
                                TrialOutcome outcome) {
  std::lock_guard lock(mutex_);
  HandedOutTrial* out = handed_out(trial_id, lease);
  if (!out) return WorkerReply::NotHeld;
  out->outcome = std::move(outcome);
  wake_.notify_all();
  return WorkerReply::Accepted;
}

WorkerReply HttpWorkers::release(std::int64_t trial_id, const std::string& lease) {
  std::lock_guard lock(mutex_);
  HandedOutTrial* out = handed_out(trial_id, lease);
  if (!out) return WorkerReply::NotHeld;
  out->released = true;
  wake_.notify_all();
  return WorkerReply::Accepted;
}

std::pair<int, int> HttpWorkers::load() const {
  std::lock_guard lock(mutex_);
  return {static_cast<int>(waiting_.size()), static_cast<int>(handed_out_.size())};
}

void HttpWorkers::stop() {
  std::lock_guard lock(mutex_);
  stopping_ = true;
  wake_.notify_all();
}

int HttpWorkers::reserve(const std::function<bool()>& give_up) {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (stopping_ || give_up()) return -1;
    for (auto& [id, poll] : waiting_)
      if (!poll->reserved && !poll->given) {
        poll->reserved = true;
        return id;
      }
    wake_.wait_for(lock, kPollTick);
  }
}

void HttpWorkers::unreserve(int runner) {
  std::lock_guard lock(mutex_);
  if (const auto it = waiting_.find(runner); it != waiting_.end()) it->second->reserved = false;
  wake_.notify_all();
}

RemoteEnd HttpWorkers::run(int runner, const ClaimedTrial& trial, const std::atomic<bool>* cancel,
                           TrialOutcome& outcome, std::string& why) {
  std::unique_lock lock(mutex_);
  const auto poll = waiting_.find(runner);
  if (poll == waiting_.end()) {  // only a stop ends a reserved poll
    why = "the server is stopping";
    return RemoteEnd::Lost;
  }
  auto out = std::make_shared<HandedOutTrial>();
  out->worker = poll->second->worker;
  out->lease = new_lease_key();
  out->last_seen = lease_clock_now();
  handed_out_[trial.id] = out;
  poll->second->given = WorkerAssignment{trial_to_wire(trial), out->lease, terms_};
  wake_.notify_all();
  RemoteEnd end = RemoteEnd::Done;
  for (;;) {
    if (out->outcome) {
      outcome = std::move(*out->outcome);
      break;
    }
    if (cancel && cancel->load()) {
      end = RemoteEnd::Cancelled;
      break;
    }
    if (out->released) {
      why = "worker " + out->worker + " handed it back (stopping)";
      end = RemoteEnd::Lost;
      break;
    }
    const double silent = lease_clock_now() - out->last_seen;
    if (silent > terms_.lease_s) {
      why = "worker " + out->worker + " silent for " + std::to_string(silent) + " s";
      end = RemoteEnd::Lost;
      break;
    }
    wake_.wait_for(lock, kPollTick);
  }
  handed_out_.erase(trial.id);  // its heartbeats and a late result now get 409
  return end;
}

}  // namespace shelter
