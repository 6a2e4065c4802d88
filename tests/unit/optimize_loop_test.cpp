// The optimisation loop driven through the evaluator interface by an analytic test double
// that stands in for the solver: known optima under a constraint (COBYLA, DIRECT-L, BOBYQA in
// AUGLAG), design constraints checked before a "simulation", penalised failures, forced stop,
// determinism for a seed; and optimisation specs refused by JSON path.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "scene/scene_json.h"
#include "search/design_score.h"
#include "search/nlopt_search.h"
#include "study/optimize_resolution.h"
#include "study/optimize_spec.h"
#include "support/cli_store_support.h"
#include "support/test_support.h"

namespace {

using nlohmann::json;
using shelter::Evaluation;
using shelter::EvaluationRequest;
using shelter::StudyState;
using shelter::TrialState;

/// Test double standing in for the solver: f = (x - 0.7)^2 + (y - 0.6)^2, g = x + y, and a
/// design metric capacity_m3 = 2 - x known without "simulation". Designs with x > 1.8 come
/// back unstable. It counts what it was asked to simulate; the loop may ask from several threads.
class AnalyticSolverDouble : public shelter::DesignEvaluator {
 public:
  std::map<std::string, double> design_metrics(const json& p) override {
    return {{"capacity_m3", 2.0 - p.value("/x", 0.0)}};
  }
  Evaluation evaluate(const EvaluationRequest& r) override {
    std::lock_guard lock(mutex);
    Evaluation e;
    e.trial = r.trial;
    e.params = r.params;
    e.phase = r.phase;
    e.run = r.run;
    requests.push_back(r);
    if (!r.skip_reason.empty()) {
      e.status = TrialState::Pruned;
      e.reason = r.skip_reason;
      return e;
    }
    ++simulations;
    const double x = r.params.value("/x", 0.0), y = r.params.value("/y", 0.0);
    if (x > 1.8) {
      e.status = TrialState::Unstable;
      e.reason = "test double: unstable beyond x = 1.8";
      return e;
    }
    e.status = TrialState::Complete;
    e.simulated = true;
    e.metrics = {{"f", std::pow(x - 0.7, 2) + std::pow(y - 0.6, 2)}, {"g", x + y}};
    return e;
  }
  void judged(const Evaluation& e) override { judged_objectives.push_back(e.objective); }

