// The pieces of the accuracy-cost report that are pure functions: Richardson
// extrapolation with the observed order, and the errors of a dam-break run against the
// Martin & Moyce experiment.
#include "reports/accuracy_cost.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cost/cost_model.h"
#include "reports/martin_moyce_reference.h"
#include "search/grid_convergence.h"
#include "support/test_support.h"

namespace {

TEST(Richardson, RecoversTheLimitAndOrderFromUnevenSpacings) {
  // f = 3 + 5 h^2 at h = 0.04, 0.03, 0.02 (ratios 1.33 and 1.5)
  auto f = [](double h) { return 3 + 5 * h * h; };
  const auto r = shelter::richardson_extrapolate(0.04, f(0.04), 0.03, f(0.03), 0.02, f(0.02));
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.order, 2.0, 1e-6);
  EXPECT_NEAR(r.value, 3.0, 1e-9);
  // first order, falling towards the limit from below
  auto g = [](double h) { return 10 - 40 * h; };
  const auto s = shelter::richardson_extrapolate(0.025, g(0.025), 0.02, g(0.02), 0.015, g(0.015));
  ASSERT_TRUE(s.ok) << s.reason;
  EXPECT_NEAR(s.order, 1.0, 1e-6);
  EXPECT_NEAR(s.value, 10.0, 1e-9);
}

TEST(Richardson, RefusesOscillationAnImplausibleOrderAndBadSpacings) {
  auto r = shelter::richardson_extrapolate(0.04, 1.0, 0.03, 2.0, 0.02, 1.5);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("oscillating"), std::string::npos) << r.reason;
  // changes of 1.0 then 0.001: an order near 17, not a convergence
  r = shelter::richardson_extrapolate(0.04, 3.0, 0.03, 2.0, 0.02, 1.999);
  EXPECT_FALSE(r.ok) << r.order;
  r = shelter::richardson_extrapolate(0.02, 1.0, 0.03, 2.0, 0.04, 2.5);
  EXPECT_FALSE(r.ok);
  r = shelter::richardson_extrapolate(0.04, 1.0, 0.03, 1.0, 0.02, 1.0);
  EXPECT_FALSE(r.ok);
}

constexpr double kA = 0.05715, kG = 9.81;

/// A run whose front and residual column follow a shape scaled by `front_scale`, `res_scale`.
void synthetic_run(double front_scale, double res_scale, std::vector<double>& t,
                   std::vector<double>& x, std::vector<double>& eta) {
  for (int i = 0; i <= 200; ++i) {
    const double ti = 0.001 * i;
    const double T = ti * std::sqrt(2 * kG / kA), tau = ti * std::sqrt(kG / kA);
    t.push_back(ti);
    // piecewise-linear fits of the experiment are enough: the test compares scalings
    x.push_back(front_scale * kA * (1.0 + 0.9 * std::max(0.0, T - 0.6)));
    eta.push_back(res_scale * 2 * kA * std::max(0.05, 1.0 - 0.28 * tau));
  }
}

TEST(MartinMoyceErrors, ScaleWithTheRunsDistanceFromTheExperiment) {
  std::vector<double> t, x, eta;
  synthetic_run(1.0, 1.0, t, x, eta);
  const auto base = shelter::martin_moyce_errors(t, x, eta, kA);
  ASSERT_TRUE(base.has_value());
  EXPECT_EQ(base->front_points, 15);  // every front point up to T = 3.33 lies within 0.2 s
  EXPECT_GE(base->residual_points, 10);
  std::vector<double> t2, x2, eta2;
  synthetic_run(1.2, 0.8, t2, x2, eta2);
  const auto off = shelter::martin_moyce_errors(t2, x2, eta2, kA);
  ASSERT_TRUE(off.has_value());
  EXPECT_GT(off->front_rms, base->front_rms + 0.05);
  EXPECT_GT(off->residual_rms, base->residual_rms + 0.05);
  // a run that stops before the experiment starts has no error to give
  std::vector<double> ts(t.begin(), t.begin() + 5), xs(x.begin(), x.begin() + 5),
      es(eta.begin(), eta.begin() + 5);
  EXPECT_FALSE(shelter::martin_moyce_errors(ts, xs, es, kA).has_value());
  EXPECT_FALSE(shelter::martin_moyce_errors(t, x, eta, 0.0).has_value());
}

// A trial stored before the sustained peaks existed gains them from its stored series: a 10 N
// plateau with a 12 ms spike of 100 N, sampled every 6 ms, reads (15 x 10 + 2 x 100) / 17 N over
// 100 ms; the stored fx_max / fx_max_star = 10 scales it.
TEST(SustainedPeakBackfill, AnOldTrialGainsItsSustainedPeakFromItsSeries) {
  shelter::TrialRecord trial;
  trial.series_names = {"t", "fx", "support_x", "support_y"};
  for (int i = 0; i <= 166; ++i) {
    const double fx = (i == 66 || i == 67) ? 100.0 : (i >= 50 && i <= 116) ? 10.0 : 0.0;
    trial.series.push_back({0.006 * i, fx, fx, 0.0});
  }
  std::map<std::string, double> values = {{"fx_max", 70.0}, {"fx_max_star", 7.0}};
  shelter::add_sustained_peaks(trial, values);
  EXPECT_NEAR(values.at("fx_max_100ms"), 350.0 / 17.0, 1e-9);
  EXPECT_NEAR(values.at("fx_max_100ms_star"), 35.0 / 17.0, 1e-9);
  // A trial that holds the metric already keeps its own value; one without series gains none.
  std::map<std::string, double> stored = {{"fx_max_100ms", 12.5}};
  shelter::add_sustained_peaks(trial, stored);
  EXPECT_EQ(stored.at("fx_max_100ms"), 12.5);
  std::map<std::string, double> none;
  shelter::add_sustained_peaks(shelter::TrialRecord{}, none);
  EXPECT_TRUE(none.empty());
}

