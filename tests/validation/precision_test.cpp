// Single precision against double: the float pair loop must not change the answers.
// The other validation tests run in single precision (the default) against their references;
// these run the same scene in both and compare them with each other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

RunResult run_in(const std::string& scene, const char* precision,
                 std::vector<std::string> overrides = {}) {
  // Precision is a choice of the WCSPH loop (isph runs in double), named for shelter scenes too.
  overrides.push_back("/fluid/scheme=\"wcsph\"");
  overrides.push_back(std::string("/resolution/precision=\"") + precision + "\"");
  const RunResult r = test::run_preset(scene, overrides);
  EXPECT_EQ(r.particles.leaked, 0u) << scene << " " << precision;
  const ParticleCounts& n = r.particles;  // mass is exact: every particle is kept or accounted for
  EXPECT_EQ(n.fluid_final + n.removed_by_outflow + n.left_domain + n.leaked, n.fluid);
  EXPECT_EQ(r.pair_loop.rfind(precision, 0), 0u) << r.pair_loop;
  return r;
}

// The Martin & Moyce front (the scene of validation 2 at a/dp = 16) in single precision stays
// within 1% of the double run at every sample once it has left the column.
TEST(Precision, DamBreakFrontWithinOnePercentOfDouble) {
  const std::vector<std::string> o = {"/resolution/dp=0.0035714", "/domain/max/1=0.028571",
                                      "/fluid/columns/0/max/1=0.028571", "/probes/0/at/1=0.014286",
                                      "/probes/1/at/1=0.014286"};
  const RunResult s = run_in("dambreak_martin_moyce", "single", o),
                  d = run_in("dambreak_martin_moyce", "double", o);
  const auto fs = test::series_column(s.series_names, s.series, "front_x");
  const auto fd = test::series_column(d.series_names, d.series, "front_x");
  const auto t = test::series_column(d.series_names, d.series, "t");
  ASSERT_EQ(fs.size(), fd.size());
  double worst = 0;
  for (std::size_t i = 0; i < fd.size(); ++i)
    worst = std::max(worst, std::abs(fs[i] - fd[i]) / fd[i]);
  std::printf(
      "dam break front, single against double: worst %.3f%% over %zu samples (to t = %.2f s); "
      "wall %.1f s single, %.1f s double\n",
      100 * worst, fd.size(), t.back(), s.wall_s, d.wall_s);
  EXPECT_GT(fd.back(), 2 * fd.front());  // the front has run out
  EXPECT_LT(worst, 0.01);
}

// The fixed rectangular shelter of the quick preset: mean force within 2% and peak within 5%.
// The mean over the impact window is chaotic at the level of the 2% itself: a double run whose
// time step differs by 5e-5 moves it by 1.5% (2026-12-14), so the single run is also held to
// at most twice what that perturbation of the double run does to each figure.
TEST(Precision, FixedShelterForcesWithinTwoAndFivePercentOfDouble) {
  const RunResult s = run_in("paper_rect_fixed_quick", "single"),
                  d = run_in("paper_rect_fixed_quick", "double");
  const RunResult p = run_in("paper_rect_fixed_quick", "double", {"/resolution/cfl=0.20001"});
  for (const char* name : {"fx_mean", "fx_max"}) {
    const double vs = s.metrics.at(name), vd = d.metrics.at(name), vp = p.metrics.at(name);
    std::printf(
        "paper_rect_fixed_quick %s: single %.4f N, double %.4f N (%+.2f%%), double with cfl "
        "0.20001 "
        "%.4f N (%+.2f%%)\n",
        name, vs, vd, 100 * (vs / vd - 1), vp, 100 * (vp / vd - 1));
    EXPECT_LE(std::abs(vs - vd), 2 * std::abs(vp - vd) + 1e-3 * vd) << name;
  }
  std::printf("wall %.1f s single, %.1f s double\n", s.wall_s, d.wall_s);
  const double mean_s = s.metrics.at("fx_mean"), mean_d = d.metrics.at("fx_mean");
  const double max_s = s.metrics.at("fx_max"), max_d = d.metrics.at("fx_max");
  EXPECT_GT(mean_d, 0.5);  // the bore reached the shelter
  EXPECT_NEAR(mean_s, mean_d, 0.02 * mean_d);
  EXPECT_NEAR(max_s, max_d, 0.05 * max_d);
}

}  // namespace
}  // namespace shelter
