// Validation 3 and 4: mass is conserved to the particle (less what the outflow removed, which
// is reported), and results do not depend on the thread count.
#include <gtest/gtest.h>

#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

const std::vector<std::string> kCoarseSlab = {"/resolution/dp=0.005", "/domain/max/1=0.04",
                                              "/fluid/columns/0/max/1=0.04", "/probes/0/at/1=0.02",
                                              "/probes/1/at/1=0.02"};

TEST(Conservation, MassIsExactExceptWhatTheOutflowRemoved) {
  auto overrides = kCoarseSlab;
  overrides.insert(overrides.end(), {"/domain/max/0=0.25", "/domain/walls=[\"x-\", \"z-\"]",
                                     "/domain/outflow=[\"x+\"]", "/time/end=0.3"});
  const Scene s = test::load_scene("dambreak_martin_moyce", overrides);
  RunOptions opt;
  opt.threads = 2;
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  EXPECT_GT(r.particles.removed_by_outflow, 100u);  // the surge has left through x+
  EXPECT_EQ(r.particles.leaked, 0u);
  EXPECT_EQ(r.particles.fluid_final + r.particles.removed_by_outflow + r.particles.left_domain,
            r.particles.fluid);
  std::printf("conservation: %zu fluid particles, %zu removed by outflow, %zu left\n",
              r.particles.fluid, r.particles.removed_by_outflow, r.particles.fluid_final);
}

TEST(Conservation, ClosedTankKeepsEveryParticle) {
  auto overrides = kCoarseSlab;
  overrides.push_back("/time/end=0.3");
  RunOptions opt;
  opt.threads = 2;
  const RunResult r = run_scene(test::load_scene("dambreak_martin_moyce", overrides), opt);
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  EXPECT_EQ(r.particles.fluid_final, r.particles.fluid);
  EXPECT_EQ(r.particles.removed_by_outflow + r.particles.left_domain + r.particles.leaked, 0u);
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalFronts) {
  auto overrides = kCoarseSlab;
  overrides.push_back("/time/end=0.1");
  const Scene s = test::load_scene("dambreak_martin_moyce", overrides);
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const RunResult a = run_scene(s, one), b = run_scene(s, two);
  ASSERT_EQ(a.status, RunStatus::Ok);
  ASSERT_EQ(b.status, RunStatus::Ok);
  EXPECT_EQ(a.threads, 1);
  EXPECT_EQ(b.threads, 2);
  ASSERT_EQ(a.steps, b.steps);
  const auto fa = test::series_column(a.series_names, a.series, "front_x");
  const auto fb = test::series_column(b.series_names, b.series, "front_x");
  ASSERT_EQ(fa.size(), fb.size());
  EXPECT_GT(fa.back(), fa.front() + 0.02);  // the front has moved
  for (std::size_t i = 0; i < fa.size(); ++i) EXPECT_EQ(fa[i], fb[i]) << "sample " << i;  // bitwise
  const auto pa = test::series_column(a.series_names, a.series, "p_bottom");
  const auto pb = test::series_column(b.series_names, b.series, "p_bottom");
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i], pb[i]) << "sample " << i;
}

}  // namespace
}  // namespace shelter