  std::mutex mutex;
  std::vector<EvaluationRequest> requests;  ///< every request, in the order it came
  std::vector<double> judged_objectives;    ///< what the loop made of each
  int simulations = 0;                      ///< requests that were not skipped
};

json analytic_spec(const std::string& algorithm, int max_evals) {
  return {
      {"kind", "optimize"},
      {"name", "analytic"},
      {"base_scene", "unused"},
      {"variables", {{"/x", {{"min", -1.0}, {"max", 2.0}}}, {"/y", {{"min", -1.2}, {"max", 2.0}}}}},
      {"objective", "f"},
      {"constraints", {"g <= 1"}},
      {"algorithm", algorithm},
      {"max_evals", max_evals},
      {"xtol_rel", 1e-7}};
}

struct Solved {
  shelter::OptimizeReport report;
  double x = NAN, y = NAN;
};

Solved solve(const json& doc, AnalyticSolverDouble& solver,
             const shelter::OptimizeOptions& o = {}) {
  const auto spec = shelter::parse_optimize_spec(doc);
  Solved s;
  s.report = shelter::run_optimization(spec, shelter::initial_point(spec), solver, o);
  if (s.report.best_search >= 0) {
    const auto& best = s.report.evaluations[s.report.best_search];
    s.x = best.params["/x"].get<double>();
    s.y = best.params["/y"].get<double>();
  }
  return s;
}

// Known optimum: the projection of (0.7, 0.6) onto x + y = 1, i.e. (0.55, 0.45).
constexpr double kXStar = 0.55, kYStar = 0.45;

TEST(OptimizeLoop, CobylaReachesTheConstrainedOptimumOfTheTestDouble) {
  AnalyticSolverDouble solver;
  const Solved s = solve(analytic_spec("LN_COBYLA", 400), solver);
  ASSERT_GE(s.report.best_search, 0) << s.report.status_text;
  EXPECT_LT(std::hypot(s.x - kXStar, s.y - kYStar), 1e-3)
      << s.x << ", " << s.y << ": " << s.report.status_text;
  EXPECT_LE(s.x + s.y, 1.0);  // the best design is feasible
  EXPECT_EQ(s.report.status, StudyState::Complete);
  EXPECT_NE(s.report.runs[0].result.find("xtol_rel"), std::string::npos) << s.report.runs[0].result;
  std::printf("COBYLA: design error %.3g, %zu evaluations\n",
              std::hypot(s.x - kXStar, s.y - kYStar), s.report.evaluations.size());
}

// DIRECT-L is a global, locally biased box search: on the active constraint its boxes stop
// dividing (xtol_rel) before the design is within 1e-3, but the optimum value is reached.
TEST(OptimizeLoop, DirectLReachesTheConstrainedOptimumValueOfTheTestDouble) {
  AnalyticSolverDouble solver;
  json doc = analytic_spec("GN_ORIG_DIRECT_L", 4000);
  doc["xtol_rel"] = 1e-12;
  const Solved s = solve(doc, solver);
  ASSERT_GE(s.report.best_search, 0) << s.report.status_text;
  const double f_star = std::pow(kXStar - 0.7, 2) + std::pow(kYStar - 0.6, 2);
  const double f = s.report.evaluations[s.report.best_search].objective;
  EXPECT_LT(f - f_star, 1e-3);
  EXPECT_GE(f, f_star - 1e-12);  // no feasible design does better than the optimum
  EXPECT_LE(s.x + s.y, 1.0);
  std::printf(
      "DIRECT-L, active constraint: design error %.3g, objective error %.3g, %zu evaluations\n",
      std::hypot(s.x - kXStar, s.y - kYStar), f - f_star, s.report.evaluations.size());
}

TEST(OptimizeLoop, DirectLReachesAnInteriorOptimumUnderAConstraintWithin1e3) {
  AnalyticSolverDouble solver;
  json doc = analytic_spec("GN_ORIG_DIRECT_L", 4000);
  doc["xtol_rel"] = 1e-12;
  doc["constraints"] = {"g <= 1.5"};  // the optimum (0.7, 0.6) lies inside
  const Solved s = solve(doc, solver);
  ASSERT_GE(s.report.best_search, 0) << s.report.status_text;
  EXPECT_LT(std::hypot(s.x - 0.7, s.y - 0.6), 1e-3) << s.x << ", " << s.y;
  std::printf("DIRECT-L, inactive constraint: design error %.3g, %zu evaluations\n",
              std::hypot(s.x - 0.7, s.y - 0.6), s.report.evaluations.size());
}

TEST(OptimizeLoop, BobyqaRunsInsideAuglagWhenThereAreConstraints) {
  AnalyticSolverDouble solver;
  const Solved s = solve(analytic_spec("LN_BOBYQA", 2000), solver);
  ASSERT_GE(s.report.best_search, 0) << s.report.status_text;
  EXPECT_LT(std::hypot(s.x - kXStar, s.y - kYStar), 1e-3) << s.x << ", " << s.y;
  std::printf("BOBYQA in AUGLAG: design error %.3g, %zu evaluations\n",
              std::hypot(s.x - kXStar, s.y - kYStar), s.report.evaluations.size());
}

TEST(OptimizeLoop, DesignConstraintViolatedAtTheStartIsNeverSimulated) {
  json doc = analytic_spec("LN_COBYLA", 200);
  doc["variables"]["/x"]["initial"] = 1.5;  // capacity 0.5 < 0.9: infeasible at the start
  doc["constraints"].push_back("capacity_m3 >= 0.9");
  AnalyticSolverDouble solver;
  const Solved s = solve(doc, solver);
  ASSERT_FALSE(solver.requests.empty());
  EXPECT_FALSE(solver.requests[0].skip_reason.empty());
  EXPECT_NE(solver.requests[0].skip_reason.find("capacity_m3 >= 0.9"), std::string::npos);
  int skipped = 0;
  for (const auto& r : solver.requests) {
    const double capacity = 2.0 - r.params["/x"].get<double>();
    EXPECT_EQ(r.skip_reason.empty(), capacity >= 0.9) << "x = " << r.params["/x"];
    skipped += !r.skip_reason.empty();
  }
  EXPECT_EQ(solver.simulations + skipped, static_cast<int>(solver.requests.size()));
  // The design constraint is not active at the optimum, which is still found.
  EXPECT_LT(std::hypot(s.x - kXStar, s.y - kYStar), 1e-3)
      << s.x << ", " << s.y << ": " << s.report.status_text;
}

TEST(OptimizeLoop, UnstableDesignsGetThePenaltyAndTheStudyGoesOn) {
  json doc = analytic_spec("LN_COBYLA", 200);
  doc["variables"]["/x"]["initial"] = 1.9;  // unstable at the start
  doc["penalty"] = 50.0;
  AnalyticSolverDouble solver;
  const Solved s = solve(doc, solver);
  const auto& first = s.report.evaluations.at(0);
  EXPECT_EQ(first.status, TrialState::Unstable);
  EXPECT_FALSE(first.feasible);
  // 50 plus 50 x the unit-box distance to the centre: sloping back to valid designs.
  EXPECT_DOUBLE_EQ(first.objective,
                   50.0 * (1.0 + std::hypot((1.9 + 1.0) / 3.0 - 0.5, (0.4 + 1.2) / 3.2 - 0.5)));
  EXPECT_DOUBLE_EQ(solver.judged_objectives.at(0), first.objective);
  EXPECT_LT(std::hypot(s.x - kXStar, s.y - kYStar), 1e-3)
      << s.x << ", " << s.y << ": " << s.report.status_text;
}

TEST(OptimizeLoop, CancelIsAForcedStopReportedInWords) {
  std::atomic<bool> cancel{false};
  shelter::OptimizeOptions o;
  o.cancel = &cancel;
  o.on_evaluation = [&](const Evaluation&, const shelter::OptimizeProgress& p) {
    if (p.evaluations == 3) cancel = true;
  };
  AnalyticSolverDouble solver;
  const Solved s = solve(analytic_spec("LN_COBYLA", 200), solver, o);
  EXPECT_EQ(s.report.evaluations.size(), 3u);
  EXPECT_EQ(s.report.status, StudyState::Cancelled);
  EXPECT_NE(s.report.runs.at(0).result.find("forced stop"), std::string::npos)
      << s.report.runs[0].result;
}

TEST(OptimizeLoop, DiscreteChoicesGiveOneRunEach) {
  json doc = analytic_spec("LN_COBYLA", 30);
  doc["variables"]["/k"] = {{"choices", {4, 6}}};
  AnalyticSolverDouble solver;
  const Solved s = solve(doc, solver);
  ASSERT_EQ(s.report.runs.size(), 2u);
  EXPECT_EQ(s.report.runs[0].choice["/k"], 4);
  EXPECT_EQ(s.report.runs[1].choice["/k"], 6);
  for (const auto& e : s.report.evaluations) EXPECT_EQ(e.params["/k"], e.run == 0 ? 4 : 6);
}

std::vector<std::string> sequence(unsigned seed) {
  json doc = analytic_spec("GN_ISRES", 40);
  doc["seed"] = seed;
  AnalyticSolverDouble solver;
  solve(doc, solver);
  std::vector<std::string> out;
  for (const auto& r : solver.requests) out.push_back(r.params.dump());
  return out;
}

TEST(OptimizeLoop, SameSeedGivesTheSameSequenceAndAnotherSeedAnother) {
  const auto a = sequence(7), b = sequence(7), c = sequence(8);
  ASSERT_EQ(a.size(), 40u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

std::vector<shelter::InputProblem> problems_of(const json& doc) {
  try {
    shelter::parse_optimize_spec(doc);
  } catch (const shelter::InputError& e) {
    return e.problems();
  }
  return {};
}

bool has(const std::vector<shelter::InputProblem>& ps, const std::string& path) {
  for (const auto& p : ps)
    if (p.path == path) return true;
  return false;
}

TEST(OptimizeSpec, BadFieldsAreNamedByJsonPath) {
  EXPECT_TRUE(problems_of(analytic_spec("LN_COBYLA", 10)).empty());
  json doc = analytic_spec("LN_NEWUOA", 0);
  doc["variables"]["/x"] = {{"min", 1.0}, {"max", 0.0}};
  doc["variables"]["/y"]["initial"] = 5.0;
  doc["constraints"] = {"g < 1", "h >= 2"};
  doc["refine"] = {{"dp", -1}};
  doc["pruning"] = {{"factor", 1.2}};  // f is not a max-type metric
  const auto ps = problems_of(doc);
  EXPECT_TRUE(has(ps, "/algorithm"));
  EXPECT_TRUE(has(ps, "/max_evals"));
  EXPECT_TRUE(has(ps, "/variables/~1x/max"));
  EXPECT_TRUE(has(ps, "/variables/~1y/initial"));
  EXPECT_TRUE(has(ps, "/constraints/0"));
  EXPECT_FALSE(has(ps, "/constraints/1"));
  EXPECT_TRUE(has(ps, "/refine/dp"));
  EXPECT_TRUE(has(ps, "/refine/best"));
  EXPECT_TRUE(has(ps, "/pruning"));
}

// A study may optimise or constrain a design code's ratio and a figure at full scale, named as
// the summary names them; a name that is not one of them is refused.
TEST(OptimizeSpec, CodeRatiosAndFullScaleFiguresAreKnownMetrics) {
  for (const char* name :
       {"fx_max_to_code_japan_a3", "code_asce7_drag_N", "full_fx_max_kN", "full_tension_max_kN",
        "full_support_max_100ms_kN", "full_h2_m", "full_impact_start_s", "scale_lambda"})
    EXPECT_TRUE(shelter::is_known_metric(name)) << name;
  for (const char* name : {"full_fx_max_star", "full_roll_max_deg", "full_fx_max_N"})
    EXPECT_FALSE(shelter::is_known_metric(name)) << name;
}

TEST(OptimizeSpec, ConstraintsReadBothDirections) {
  shelter::MetricConstraint c;
  ASSERT_TRUE(shelter::parse_metric_constraint("capacity_m3 >= 3.5e-3", c));
  EXPECT_FALSE(c.upper);
  EXPECT_DOUBLE_EQ(c.limit, 3.5e-3);
  ASSERT_TRUE(shelter::parse_metric_constraint("ax_max_g<=0.2", c));
  EXPECT_TRUE(c.upper);
  EXPECT_EQ(c.metric, "ax_max_g");
  EXPECT_FALSE(shelter::parse_metric_constraint("ax_max_g <= 0.2x", c));
}

}  // namespace

namespace {

// One resolution path: the design the loop asks for first is initial_design(), and
// the scene the server's cost cap judges (ResolvedOptimizeStudy::initial_scenes) is the one
// design_scene() makes of it for the run, byte for byte (by hash), at both fidelities.
TEST(OptimizeLoop, TheFirstDesignAskedForIsTheInitialDesignWhoseSceneTheCostCapJudges) {
  for (const char* algorithm : {"LN_COBYLA", "LN_SBPLX"}) {
    const auto spec = shelter::parse_optimize_spec(analytic_spec(algorithm, 4));
    const auto initial = shelter::initial_point(spec);
    AnalyticSolverDouble solver;
    shelter::run_optimization(spec, initial, solver);
    ASSERT_FALSE(solver.requests.empty());
    EXPECT_EQ(solver.requests[0].params, shelter::initial_design(spec, initial, 0)) << algorithm;
  }
  json doc = shelter::test::tiny_optimize_study(
      "judged", {{"/shelter/hull/bow/length", {{"min", 0.0}, {"max", 0.45}}}});
  doc["refine"] = {{"best", 1}, {"dp", 0.025}};
  const auto study = shelter::resolve_optimize_study(
      shelter::parse_optimize_spec(doc),
      [](const std::string& n) { return shelter::test::scene_json(n); });
  ASSERT_EQ(study.initial_scenes.size(), 2u);
  const json first = shelter::initial_design(study.spec, study.initial, 0);
  const auto search = shelter::design_scene(study, first, "search");
  const auto refine = shelter::design_scene(study, first, "refine");
  EXPECT_EQ(study.initial_scenes[0].scene_hash, search.scene.hash);
  EXPECT_EQ(study.initial_scenes[1].scene_hash, refine.scene.hash);
  EXPECT_EQ(study.initial_scenes[1].fidelity_dp, 0.025);
  EXPECT_EQ(study.initial_scenes[0].scene.dump(), search.resolved.dump());
  // What is stored and re-parsed to run is a fixed point: the same hash again.
  EXPECT_EQ(shelter::parse_scene(search.resolved).hash, search.scene.hash);
}

}  // namespace

namespace {

// A study may constrain every motion the solver reports: the list of metrics a study
// may name once lacked sway, heave and the mean angles, so the occupant bounds could not be set.
// A real run of a free shelter on dry ground reports them; each must be accepted by name.
TEST(OptimizeSpec, EveryMotionMetricAFreeShelterReportsMayBeConstrained) {
  const auto r = shelter::test::run_preset("shelter_on_ground", {"/time/end=0.05"});
  int motions = 0;
  for (const auto& [name, value] : r.metrics) {
    const bool motion =
        name.find("_max_g") != std::string::npos || name.find("_deg") != std::string::npos;
    if (!motion) continue;
    ++motions;
    EXPECT_TRUE(shelter::is_known_metric(name)) << name;
  }
  EXPECT_GE(motions, 3 * 4 + 5);  // 3 axes x 4 readings; roll, pitch, yaw max; roll, pitch mean
  EXPECT_FALSE(shelter::is_known_metric("az_max_g_7hz"));
}

// The shipped moored optimisation asks the seed's occupant bounds (seed section 5.1): sway and
// heave at most 0.2 g, roll at most 3 degrees, mean pitch at most 4 degrees, and no bound on
// surge, which the seed's own shelter has dominant.
TEST(ShippedOptimizeStudies, TheMooredStudyBoundsSwayHeaveRollAndMeanPitchButNotSurge) {
  const auto doc = shelter::read_json_file(std::string(SHELTER_SCENES_DIR) +
                                           "/../optimize_streamline.study.json");
  const auto spec = shelter::parse_optimize_spec(doc);
  std::map<std::string, double> upper;
  for (const auto& c : spec.constraints)
    if (c.upper) upper[c.metric] = c.limit;
  EXPECT_EQ(upper.count("ax_max_g"), 0u);
  EXPECT_DOUBLE_EQ(upper["ay_max_g"], 0.2);
  EXPECT_DOUBLE_EQ(upper["az_max_g"], 0.2);
  EXPECT_DOUBLE_EQ(upper["roll_max_deg"], 3.0);
  EXPECT_DOUBLE_EQ(upper["pitch_mean_deg"], 4.0);
}

}  // namespace

namespace {

/// Test double: the analytic solver with a max-type metric fx_max = f + k (k the discrete
/// choice /k), which pruning may watch, each
/// evaluation held for a few milliseconds drawn from its design (so that evaluations side by
/// side finish in a shuffled order), designs pruned when f passes their threshold, and the
/// most evaluations it had in flight at once.
class ShuffledAnalyticDouble : public AnalyticSolverDouble {
 public:
  Evaluation evaluate(const EvaluationRequest& r) override {
    const int now = ++in_flight;
    for (int seen = max_in_flight.load(); now > seen;)
      if (max_in_flight.compare_exchange_weak(seen, now)) break;
    const std::size_t h = std::hash<std::string>{}(r.params.dump());
    std::this_thread::sleep_for(std::chrono::microseconds(200 + h % 3000));
    Evaluation e = AnalyticSolverDouble::evaluate(r);
    if (e.status == TrialState::Complete) {
      const double fx_max = e.metrics["f"] + r.params.value("/k", 0);
      e.metrics["fx_max"] = fx_max;
      if (r.prune_above && fx_max > *r.prune_above) {
        e.status = TrialState::Pruned;
        e.pruned_bound = fx_max;
      }
    }
    --in_flight;
    return e;
  }
  std::atomic<int> in_flight{0}, max_in_flight{0};
};

/// What a run of the loop did, as text: every evaluation in order, the runs and the answer.
std::vector<std::string> trace(const shelter::OptimizeReport& r) {
  std::vector<std::string> out;
  for (const auto& e : r.evaluations) {
    char line[200];
    std::snprintf(line, sizeof(line), "trial %d run %d %s %s %.17g %d", e.trial, e.run,
                  e.phase.c_str(), state_name(e.status), e.objective, e.feasible ? 1 : 0);
    out.push_back(line + std::string(" ") + e.params.dump());
  }
  for (const auto& run : r.runs)
    out.push_back(run.result + " " + std::to_string(run.evaluations) + " " +
                  std::to_string(run.best));
  out.push_back("answer " + std::to_string(r.answer) + " " + r.status_text);
  return out;
}

json three_combination_spec() {
  json doc = analytic_spec("LN_COBYLA", 80);
  doc["variables"]["/k"] = {{"choices", {0, 2, 1}}};
  doc["objective"] = "fx_max";
  doc["variables"]["/x"]["initial"] = 1.75;  // near the unstable edge: penalties early on
  doc["pruning"] = {{"factor", 1.5}};
  doc["refine"] = {{"best", 2}, {"dp", 0.01}};
  return doc;
}

}  // namespace

TEST(OptimizeLoop, SideBySideRunsGiveTheSameTrialsNumbersAndAnswerAsOneAtATime) {
  std::vector<std::string> traces[3];
  int max_in_flight[3] = {0, 0, 0};
  const int parallel[3] = {1, 3, 8};
  for (int i = 0; i < 3; ++i) {
    ShuffledAnalyticDouble solver;
    shelter::OptimizeOptions o;
    o.parallel = parallel[i];
    const Solved s = solve(three_combination_spec(), solver, o);
    traces[i] = trace(s.report);
    max_in_flight[i] = solver.max_in_flight.load();
    // Trials are numbered 0, 1, 2 ... in the order of the report; the first round holds the
    // three combinations in run order, with no threshold yet.
    for (std::size_t n = 0; n < s.report.evaluations.size(); ++n)
      ASSERT_EQ(s.report.evaluations[n].trial, static_cast<int>(n));
    for (int n = 0; n < 3; ++n) EXPECT_EQ(s.report.evaluations.at(n).run, n);
    for (const auto& r : solver.requests)
      if (r.trial < 3) {
        EXPECT_FALSE(r.prune_above.has_value()) << r.trial;
      }
    EXPECT_EQ(s.report.refined.size(), 2u);
    EXPECT_NEAR(s.x, kXStar, 1e-2);  // the k = 0 run holds the answer
    EXPECT_NEAR(s.y, kYStar, 1e-2);
  }
  EXPECT_EQ(traces[0], traces[1]);
  EXPECT_EQ(traces[0], traces[2]);
  EXPECT_EQ(max_in_flight[0], 1);
  EXPECT_EQ(max_in_flight[1], 3);  // a round of three combinations, three at once
  EXPECT_EQ(max_in_flight[2], 3);
  int pruned = 0;
  for (const auto& line : traces[0]) pruned += line.find(" pruned ") != std::string::npos;
  EXPECT_GE(pruned, 1);  // pruning against the rounds before took part, identically
}

TEST(OptimizeLoop, DiscreteOnlyCombinationsArePrunedAgainstTheBestFinishedBeforeThem) {
  json doc = analytic_spec("LN_COBYLA", 25);
  doc["variables"] = {{"/x", {{"choices", {0.55, 0.0, 0.3, 1.6}}}}, {"/y", {{"choices", {0.45}}}}};
  doc["pruning"] = {{"factor", 1.0}};
  doc["objective"] = "fx_max";
  ShuffledAnalyticDouble solver;
  shelter::OptimizeOptions side;
  side.parallel = 3;  // still one at a time, so that the pruning does not depend on it
  const Solved s = solve(doc, solver, side);
  EXPECT_EQ(solver.max_in_flight.load(), 1);
  ASSERT_EQ(s.report.evaluations.size(), 4u);
  EXPECT_EQ(s.report.evaluations[0].status, TrialState::Complete);
  for (int n = 1; n < 4; ++n) {
    EXPECT_EQ(s.report.evaluations[n].status, TrialState::Pruned) << n;
    ASSERT_TRUE(solver.requests.at(n).prune_above.has_value());
    EXPECT_DOUBLE_EQ(*solver.requests[n].prune_above, s.report.evaluations[0].metrics.at("fx_max"));
  }
  EXPECT_DOUBLE_EQ(s.x, 0.55);
}

TEST(OptimizeLoop, SeveralStartsRunSideBySideFromTheInitialPointAndSpreadPoints) {
  json doc = analytic_spec("LN_COBYLA", 40);
  doc["starts"] = 3;
  std::vector<std::vector<std::string>> traces;
  for (int parallel : {1, 3}) {
    AnalyticSolverDouble solver;
    shelter::OptimizeOptions o;
    o.parallel = parallel;
    const Solved s = solve(doc, solver, o);
    ASSERT_EQ(s.report.runs.size(), 3u);
    std::vector<json> firsts;
    for (int run = 0; run < 3; ++run) {
      EXPECT_EQ(s.report.runs[run].start, run);
      EXPECT_EQ(s.report.evaluations.at(run).run, run);  // round 0: each start's first design
      firsts.push_back(s.report.evaluations[run].params);
    }
    // Start 0 at the study's initial point (the centre), the others elsewhere, all distinct
    // and inside the bounds.
    EXPECT_DOUBLE_EQ(firsts[0]["/x"].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(firsts[0]["/y"].get<double>(), 0.4);
    EXPECT_NE(firsts[1], firsts[0]);
    EXPECT_NE(firsts[2], firsts[1]);
    for (const auto& f : firsts) {
      EXPECT_GE(f["/x"].get<double>(), -1.0);
      EXPECT_LE(f["/x"].get<double>(), 2.0);
      EXPECT_GE(f["/y"].get<double>(), -1.2);
      EXPECT_LE(f["/y"].get<double>(), 2.0);
    }
    EXPECT_LT(std::hypot(s.x - kXStar, s.y - kYStar), 1e-3) << s.report.status_text;
    EXPECT_NE(s.report.status_text.find("run 3 (start 2)"), std::string::npos)
        << s.report.status_text;
    traces.push_back(trace(s.report));
  }
  EXPECT_EQ(traces[0], traces[1]);
}

TEST(OptimizeSpec, StartsNeedAContinuousVariableAndStayWithinTheRunLimit) {
  json doc = analytic_spec("LN_COBYLA", 10);
  doc["starts"] = 0;
  EXPECT_TRUE(has(problems_of(doc), "/starts"));
  doc["starts"] = 2.5;
  EXPECT_TRUE(has(problems_of(doc), "/starts"));
  doc["starts"] = 65;
  EXPECT_TRUE(has(problems_of(doc), "/starts"));
  doc["starts"] = 64;
  EXPECT_TRUE(problems_of(doc).empty());
  EXPECT_EQ(shelter::parse_optimize_spec(doc).runs(), 64u);
  doc["variables"]["/k"] = {{"choices", {1, 2}}};
  EXPECT_TRUE(has(problems_of(doc), "/starts"));  // 2 x 64 runs
  doc["starts"] = 2;
  doc["variables"] = {{"/k", {{"choices", {1, 2}}}}};
  EXPECT_TRUE(has(problems_of(doc), "/starts"));  // no continuous variable to start from
}

namespace {

/// Test double: the analytic solver whose store "fails": judged() throws from its fifth call
/// on, or evaluate() throws for trial 4, as a full disk would.
class FailingStoreDouble : public AnalyticSolverDouble {
 public:
  explicit FailingStoreDouble(bool in_judged) : in_judged_(in_judged) {}
  Evaluation evaluate(const EvaluationRequest& r) override {
    if (!in_judged_ && r.trial == 4) throw std::runtime_error("disk full while evaluating");
    return AnalyticSolverDouble::evaluate(r);
  }
  void judged(const Evaluation& e) override {
    if (in_judged_ && ++judged_calls_ >= 5) throw std::runtime_error("disk full while judging");
    AnalyticSolverDouble::judged(e);
  }

 private:
  bool in_judged_;
  int judged_calls_ = 0;
};

}  // namespace

TEST(OptimizeLoop, AStoreErrorSideBySideEndsEveryRunAndIsThrown) {
  for (bool in_judged : {true, false})
    for (int parallel : {1, 3}) {
      json doc = analytic_spec("LN_COBYLA", 30);
      doc["variables"]["/k"] = {{"choices", {0, 1, 2}}};
      doc["refine"] = {{"best", 2}, {"dp", 0.01}};
      FailingStoreDouble solver(in_judged);
      shelter::OptimizeOptions o;
      o.parallel = parallel;
      const auto spec = shelter::parse_optimize_spec(doc);
      try {
        shelter::run_optimization(spec, shelter::initial_point(spec), solver, o);
        ADD_FAILURE() << "no error thrown";
      } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("disk full"), std::string::npos) << e.what();
      }
      // Nothing was asked after the failing round: no refinement, no run went on.
      for (const auto& r : solver.requests) EXPECT_EQ(r.phase, "search");
      EXPECT_LE(solver.requests.size(), 6u) << in_judged << " " << parallel;
    }
}
