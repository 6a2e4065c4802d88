// The hull's load read off the fluid's side (fluid_body_force's reaction mode) against the pass
// over the hull's own particles it replaced under WCSPH: the same force and moment on the same
// state, in double to round-off and in single to float round-off, and the same bits on one or
// two threads.
#include <gtest/gtest.h>

#include <string>

#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

struct Load {
  Eigen::Vector3d force, moment;
  long steps;
};

/// The load after the first step (whole_run false) or at the end of a run to `end` seconds.
Load run_floating_box(const std::string& precision, bool body_force_pass, int threads, double end,
                      bool whole_run) {
  const Scene s = test::load_scene(
      "floating_box", {"/fluid/scheme=\"wcsph\"", "/resolution/precision=\"" + precision + "\"",
                       "/time/end=" + std::to_string(end)});
  RunOptions opt;
  opt.threads = threads;
  opt.body_force_pass = body_force_pass;
  Simulation sim(s, opt);
  sim.step();  // the first force pass sees the scene as built, whichever path runs
  const Load first{sim.state().body_force, sim.state().body_moment, 1};
  if (!whole_run) return first;
  while (!sim.done()) sim.step();
  EXPECT_FALSE(sim.state().unstable);
  return Load{sim.state().body_force, sim.state().body_moment, sim.state().step};
}

// On the first step both paths see one state, so they differ by the order of the sum alone
// (and, in single precision, by the float pair terms against the pass's double ones).
TEST(HullLoad, TheFluidsReactionGivesTheHullPassesForceAndMomentOnOneState) {
  for (const char* precision : {"double", "single"}) {
    const Load pass = run_floating_box(precision, true, 2, 0.015, false);
    const Load reaction = run_floating_box(precision, false, 2, 0.015, false);
    // The box starts 1 cm too deep in still water: its first load is buoyancy above its weight.
    ASSERT_GT(pass.force.z(), 1.0) << precision;
    // Measured: 1.2e-15 (double) and 3.6e-7 (single) of the force, 7e-15 and 1.9e-6 of the
    // moment (the first step's small pitching moment).
    const bool dbl = std::string(precision) == "double";
    EXPECT_LT((reaction.force - pass.force).norm(), (dbl ? 1e-12 : 2e-6) * pass.force.norm())
        << precision << ": " << reaction.force.transpose() << " against " << pass.force.transpose();
    ASSERT_GT(pass.moment.norm(), 1e-3 * pass.force.norm()) << precision;
    EXPECT_LT((reaction.moment - pass.moment).norm(), (dbl ? 1e-12 : 1e-5) * pass.moment.norm())
        << precision << ": " << reaction.moment.transpose() << " against "
        << pass.moment.transpose();
  }
}

// Over a run the two trajectories part at round-off; the reaction's sum is taken in index
// order on one thread, so the thread count moves no bit of it.
TEST(HullLoad, TheReactionFollowsThePassOverARunAndIsThreadCountIndependent) {
  const Load pass = run_floating_box("single", true, 2, 0.015, true);
  const Load two = run_floating_box("single", false, 2, 0.015, true);
  const Load one = run_floating_box("single", false, 1, 0.015, true);
  ASSERT_GT(two.steps, 50);
  EXPECT_LT((two.force - pass.force).norm(), 1e-5 * pass.force.norm())
      << two.force.transpose() << " against " << pass.force.transpose();
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(one.force[a], two.force[a]) << a;
    EXPECT_EQ(one.moment[a], two.moment[a]) << a;
  }
}

}  // namespace
}  // namespace shelter
