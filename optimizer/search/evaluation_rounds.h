#pragma once
/// Several NLopt runs of one optimisation side by side, evaluated in rounds: a round
/// opens once every run still going has asked for its next design (or ended); the owner then
/// numbers and prepares the round's requests in a fixed order, the evaluations run up to
/// `parallel` at once (local threads or remote runners), started in that order, and the owner
/// scores and records them in the same order before any run goes on. What a run sees therefore
/// depends on the rounds only, never on which evaluation finished first or on how many run at once:
/// the same study gives the same trials, numbers and answer on one core, on ranks or on workers.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

#include "search/design_evaluator.h"

namespace shelter {

/// One run's ask for an evaluation, as it travels through a round.
struct RoundAsk {
  int order = 0;              ///< position in its round (the run's index, or the refine rank)
  EvaluationRequest request;  ///< what to evaluate; completed by the owner's `open`
  Evaluation result;          ///< the evaluator's answer; scored by the owner's `close`
  std::exception_ptr error;   ///< what the evaluator threw, if anything
  bool stop = false;          ///< set by `close` (or when stopped): the run must end now
  int position = -1;          ///< its place in the round, once opened
  bool assigned = false;      ///< opened: request complete, may be evaluated
  bool evaluated = false;     ///< the evaluator returned or threw
  bool closed = false;        ///< scored and recorded (or stopped)
};

/// The rounds of a set of participant threads (one per NLopt run); thread-safe.
class EvaluationRounds {
 public:
  /// The owner's two steps, each called with the rounds' lock held and the round's asks sorted
  /// by `order`: `open` completes the requests (trial numbers, pruning threshold) or marks an
  /// ask `stop`; `close` scores and records the results and sets `stop` where a run must end.
  /// `start` and `evaluated` (optional) are called with the lock held for each ask, just
  /// before its evaluation starts and just after it returns.
  struct Hooks {
    std::function<void(const std::vector<RoundAsk*>&)> open;   ///< before the evaluations
    std::function<void(const std::vector<RoundAsk*>&)> close;  ///< after all of them
    std::function<void(RoundAsk&)> start;                      ///< one evaluation starts
    std::function<void(RoundAsk&)> evaluated;                  ///< one evaluation returned
  };

  /// Rounds for `participants` threads, evaluating with `evaluator` at most `parallel` at once.
  EvaluationRounds(int participants, int parallel, DesignEvaluator& evaluator, Hooks hooks);

  /// Called by a participant: parks `ask` in the next round and returns once it is closed. What
  /// the evaluator or a hook throws never leaves here: it is in `ask.error`, with `stop` set
  /// when a hook threw, and the other participants go on.
  void ask(RoundAsk& ask);
  /// Called by a participant that will ask no more (its NLopt run ended).
  void leave();

 private:
  void open_if_ready();  // with the lock held
  /// A hook threw: each ask of the round carries the error and stops.
  static void stop_all(const std::vector<RoundAsk*>& asks, std::exception_ptr error);

  std::mutex mutex_;
  std::condition_variable changed_;
  int computing_;  // participants neither parked in a round nor gone
  int parallel_;
  DesignEvaluator& evaluator_;
  Hooks hooks_;
  std::vector<RoundAsk*> waiting_;  // parked for the next round
  std::vector<RoundAsk*> round_;    // the round being evaluated
  int in_flight_ = 0;
  int started_ = 0;  // asks of the round started, in order
  int evaluated_ = 0;
};

}  // namespace shelter
