// The grid convergence index against Celik et al. 2008's worked example, its band when the
// order is not observed, and an optimisation's verify stage driven by a test double standing in
// for the solver whose metric carries a known grid error f = f_exact + C dp^2: the extrapolated
// value, the band, and the verdict on the answer's margin over the runner-up.
#include "search/answer_verification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include "cost/study_time.h"
#include "search/grid_convergence.h"
#include "search/nlopt_search.h"
#include "study/optimize_resolution.h"
#include "study/optimize_spec.h"
#include "support/cli_store_support.h"
#include "support/test_support.h"

namespace {

using nlohmann::json;
using shelter::Evaluation;
using shelter::EvaluationRequest;
using shelter::TrialState;

// Celik et al. 2008, Table 1, first column (phi = the reattachment length): r21 = 1.5, r32 =
// 1.333, phi1..3 = 6.063, 5.972, 5.863 (fine to coarse); p = 1.53, phi_ext = 6.1685,
// GCI_fine = 2.2%. Our spacings are coarsest first.
TEST(GridConvergence, ReproducesCelikEtAl2008WorkedExample) {
  const double h1 = 1.0, h2 = 1.5, h3 = 2.0;
  const auto u = shelter::grid_uncertainty(h3, 5.863, h2, 5.972, h1, 6.063);
  EXPECT_TRUE(u.observed) << u.basis;
  EXPECT_NEAR(u.order, 1.53, 0.01);
  EXPECT_NEAR(u.extrapolated, 6.1685, 5e-4);
  EXPECT_NEAR(100 * u.gci, 2.2, 0.05);
  EXPECT_NEAR(u.uncertainty, u.gci * 6.063, 1e-12);
  EXPECT_DOUBLE_EQ(u.value, 6.063);
}

TEST(GridConvergence, WithoutAnObservedOrderTheBandIsThreeTimesTheFirstOrderEstimate) {
  // Oscillating: 10, 12, 11 at h = 0.04, 0.02, 0.01. Fs = 3 at order 1: 3 |12 - 11| / (2 - 1)
  // = 3, more than the spread of 2.
  auto u = shelter::grid_uncertainty(0.04, 10, 0.02, 12, 0.01, 11);
  EXPECT_FALSE(u.observed);
  EXPECT_NE(u.basis.find("oscillating"), std::string::npos) << u.basis;
  EXPECT_DOUBLE_EQ(u.uncertainty, 3.0);
  EXPECT_DOUBLE_EQ(u.extrapolated, 11.0);
  // The finest pair equal, the coarsest far off: the band is the spread, not zero.
  u = shelter::grid_uncertainty(0.04, 20, 0.02, 11, 0.01, 11);
  EXPECT_FALSE(u.observed);
  EXPECT_DOUBLE_EQ(u.uncertainty, 9.0);
  // Spacings in the wrong order: no band at all.
  u = shelter::grid_uncertainty(0.01, 20, 0.02, 11, 0.04, 11);
  EXPECT_TRUE(std::isinf(u.uncertainty));
  EXPECT_EQ(shelter::value_with_uncertainty(12.3456, 0.41), "12.35 +- 0.41");
  EXPECT_EQ(shelter::value_with_uncertainty(1234.5, 37), "1234 +- 37");
}

/// Test double standing in for the solver: f = (x - 0.3)^2 + 0.1 + C dp^2 at the spacing of
/// the request's phase (search 0.02 m; verify 0.04, 0.02, 0.01 m), so Richardson's limit is
/// (x - 0.3)^2 + 0.1 exactly. The scatter run (verify level 3: dp 0.01 m, time step perturbed)
/// adds `scatter` to f. Designs with x above `unstable_above` at the finest verify spacing come
/// back unstable.
class GridErrorSolverDouble : public shelter::DesignEvaluator {
 public:
  explicit GridErrorSolverDouble(double c) : c_(c) {}
  double unstable_above = 1e9;
  double scatter = 0;
  std::map<std::string, double> design_metrics(const json&) override { return {}; }
  Evaluation evaluate(const EvaluationRequest& r) override {
    std::lock_guard lock(mutex_);
    static const double kVerify[] = {0.04, 0.02, 0.01, 0.01};
    Evaluation e;
    e.trial = r.trial;
    e.params = r.params;
    e.phase = r.phase;
    e.run = r.run;
    e.level = r.level;
    e.fidelity_dp = r.phase == "verify" ? kVerify[r.level] : 0.02;
    const double x = r.params["/x"].get<double>();
    if (r.phase == "verify" && r.level == 2 && x > unstable_above) {
      e.status = TrialState::Unstable;
      e.reason = "test double: unstable at the finest spacing";
      return e;
    }
    e.status = TrialState::Complete;
    e.simulated = true;
    e.metrics = {{"f", std::pow(x - 0.3, 2) + 0.1 + c_ * e.fidelity_dp * e.fidelity_dp +
                           (r.phase == "verify" && r.level == 3 ? scatter : 0.0)}};
    return e;
  }
  void judged(const Evaluation&) override {}

