#include "search/nlopt_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <set>
#include <thread>

#include "scene/scene_error.h"
#include "search/design_score.h"
#include "search/evaluation_rounds.h"
#include "search/nlopt_names.h"
#include "study/params_text.h"

namespace shelter {

using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

/// A variable's value at unit coordinate u in [0, 1].
double from_unit(const ContinuousVariable& v, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (v.log) return std::exp(std::log(v.min) + u * (std::log(v.max) - std::log(v.min)));
  return v.min + u * (v.max - v.min);
}

double to_unit(const ContinuousVariable& v, double x) {
  if (v.log) return (std::log(x) - std::log(v.min)) / (std::log(v.max) - std::log(v.min));
  return (x - v.min) / (v.max - v.min);
}

/// The discrete choices of combination `n` (last variable fastest).
json combination(const OptimizeSpec& spec, std::size_t n) {
  json c = json::object();
  for (auto it = spec.choices.rbegin(); it != spec.choices.rend(); ++it) {
    c[it->pointer] = it->choices[n % it->choices.size()];
    n /= it->choices.size();
  }
  return c;
}

/// The design at unit coordinates `x` with the discrete `choice`.
json design_at(const OptimizeSpec& spec, const json& choice, const std::vector<double>& x) {
  json params = choice;
  for (std::size_t i = 0; i < spec.variables.size(); ++i)
    params[spec.variables[i].pointer] = from_unit(spec.variables[i], x[i]);
  return params;
}

/// The unit coordinates NLopt starts from.
std::vector<double> unit_start(const OptimizeSpec& spec, const std::vector<double>& initial) {
  std::vector<double> u(spec.variables.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    u[i] = std::clamp(to_unit(spec.variables[i], initial[i]), 0.0, 1.0);
  return u;
}

/// Start `k` >= 1 of a combination in the unit box of `n` variables: point k of Roberts' R_n
/// sequence (M. Roberts, "The unreasonable effectiveness of quasirandom sequences", 2018):
/// frac(0.5 + k alpha) with alpha_i = phi^-(i+1), phi the positive root of x^(n+1) = x + 1. Its
/// points fill the box evenly for any number of starts, with no seed.
std::vector<double> quasi_random_start(unsigned n, int k) {
  double phi = 2;
  for (int i = 0; i < 60; ++i) phi = std::pow(1 + phi, 1.0 / (n + 1));
  std::vector<double> u(n);
  double a = 1;
  for (unsigned i = 0; i < n; ++i) {
    a /= phi;
    const double x = 0.5 + k * a;
    u[i] = x - std::floor(x);
  }
  return u;
}

/// Why the loop stops early.
enum class Stop { None, Cancelled, OutOfTime, Failed };

/// The state of one study's optimisation. Its runs (one per combination) go side by side in
/// EvaluationRounds; everything below that reads or changes the shared state runs in the
/// rounds' open and close steps, under their lock, in run order.
class StudySearch {
 public:
  StudySearch(const OptimizeSpec& spec, DesignEvaluator& ev, const OptimizeOptions& options)
      : spec_(spec), ev_(ev), options_(options) {
    const int per_run = spec.variables.empty() ? 1 : spec.max_evals;
    progress_.planned = static_cast<int>(spec.runs()) * per_run + spec.refine_best +
                        spec.verify_designs * spec.verify_levels();
  }

  /// Runs every combination side by side, then the refinement.
  void run_all(const std::vector<double>& initial) {
    const int combos = static_cast<int>(spec_.runs());  // combinations x starts
    report_.runs.resize(combos);
    EvaluationRounds rounds(combos, search_parallel(), ev_, hooks());
    std::vector<std::thread> threads;
    std::vector<std::exception_ptr> errors(combos);
    for (int run = 0; run < combos; ++run)
      threads.emplace_back([this, run, &rounds, &initial, &errors] {
        try {
          nlopt_run(rounds, run, initial);
        } catch (...) {  // not the evaluator's (the rounds carry that): ours, or NLopt's
          errors[run] = std::current_exception();
        }
        rounds.leave();
      });
    for (auto& t : threads) t.join();
    for (const auto& e : errors)
      if (e && !failure_) failure_ = e;
    for (int run = 0; run < combos; ++run) summarise(run);
    if (stop_ == Stop::None && !failure_) refine();
    if (stop_ == Stop::None && !failure_) verify();
  }

  /// Rethrows what an evaluator threw (a store error), after every run has ended.
  void rethrow_failure() const {
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  int parallel() const { return std::max(1, options_.parallel); }

  /// Evaluations of the search at once. Without continuous variables every combination is in
  /// the one round, pruned against the best finished before it starts (prune_live): that is
  /// the same for any --jobs only when they go one at a time, so a pruned study of that kind
  /// does (its refinement still goes side by side).
  int search_parallel() const {
    return spec_.variables.empty() && spec_.prune_factor ? 1 : parallel();
  }

  EvaluationRounds::Hooks hooks() {
    return {[this](const std::vector<RoundAsk*>& asks) { open_round(asks); },
            [this](const std::vector<RoundAsk*>& asks) { close_round(asks); },
            [this](RoundAsk& a) { prune_live(a); }, [this](RoundAsk& a) { track_live(a); }};
  }

  /// Without continuous variables each combination is pruned against the best finished before
  /// it starts: with the search one at a time (search_parallel), every one before it, as the
  /// combinations are started in order.
  void prune_live(RoundAsk& a) {
    EvaluationRequest& req = a.request;
    if (spec_.variables.empty() && spec_.prune_factor && req.phase == "search" && live_best_ &&
        *live_best_ > 0)
      req.prune_above = *spec_.prune_factor * *live_best_;
  }

  void track_live(const RoundAsk& a) {
    if (a.request.phase != "search" || a.result.status != TrialState::Complete) return;
    std::map<std::string, double> metrics = a.result.metrics;
    for (const auto& [k, v] : a.request.design_metrics) metrics.emplace(k, v);
    const auto objective = objective_value(spec_.objective, metrics);
    if (!objective) return;
    for (const auto& c : spec_.constraints) {
      const auto g = constraint_value(c, metrics);
      if (!g || *g > 0) return;
    }
    if (!live_best_ || *objective < *live_best_) live_best_ = *objective;
  }

  /// Numbers the round's requests and completes them: design metrics and constraints, and the
  /// pruning threshold from the best feasible value of the rounds before.
  void open_round(const std::vector<RoundAsk*>& asks) {
    check_stop_flags();
    for (RoundAsk* a : asks) {
      if (stop_ != Stop::None) {
        a->stop = true;
        continue;
      }
      EvaluationRequest& req = a->request;
      req.trial = next_trial_++;
      try {
        req.design_metrics = ev_.design_metrics(req.params);
        req.skip_reason = violated_design_constraint(spec_.constraints, req.design_metrics);
      } catch (const InputError&) {
        // Not a valid scene: the evaluator stores it as failed and says why.
      }
      if (spec_.prune_factor && req.phase == "search" && best_search() && *best_search() > 0)
        req.prune_above = *spec_.prune_factor * *best_search();
    }
  }

  /// Scores and records the round's evaluations in run order; a cancelled evaluation (by the
  /// cancel flag, else by the max_wall_s deadline) or an evaluator's error stops every run.
  void close_round(const std::vector<RoundAsk*>& asks) {
    for (RoundAsk* a : asks) {
      if (a->error) {
        if (!failure_) failure_ = a->error;
        stop_ = Stop::Failed;
      } else if (a->result.status == TrialState::Cancelled) {
        if (stop_ == Stop::None)
          stop_ = options_.cancel && options_.cancel->load() ? Stop::Cancelled : Stop::OutOfTime;
      } else {
        a->result = record(a->request, a->result);
      }
    }
    for (RoundAsk* a : asks)
      a->stop = stop_ != Stop::None || a->error || a->result.status == TrialState::Cancelled;
  }

  /// Scores an evaluation, stores the judgement and appends it to the report.
  Evaluation record(const EvaluationRequest& req, Evaluation e) {
    for (const auto& [k, v] : req.design_metrics) e.metrics.emplace(k, v);
    e.phase = req.phase;
    e.level = req.level;
    score(e);
    ev_.judged(e);
    report_.evaluations.push_back(e);
    const int index = static_cast<int>(report_.evaluations.size()) - 1;
    if (e.feasible && e.phase == "search" &&
        (report_.best_search < 0 ||
         e.objective < report_.evaluations[report_.best_search].objective))
      report_.best_search = index;
    progress_.evaluations = index + 1;
    progress_.best_feasible = best_search();
    progress_.elapsed_s = elapsed();
    if (options_.on_evaluation) options_.on_evaluation(e, progress_);
    return e;
  }

  /// Asks the rounds for one evaluation of run `run`; throws nlopt::forced_stop when the study
  /// must end.
  Evaluation evaluate(EvaluationRounds& rounds, const json& params, const std::string& phase,
                      int run, int order, int level = 0) {
    RoundAsk a;
    a.order = order;
    a.request.params = params;
    a.request.phase = phase;
    a.request.level = level;
    a.request.run = run;
    rounds.ask(a);
    if (a.stop && a.error) std::rethrow_exception(a.error);  // carried out of NLopt, rethrown
    if (a.stop) throw nlopt::forced_stop();
    return a.result;
  }

  /// Sets stop_ when cancelled or past max_wall_s (with the rounds' lock held).
  void check_stop_flags() {
    if (stop_ != Stop::None) return;
    if (options_.cancel && options_.cancel->load()) stop_ = Stop::Cancelled;
    if (spec_.max_wall_s && elapsed() >= *spec_.max_wall_s) stop_ = Stop::OutOfTime;
  }

  /// NLopt run `run`: start `run % starts` of combination `run / starts`.
  void nlopt_run(EvaluationRounds& rounds, int run, const std::vector<double>& initial) {
    RunSummary& summary = report_.runs[run];
    summary.choice = combination(spec_, static_cast<std::size_t>(run / spec_.starts));
    summary.start = run % spec_.starts;
    if (spec_.variables.empty()) {
      try {
        evaluate(rounds, summary.choice, "search", run, run);
        summary.result = "evaluated (no continuous variables)";
      } catch (const nlopt::forced_stop&) {
        summary.result = stop_words();
      }
    } else {
      summary.result = optimise(rounds, run, summary.choice, initial, summary.start);
    }
  }

  /// The run's evaluation count and best feasible evaluation, from the report.
  void summarise(int run) {
    RunSummary& summary = report_.runs[run];
    for (std::size_t i = 0; i < report_.evaluations.size(); ++i) {
      const Evaluation& e = report_.evaluations[i];
      if (e.run != run || e.phase != "search") continue;
      ++summary.evaluations;
      if (e.feasible &&
          (summary.best < 0 || e.objective < report_.evaluations[summary.best].objective))
        summary.best = static_cast<int>(i);
    }
  }

  /// Runs `designs` at every one of `levels` spacings of `phase`, side by side; returns, per
  /// design, the indices of its evaluations in spacing order (shorter when the study stopped).
  std::vector<std::vector<int>> run_side_by_side(const std::vector<std::pair<json, int>>& designs,
                                                 const std::string& phase, int levels) {
    const int n = static_cast<int>(designs.size()) * levels;
    EvaluationRounds rounds(n, parallel(), ev_, hooks());
    std::vector<std::thread> threads;
    std::vector<std::exception_ptr> errors(n);
    for (int k = 0; k < n; ++k)
      threads.emplace_back([this, k, levels, &rounds, &designs, &errors, &phase] {
        try {
          const auto& [params, run] = designs[k / levels];
          evaluate(rounds, params, phase, run, k, k % levels);
        } catch (const nlopt::forced_stop&) {
        } catch (...) {
          errors[k] = std::current_exception();
        }
        rounds.leave();
      });
    for (auto& t : threads) t.join();
    for (const auto& e : errors)
      if (e && !failure_) failure_ = e;
    std::vector<std::vector<int>> out(designs.size());
    for (int i = 0; i < static_cast<int>(report_.evaluations.size()); ++i) {
      const Evaluation& e = report_.evaluations[i];
      if (e.phase != phase) continue;
      for (std::size_t d = 0; d < designs.size(); ++d)
        if (e.params == designs[d].first) out[d].push_back(i);
    }
    for (auto& indices : out)
      std::stable_sort(indices.begin(), indices.end(), [&](int a, int b) {
        return report_.evaluations[a].level < report_.evaluations[b].level;
      });
    return out;
  }

  /// The indices of the report's evaluations of `phase`.
  std::vector<int> of_phase(const std::string& phase) const {
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(report_.evaluations.size()); ++i)
      if (report_.evaluations[i].phase == phase) out.push_back(i);
    return out;
  }

  /// Appends to `designs` the feasible designs of `pool`, lowest objective first, that `seen`
  /// does not hold yet, until there are `count` (copied: the report grows meanwhile).
  void take_best(const std::vector<int>& pool, int count, std::set<std::string>& seen,
                 std::vector<std::pair<json, int>>& designs) const {
    std::vector<int> order;
    for (int i : pool)
      if (report_.evaluations[i].feasible) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return report_.evaluations[a].objective < report_.evaluations[b].objective;
    });
    for (int i : order)
      if (static_cast<int>(designs.size()) < count &&
          seen.insert(report_.evaluations[i].params.dump()).second)
        designs.emplace_back(report_.evaluations[i].params, report_.evaluations[i].run);
  }