// The cost model: a rate per class and thread count, the median of its runs.
shelter::CostSample sample(const std::string& cls, int threads, double work, double wall) {
  shelter::CostSample s;
  s.cost_class = cls;
  s.threads = threads;
  s.work = work;
  s.wall_s = wall;
  s.bytes_per_particle = 140;
  return s;
}

TEST(CostModel, FitsTheMedianRatePerClassAndThreadCount) {
  const shelter::CostModel m({sample("wcsph/single/fixed", 1, 1e9, 300),
                              sample("wcsph/single/fixed", 1, 2e9, 500),  // the median: 2.5e-7
                              sample("wcsph/single/fixed", 1, 1e9, 200),
                              sample("wcsph/single/moored", 1, 1e9, 700),
                              sample("wcsph/single/moored", 2, 1e9, 400)});
  std::string basis;
  EXPECT_NEAR(m.seconds("wcsph/single/fixed", 1, 4e9, &basis), 4e9 * 2.5e-7, 1e-6);
  EXPECT_NE(basis.find("fitted to 3 stored wcsph/single/fixed runs on 1 thread"), std::string::npos)
      << basis;
  // a thread count with its own run uses it; another is scaled from one thread as N^0.85
  EXPECT_NEAR(m.seconds("wcsph/single/moored", 2, 1e9, nullptr), 400, 1e-9);
  EXPECT_NEAR(m.seconds("wcsph/single/fixed", 4, 4e9, nullptr),
              4e9 * 2.5e-7 / std::pow(4, shelter::kThreadExponent), 1e-6);
  // a class with no run falls back to the built-in rate (isph's a measured factor above wcsph's),
  // and says so
  EXPECT_NEAR(m.seconds("wcsph/double/none", 1, 1e9, &basis),
              1e9 * shelter::kDefaultSecondsPerWork * shelter::kDefaultDoubleFactor, 1e-9);
  EXPECT_NE(basis.find("built-in"), std::string::npos) << basis;
  EXPECT_NEAR(m.seconds("isph/single/none", 1, 1e9, &basis),
              1e9 * shelter::kDefaultSecondsPerWork * shelter::kDefaultIsphFactor, 1e-9);
  EXPECT_NEAR(m.seconds("isph/double/moored", 1, 1e9, nullptr),
              1e9 * shelter::kDefaultMooredSecondsPerWork * shelter::kDefaultDoubleFactor *
                  shelter::kDefaultIsphFactor,
              1e-9);
  EXPECT_NE(basis.find("built-in"), std::string::npos) << basis;
  EXPECT_EQ(m.samples(), 5u);
}

// With nothing stored, an isph scene's memory is planned with its lists and Poisson system
// (2,500 bytes a particle), a wcsph one's with its particles (150): the same scene, the same
// particles, 16.7 times the memory.
TEST(CostModel, TheBuiltInMemoryOfAnIsphSceneHoldsItsListsAndSystem) {
  const shelter::CostModel none(std::vector<shelter::CostSample>{});
  const shelter::Scene isph = shelter::test::load_scene("paper_rect_fixed_quick");
  const shelter::Scene wcsph =
      shelter::test::load_scene("paper_rect_fixed_quick", {"/fluid/scheme=\"wcsph\""});
  const shelter::CostPrediction pi = none.predict(isph, 2), pw = none.predict(wcsph, 2);
  ASSERT_EQ(isph.fluid.scheme, "isph");
  ASSERT_GT(pi.size.particles, 10000);
  EXPECT_NEAR(pi.memory_mb, 2500 * pi.size.particles / 1e6, 1e-9);
  EXPECT_NEAR(pw.memory_mb, 150 * pw.size.particles / 1e6, 1e-9);
  EXPECT_NEAR(pi.memory_mb / pw.memory_mb, 2500.0 / 150.0, 1e-9);
}

TEST(CostModel, LeaveOneOutCheckSaysHowFarItWasOff) {
  std::vector<shelter::CostSample> same;
  for (double w : {1e8, 2e8, 4e8, 8e8}) same.push_back(sample("c", 1, w, w * 3e-7));
  auto c = shelter::check_cost_model(same);
  EXPECT_EQ(c.predicted, 4);
  EXPECT_NEAR(c.median_ratio, 1.0, 1e-12);
  EXPECT_NEAR(c.worst_ratio, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.within_2x, 1.0);
  same.push_back(sample("c", 1, 1e8, 1e8 * 3e-6));  // one run ten times slower (a loaded machine)
  c = shelter::check_cost_model(same);
  EXPECT_NEAR(c.worst_ratio, 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(c.within_2x, 0.8);
  // a class seen once cannot be predicted from the others
  EXPECT_EQ(shelter::check_cost_model({sample("a", 1, 1e8, 1), sample("b", 1, 1e8, 1)}).predicted,
            0);
}

}  // namespace