 private:
  double c_;
  std::mutex mutex_;
};

json verified_spec(bool scatter = true) {
  return {{"kind", "optimize"},
          {"name", "verified"},
          {"base_scene", "unused"},
          {"variables", {{"/x", {{"choices", {0.9, 0.5, 0.3}}}}}},
          {"objective", "f"},
          {"verify", {{"designs", 2}, {"dp", {0.04, 0.02, 0.01}}, {"scatter", scatter}}}};
}

shelter::OptimizeReport optimise(GridErrorSolverDouble& solver, int parallel = 1,
                                 bool scatter = true) {
  const auto spec = shelter::parse_optimize_spec(verified_spec(scatter));
  shelter::OptimizeOptions o;
  o.parallel = parallel;
  return shelter::run_optimization(spec, shelter::initial_point(spec), solver, o);
}

TEST(AnswerVerification, TheAnswerAndRunnerUpRunAtEverySpacingAndTheBandHoldsTheLimit) {
  GridErrorSolverDouble solver(10.0);  // grid term 0.001 at dp 0.01 m: margin 0.04 >> band
  const auto r = optimise(solver, 2);
  ASSERT_TRUE(r.verification) << r.status_text;
  const auto& v = *r.verification;
  ASSERT_EQ(v.designs.size(), 2u);
  EXPECT_EQ(v.designs[0].params["/x"], 0.3);  // the answer first
  EXPECT_EQ(v.designs[1].params["/x"], 0.5);
  for (const auto& d : v.designs) {
    ASSERT_TRUE(d.ok) << d.reason;
    ASSERT_EQ(d.dp, (std::vector<double>{0.04, 0.02, 0.01}));
    const double exact = std::pow(d.params["/x"].get<double>() - 0.3, 2) + 0.1;
    EXPECT_TRUE(d.objective.grid.observed) << d.objective.grid.basis;
    EXPECT_NEAR(d.objective.grid.order, 2.0, 1e-6);
    EXPECT_NEAR(d.objective.grid.extrapolated, exact, 1e-9);
    // GCI_fine = 1.25 |f2 - f3| / (2^2 - 1) = 1.25 * 10 * (0.0004 - 0.0001) / 3.
    EXPECT_NEAR(d.objective.uncertainty, 1.25 * 10 * 3e-4 / 3, 1e-12);
    EXPECT_LE(std::fabs(d.objective.value - exact), d.objective.uncertainty);  // the band holds
    EXPECT_NEAR(d.metrics.at("f").uncertainty, d.objective.uncertainty, 1e-12);
    EXPECT_GE(d.scatter_trial, 0);  // the scatter run ran, and found none
    EXPECT_EQ(d.objective.scatter, 0.0);
  }
  EXPECT_EQ(v.verdict, shelter::kVerdictDistinguishable) << v.text;
  EXPECT_TRUE(v.order_kept);
  EXPECT_NE(
      r.status_text.find("verified 2 design(s) at 3 spacings and for scatter: distinguishable"),
      std::string::npos)
      << r.status_text;
  int verify_runs = 0;
  for (const auto& e : r.evaluations) verify_runs += e.phase == "verify";
  EXPECT_EQ(verify_runs, 8);  // three spacings and the scatter run, for two designs
  const json j = shelter::verification_json(v, shelter::parse_optimize_spec(verified_spec()));
  EXPECT_EQ(j["spacings"], json({0.04, 0.02, 0.01}));
  EXPECT_EQ(j["designs"][0]["objective"]["text"],
            shelter::value_with_uncertainty(v.designs[0].objective.value,
                                            v.designs[0].objective.uncertainty));
}

TEST(AnswerVerification, AMarginInsideTheGridErrorIsSaidToBeSo) {
  GridErrorSolverDouble solver(400.0);  // grid term 0.04 at dp 0.01 m, the margin 0.04
  const auto r = optimise(solver);
  ASSERT_TRUE(r.verification) << r.status_text;
  EXPECT_EQ(r.verification->verdict, shelter::kVerdictWithinGridError) << r.verification->text;
  // Each band 1.25 * 400 * 3e-4 / 3 = 0.05; together 0.1 > the margin of 0.04.
  EXPECT_NEAR(r.verification->combined, 0.1, 1e-9);
  EXPECT_NEAR(r.verification->margin, 0.04, 1e-9);
}

// The run-to-run band: a scatter run 0.01 off the finest value gives a band of sqrt(2) 0.01,
// added in quadrature to the grid band of 1.25 * 10 * 3e-4 / 3 = 0.00125. The margin of 0.04
// exceeds the two bands' sum 2 hypot(0.00125, 0.01414) = 0.0284; a scatter run 0.03 off makes
// it 2 hypot(0.00125, 0.0424) = 0.0849, and the margin is then within it.
TEST(AnswerVerification, TheRunToRunScatterWidensTheBandAndCanDecideTheVerdict) {
  GridErrorSolverDouble solver(10.0);
  solver.scatter = 0.01;
  auto r = optimise(solver);
  ASSERT_TRUE(r.verification) << r.status_text;
  const double grid = 1.25 * 10 * 3e-4 / 3;
  for (const auto& d : r.verification->designs) {
    ASSERT_TRUE(d.ok) << d.reason;
    EXPECT_NEAR(d.objective.grid.uncertainty, grid, 1e-12);
    EXPECT_NEAR(d.objective.scatter, std::sqrt(2.0) * 0.01, 1e-12);
    EXPECT_NEAR(d.objective.uncertainty, std::hypot(grid, std::sqrt(2.0) * 0.01), 1e-12);
    EXPECT_NEAR(d.scatter_value - d.objective.value, 0.01, 1e-12);
    EXPECT_NEAR(d.metrics.at("f").scatter, d.objective.scatter, 1e-12);
  }
  EXPECT_EQ(r.verification->verdict, shelter::kVerdictDistinguishable) << r.verification->text;
  EXPECT_NE(r.verification->text.find("scatter 0.014"), std::string::npos) << r.verification->text;
  solver.scatter = -0.03;  // the sign does not matter, the size does
  r = optimise(solver);
  ASSERT_TRUE(r.verification);
  EXPECT_EQ(r.verification->verdict, shelter::kVerdictWithinGridError) << r.verification->text;
  EXPECT_NEAR(r.verification->combined, 2 * std::hypot(grid, std::sqrt(2.0) * 0.03), 1e-12);
  // Without the scatter run the band is the grid's alone, and the verdict is the grid's.
  r = optimise(solver, 1, false);
  ASSERT_TRUE(r.verification);
  for (const auto& d : r.verification->designs) {
    EXPECT_EQ(d.scatter_trial, -1);
    EXPECT_TRUE(std::isnan(d.objective.scatter));
    EXPECT_NEAR(d.objective.uncertainty, grid, 1e-12);
  }
  EXPECT_EQ(r.verification->verdict, shelter::kVerdictDistinguishable);
  int verify_runs = 0;
  for (const auto& e : r.evaluations) verify_runs += e.phase == "verify";
  EXPECT_EQ(verify_runs, 6);
  EXPECT_NE(r.verification->text.find("scatter not measured"), std::string::npos);
}

TEST(AnswerVerification, AVerifyRunThatFailsLeavesTheAnswerUnverifiedWithTheReason) {
  GridErrorSolverDouble solver(10.0);
  solver.unstable_above = 0.4;  // the runner-up (x = 0.5) is unstable at dp 0.01 m
  auto r = optimise(solver);
  ASSERT_TRUE(r.verification);
  EXPECT_TRUE(r.verification->designs[0].ok);
  EXPECT_FALSE(r.verification->designs[1].ok);
  EXPECT_NE(r.verification->designs[1].reason.find("unstable"), std::string::npos);
  EXPECT_EQ(r.verification->verdict, "no runner-up verified");
  solver.unstable_above = 0.0;  // now the answer too
  r = optimise(solver);
  EXPECT_EQ(r.verification->verdict, "not verified");
  EXPECT_NE(r.verification->text.find("unstable"), std::string::npos) << r.verification->text;
}

bool refused_at(const json& doc, const std::string& path) {
  try {
    shelter::parse_optimize_spec(doc);
  } catch (const shelter::InputError& e) {
    for (const auto& p : e.problems())
      if (p.path == path) return true;
  }
  return false;
}

TEST(AnswerVerification, VerifySpacingsAreRefusedByJsonPath) {
  json doc = verified_spec();
  EXPECT_FALSE(refused_at(doc, "/verify/dp"));
  doc["verify"]["dp"] = {0.04, 0.02};
  EXPECT_TRUE(refused_at(doc, "/verify/dp"));
  doc["verify"]["dp"] = {0.04, 0.02, 0.0195};  // ratio below 1.05
  EXPECT_TRUE(refused_at(doc, "/verify/dp/2"));
  doc["verify"]["dp"] = {0.01, 0.02, 0.04};  // finest first
  EXPECT_TRUE(refused_at(doc, "/verify/dp/1"));
  doc["verify"] = {{"designs", 0}, {"dp", {0.04, 0.02, 0.01}}, {"dp_body", {0.01}}};
  EXPECT_TRUE(refused_at(doc, "/verify/designs"));
  EXPECT_TRUE(refused_at(doc, "/verify/dp_body"));
  doc["verify"] = {{"dp", {0.04, 0.02, 0.01}}, {"scatter", "yes"}};
  EXPECT_TRUE(refused_at(doc, "/verify/scatter"));
  doc["verify"] = {{"spacings", 3}};
  EXPECT_TRUE(refused_at(doc, "/verify/spacings"));
  EXPECT_TRUE(refused_at(doc, "/verify/dp"));
}

// The verify stage's scatter run is its finest spacing with the Courant number, as the scene
// resolves it (its default, or a study's override), times kScatterCflFactor and nothing else:
// the scene the cost cap judges is the one the run gets.
TEST(AnswerVerification, TheScatterRunIsTheFinestSpacingWithTheTimeStepPerturbed) {
  for (const double cfl : {0.0, 0.15}) {
    json doc = shelter::test::tiny_optimize_study(
        "scatter", {{"/shelter/hull/bow/length", {{"min", 0.0}, {"max", 0.45}}}});
    doc["verify"] = {{"designs", 1}, {"dp", {0.04, 0.035, 0.03}}};
    if (cfl > 0) doc["overrides"]["/resolution/cfl"] = cfl;
    const auto study = shelter::resolve_optimize_study(
        shelter::parse_optimize_spec(doc),
        [](const std::string& n) { return shelter::test::scene_json(n); });
    ASSERT_EQ(study.spec.verify_levels(), 4);
    ASSERT_EQ(study.verify_scenes.size(), 4u);
    const json& finest = study.verify_scenes[2].scene;
    const json& scatter = study.verify_scenes[3].scene;
    const double base_cfl = finest["resolution"]["cfl"].get<double>();
    if (cfl > 0) {
      EXPECT_EQ(base_cfl, cfl);
    }
    EXPECT_DOUBLE_EQ(scatter["resolution"]["cfl"].get<double>(),
                     base_cfl * shelter::kScatterCflFactor);
    EXPECT_NE(study.verify_scenes[3].scene_hash, study.verify_scenes[2].scene_hash);
    json same = scatter;
    same["resolution"]["cfl"] = base_cfl;
    EXPECT_EQ(same.dump(), finest.dump());  // nothing else differs
    const json first = shelter::initial_design(study.spec, study.initial, 0);
    EXPECT_EQ(shelter::design_scene(study, first, "verify", {}, 3).scene.hash,
              study.verify_scenes[3].scene_hash);
    EXPECT_THROW(shelter::design_scene(study, first, "verify", {}, 4), std::out_of_range);
    // The estimate counts it: the finest spacing is the search's own (a cache hit), its
    // scatter run is not, so a design costs its runs at dp 0.04 and 0.035 m and the scatter run.
    const shelter::CostModel model;
    const auto t = shelter::predict_optimize_time(study, model, 1, 1);
    double each = 0;
    for (int l : {0, 1, 3}) each += model.predict(study.verify_scenes[l].parsed, 1).seconds;
    EXPECT_NEAR(t.verify_s, each, 1e-9 * each);
  }
}

}  // namespace