  /// Runs the answer and its runners-up (the best distinct feasible designs: refined ones
  /// first, then search ones) at every verify spacing and once more for the scatter, and
  /// judges the answer's margin.
  void verify() {
    if (spec_.verify_designs <= 0 || spec_.verify.empty()) return;
    std::vector<std::pair<json, int>> designs;
    std::set<std::string> seen;
    take_best(report_.refined, spec_.verify_designs, seen, designs);
    take_best(of_phase("search"), spec_.verify_designs, seen, designs);
    if (designs.empty()) return;
    report_.verified = run_side_by_side(designs, "verify", spec_.verify_levels());
    if (stop_ == Stop::None && !failure_)
      report_.verification = verify_answer(spec_, report_.evaluations, report_.verified);
  }

  /// Re-runs the best distinct feasible search designs at the refine fidelity, side by side.
  void refine() {
    std::vector<std::pair<json, int>> designs;
    std::set<std::string> seen;
    take_best(of_phase("search"), spec_.refine_best, seen, designs);
    if (designs.empty()) return;
    run_side_by_side(designs, "refine", 1);
    report_.refined = of_phase("refine");
  }

 public:
  OptimizeReport finish() {
    for (int i : report_.refined)
      if (report_.evaluations[i].feasible &&
          (report_.answer < 0 ||
           report_.evaluations[i].objective < report_.evaluations[report_.answer].objective))
        report_.answer = i;
    if (report_.answer < 0) report_.answer = report_.best_search;
    report_.status = stop_ == Stop::Cancelled   ? StudyState::Cancelled
                     : stop_ == Stop::OutOfTime ? StudyState::OutOfTime
                                                : StudyState::Complete;
    for (std::size_t r = 0; r < report_.runs.size(); ++r) {
      const RunSummary& s = report_.runs[r];
      if (!report_.status_text.empty()) report_.status_text += "; ";
      report_.status_text += "run " + std::to_string(r + 1);
      std::string what = params_text(s.choice);
      if (spec_.starts > 1)
        what += (what.empty() ? "start " : ", start ") + std::to_string(s.start);
      if (!what.empty()) report_.status_text += " (" + what + ")";
      report_.status_text +=
          ": " + s.result + " after " + std::to_string(s.evaluations) + " evaluations";
    }
    if (spec_.refine_best > 0)
      report_.status_text += "; refined " + std::to_string(report_.refined.size()) + " of " +
                             std::to_string(spec_.refine_best);
    if (report_.verification)
      report_.status_text +=
          "; verified " + std::to_string(report_.verified.size()) + " design(s) at " +
          std::to_string(spec_.verify.size()) +
          (spec_.verify_scatter ? " spacings and for scatter: " : " spacings: ") +
          report_.verification->verdict;
    if (report_.best_search < 0) report_.status_text += "; no feasible design found";
    report_.wall_s = elapsed();
    return report_;
  }

