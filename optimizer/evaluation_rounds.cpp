#include "evaluation_rounds.h"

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
  hooks_.open(asks);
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
  if (hooks_.start) hooks_.start(a);
  changed_.notify_all();
  lock.unlock();
  try {
    a.result = evaluator_.evaluate(a.request);
  } catch (...) {
    a.error = std::current_exception();
  }
  lock.lock();
  --in_flight_;
  a.evaluated = true;
  if (hooks_.evaluated && !a.error) hooks_.evaluated(a);
  if (++evaluated_ == static_cast<int>(round_.size())) {
    hooks_.close(round_);
    for (RoundAsk* r : round_) r->closed = true;
    // Counted as computing at once, so that no round opens before all of them have asked again.
    computing_ += static_cast<int>(round_.size());
    round_.clear();
  }
  changed_.notify_all();
  changed_.wait(lock, [&] { return a.closed; });
}

void EvaluationRounds::leave() {
  std::lock_guard lock(mutex_);
  --computing_;
  open_if_ready();
  changed_.notify_all();
}

}  // namespace shelter
