#pragma once
/// The optimisation loop: one NLopt run per combination of discrete choices over the
/// continuous variables (scaled to [0, 1]), the runs side by side in rounds, design
/// constraints checked before a simulation, penalised values for designs that did not give a
/// result, pruning against the best feasible value of the rounds before, then the best designs
/// re-run at the refine fidelity, side by side, then the answer and its runners-up at the
/// verify spacings, with the objective's grid uncertainty.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "search/answer_verification.h"
#include "search/design_evaluator.h"
#include "study/optimize_spec.h"

namespace shelter {

/// Progress after an evaluation.
struct OptimizeProgress {
  int evaluations = 0;                  ///< evaluations so far
  int planned = 0;  ///< evaluations at most (max_evals per run + refine + verify)
  std::optional<double> best_feasible;  ///< best feasible objective of the search so far
  double elapsed_s = 0;                 ///< wall time so far (s)
};

/// How the loop is driven.
struct OptimizeOptions {
  const std::atomic<bool>* cancel = nullptr;  ///< set to stop (forced stop), trials cancelled
  /// Evaluations run at once. The runs go in rounds (evaluation_rounds.h), so the trials, their
  /// numbers and the answer are the same for any value.
  int parallel = 1;
  /// Called after each evaluation, in order, from the thread that closes its round.
  std::function<void(const Evaluation&, const OptimizeProgress&)> on_evaluation;
};

/// One NLopt run (one start of one combination of the discrete choices).
struct RunSummary {
  nlohmann::json choice;  ///< {pointer: value} of the discrete variables
  int start = 0;          ///< which start of its combination (0: the study's initial point)
  std::string result;     ///< how it ended, in words (NLopt's code or ours)
  int evaluations = 0;    ///< evaluations it made
  int best = -1;          ///< index of its best feasible evaluation, -1 when none
};

/// Everything the loop did.
struct OptimizeReport {
  std::vector<Evaluation> evaluations;  ///< every evaluation, in order
  std::vector<RunSummary> runs;         ///< one per combination started
  int best_search = -1;                 ///< index of the best feasible search evaluation
  std::vector<int> refined;             ///< indices of the refine evaluations
  int answer = -1;                      ///< the study's answer: best refined, else best search
  /// The verified designs (the answer first): per design, its evaluations' indices per verify
  /// spacing, coarsest first.
  std::vector<std::vector<int>> verified;
  std::optional<AnswerVerification> verification;  ///< when the study verifies and got there
  StudyState status = StudyState::Complete;  ///< complete, cancelled, out of time or failed
  std::string status_text;              ///< the runs' results in words
  double wall_s = 0;                    ///< wall time (s)
};

/// The starting values of the continuous variables: each variable's `initial`, else the value
/// `start` gives for its pointer (the study's initial scene), else the centre of its range.
std::vector<double> initial_point(
    const OptimizeSpec& spec,
    const std::function<std::optional<double>(const std::string&)>& start = nullptr);

/// The design the loop asks for first in combination `n` when NLopt starts at `initial`: the
/// choices of `n` with each continuous value taken through the unit box as NLopt sees it.
nlohmann::json initial_design(const OptimizeSpec& spec, const std::vector<double>& initial,
                              std::size_t n);

/// Runs the study against `evaluator`; throws only what the evaluator throws (store errors).
OptimizeReport run_optimization(const OptimizeSpec& spec, const std::vector<double>& initial,
                                DesignEvaluator& evaluator, const OptimizeOptions& options = {});

}  // namespace shelter