 private:
  std::optional<double> best_search() const {
    if (report_.best_search < 0) return std::nullopt;
    return report_.evaluations[report_.best_search].objective;
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  std::string stop_words() const {
    if (stop_ == Stop::Failed) return "stopped: an evaluation failed (NLopt forced stop)";
    return stop_ == Stop::Cancelled ? "stopped: cancelled (NLopt forced stop)"
                                    : "stopped: max_wall_s reached (NLopt forced stop)";
  }

  /// The value NLopt gets for a design without a valid result: the study's `penalty`, else
  /// twice the largest magnitude seen so far (10 before any).
  double penalty() const {
    if (spec_.penalty) return *spec_.penalty;
    return max_seen_ > 0 ? 2.0 * max_seen_ : 10.0;
  }

  /// Distance in the unit box from a design to the best valid one so far (the box centre
  /// before any): added to penalised values so that they slope back towards valid designs
  /// instead of giving a local method a flat plateau.
  double distance_to_valid(const json& params) const {
    const json* ref = nullptr;
    if (report_.best_search >= 0) ref = &report_.evaluations[report_.best_search].params;
    for (const auto& e : report_.evaluations)
      if (!ref && e.status == TrialState::Complete && std::isfinite(e.objective)) ref = &e.params;
    double sq = 0;
    for (const auto& v : spec_.variables) {
      const double u = to_unit(v, params.value(v.pointer, 0.0));
      const double r = ref ? to_unit(v, ref->value(v.pointer, 0.0)) : 0.5;
      sq += (u - r) * (u - r);
    }
    return std::sqrt(sq);
  }

  void score(Evaluation& e) {
    const auto objective = objective_value(spec_.objective, e.metrics);
    const double away = distance_to_valid(e.params);
    e.constraints.clear();
    bool all_there = true, met = true;
    for (const auto& c : spec_.constraints) {
      const auto g = constraint_value(c, e.metrics);
      all_there = all_there && g.has_value();
      met = met && g && *g <= 0;
      // Unknown: a pruned run or one skipped by a design constraint is neutral (0); a run
      // that went wrong counts as violated (1).
      e.constraints.push_back(g ? *g : (e.status == TrialState::Pruned ? 0.0 : 1.0 + away));
    }
    if (e.status == TrialState::Complete && objective) {
      e.objective = *objective;
      e.feasible = all_there && met;
      max_seen_ = std::max(max_seen_, std::abs(*objective));
      if (!all_there && e.reason.empty()) e.reason = "a constrained metric is missing";
    } else if (e.status == TrialState::Pruned && std::isfinite(e.pruned_bound)) {
      e.objective = e.pruned_bound;  // a lower bound, already above the prune threshold
    } else {
      e.objective = penalty() * (1.0 + away);
      if (e.status == TrialState::Complete && e.reason.empty())
        e.reason = "an objective metric is missing or not finite";
    }
  }

  std::string optimise(EvaluationRounds& rounds, int run, const json& choice,
                       const std::vector<double>& initial, int start) {
    const unsigned n = static_cast<unsigned>(spec_.variables.size());
    nlopt::srand(spec_.seed + static_cast<unsigned>(start));
    nlopt::opt opt = make_nlopt(spec_.algorithm, n, !spec_.constraints.empty(), spec_.xtol_rel);
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_maxeval(spec_.max_evals);
    opt.set_xtol_rel(spec_.xtol_rel);
    if (spec_.algorithm.rfind("GN_", 0) != 0)
      opt.set_xtol_abs(std::vector<double>(n, spec_.xtol_rel));
    std::vector<double> u = start == 0 ? unit_start(spec_, initial) : quasi_random_start(n, start);
    std::exception_ptr failure;  // an error of ours, carried through NLopt's C callback
    struct Memo {  // the point last evaluated: NLopt asks for its constraints separately
      std::function<void(const std::vector<double>&)> evaluate;
      std::vector<double> u, constraints;
      double objective = 0;
      bool valid = false;
    } memo;
    memo.evaluate = [&](const std::vector<double>& x) {
      if (memo.valid && x == memo.u) return;
      try {
        const Evaluation e = evaluate(rounds, design_at(spec_, choice, x), "search", run, run);
        memo.objective = e.objective;
        memo.constraints = e.constraints;
      } catch (const nlopt::forced_stop&) {
        throw;
      } catch (...) {
        failure = std::current_exception();
        throw nlopt::forced_stop();
      }
      memo.u = x;
      memo.valid = true;
    };
    Memo* cb = &memo;
    opt.set_min_objective(
        [](const std::vector<double>& x, std::vector<double>&, void* data) {
          Memo& m = *static_cast<Memo*>(data);
          m.evaluate(x);
          return m.objective;
        },
        cb);
    if (!spec_.constraints.empty()) {
      const std::vector<double> tol(spec_.constraints.size(), 0.0);
      opt.add_inequality_mconstraint(
          [](unsigned m, double* result, unsigned dim, const double* x, double*, void* data) {
            Memo& memo = *static_cast<Memo*>(data);
            memo.evaluate(std::vector<double>(x, x + dim));
            std::copy(memo.constraints.begin(), memo.constraints.begin() + m, result);
          },
          cb, tol);
    }
    double f = 0;
    std::string words;
    try {
      words = nlopt_result_words(opt.optimize(u, f));
    } catch (const nlopt::forced_stop&) {
      if (failure) std::rethrow_exception(failure);
      words = stop_ != Stop::None ? stop_words() : nlopt_result_words(nlopt::FORCED_STOP);
    } catch (const nlopt::roundoff_limited&) {
      words = nlopt_result_words(nlopt::ROUNDOFF_LIMITED);
    } catch (const std::invalid_argument& e) {
      words = nlopt_result_words(nlopt::INVALID_ARGS) + " (" + e.what() + ")";
    } catch (const std::bad_alloc&) {
      words = nlopt_result_words(nlopt::OUT_OF_MEMORY);
    } catch (const std::runtime_error& e) {
      if (failure) std::rethrow_exception(failure);
      words = nlopt_result_words(nlopt::FAILURE) + " (" + e.what() + ")";
    }
    if (failure) std::rethrow_exception(failure);
    return words;
  }

  const OptimizeSpec& spec_;
  DesignEvaluator& ev_;
  const OptimizeOptions& options_;
  OptimizeReport report_;
  OptimizeProgress progress_;
  Stop stop_ = Stop::None;
  double max_seen_ = 0;
  Clock::time_point start_ = Clock::now();
  int next_trial_ = 0;               // the next trial number (rounds' open step)
  std::optional<double> live_best_;  // best feasible search objective evaluated so far
  std::exception_ptr failure_;       // the first error thrown, rethrown once every run has ended
};

}  // namespace

std::vector<double> initial_point(
    const OptimizeSpec& spec,
    const std::function<std::optional<double>(const std::string&)>& start) {
  std::vector<double> x;
  for (const auto& v : spec.variables) {
    std::optional<double> s = v.initial;
    if (!s && start) s = start(v.pointer);
    x.push_back(s ? std::clamp(*s, v.min, v.max) : from_unit(v, 0.5));
  }
  return x;
}

json initial_design(const OptimizeSpec& spec, const std::vector<double>& initial, std::size_t n) {
  return design_at(spec, combination(spec, n), unit_start(spec, initial));
}

OptimizeReport run_optimization(const OptimizeSpec& spec, const std::vector<double>& initial,
                                DesignEvaluator& evaluator, const OptimizeOptions& options) {
  StudySearch search(spec, evaluator, options);
  search.run_all(initial);
  search.rethrow_failure();
  return search.finish();
}

}  // namespace shelter
