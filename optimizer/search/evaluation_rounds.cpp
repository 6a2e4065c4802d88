#include "search/evaluation_rounds.h"

#include <algorithm>

namespace shelter {

EvaluationRounds::EvaluationRounds(int participants, int parallel, DesignEvaluator& evaluator,
                                   Hooks hooks)
    : computing_(participants),
      parallel_(std::max(1, parallel)),
      evaluator_(evaluator),
      hooks_(std::move(hooks)) {}

void EvaluationRounds::open_if_ready() {
  if (computing_ > 0 || waiting_.empty() || !round_.empty()) return;
  std::stable_sort(waiting_.begin(), waiting_.end(),
                   [](const RoundAsk* a, const RoundAsk* b) { return a->order < b->order; });
  std::vector<RoundAsk*> asks;
  asks.swap(waiting_);
  try {
    hooks_.open(asks);
  } catch (...) {  // the round cannot be prepared: every run of it ends with the error
    stop_all(asks, std::current_exception());
  }
  evaluated_ = started_ = 0;
  for (RoundAsk* a : asks) {
    if (a->stop) {  // the owner stopped the study: this run ends without an evaluation
      a->closed = true;
      ++computing_;
    } else {
      a->assigned = true;
      a->position = static_cast<int>(round_.size());
      round_.push_back(a);
    }
  }
  changed_.notify_all();
}

void EvaluationRounds::ask(RoundAsk& a) {
  std::unique_lock lock(mutex_);
  waiting_.push_back(&a);
  --computing_;
  open_if_ready();
  changed_.wait(lock, [&] { return a.assigned || a.closed; });
  if (a.closed) return;
  changed_.wait(lock, [&] { return started_ == a.position && in_flight_ < parallel_; });
  ++in_flight_;
  ++started_;
  try {
    if (hooks_.start) hooks_.start(a);
  } catch (...) {
    a.error = std::current_exception();
  }
  changed_.notify_all();
  lock.unlock();
  try {
    if (!a.error) a.result = evaluator_.evaluate(a.request);
  } catch (...) {
    a.error = std::current_exception();
  }
  lock.lock();
  --in_flight_;
  a.evaluated = true;
  try {
    if (hooks_.evaluated && !a.error) hooks_.evaluated(a);
  } catch (...) {
    a.error = std::current_exception();
  }
  if (++evaluated_ == static_cast<int>(round_.size())) {
    try {
      hooks_.close(round_);
    } catch (...) {  // recording failed (a store error): every run of the round ends with it
      stop_all(round_, std::current_exception());
    }
    for (RoundAsk* r : round_) r->closed = true;
    // Counted as computing at once, so that no round opens before all of them have asked again.
    computing_ += static_cast<int>(round_.size());
    round_.clear();
  }
  changed_.notify_all();
  changed_.wait(lock, [&] { return a.closed; });
}

void EvaluationRounds::stop_all(const std::vector<RoundAsk*>& asks, std::exception_ptr error) {
  for (RoundAsk* a : asks) {
    if (!a->error) a->error = error;
    a->stop = true;
  }
}

void EvaluationRounds::leave() {
  std::lock_guard lock(mutex_);
  --computing_;
  open_if_ready();
  changed_.notify_all();
}

}  // namespace shelter
