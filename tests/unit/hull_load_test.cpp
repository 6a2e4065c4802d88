// The hull's load read off the fluid's side (fluid_body_force's reaction mode) against the pass
// over the hull's own particles it replaced under WCSPH: the same force and moment on the same
// state, in double to round-off and in single to float round-off, and the same bits on one or
// two threads.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

struct Load {
  Eigen::Vector3d force, moment;
  long steps;
};

/// The load after the first step (whole_run false) or at the end of a run to `end` seconds, of
/// the floating box in a walled tank twice its width, off the tank's centre line (so that it
/// rolls as well as pitches), or in its own periodic slab.
Load run_floating_box(const std::string& precision, bool body_force_pass, int threads, double end,
                      bool whole_run, bool periodic = false) {
  std::vector<std::string> set = {"/fluid/scheme=\"wcsph\"",
                                  "/resolution/precision=\"" + precision + "\"",
                                  "/time/end=" + std::to_string(end)};
  if (!periodic)
    set.insert(set.end(), {"/domain/periodic=[]", R"(/domain/walls=["x-","x+","y-","y+","z-"])",
                           "/domain/max/1=0.16", "/shelter/position/1=0.07"});
  const Scene s = test::load_scene("floating_box", set);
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
    // Measured: 4.5e-15 (double) and 2.7e-7 (single) of the force, 8e-16 and 1.0e-6 of the
    // moment (the box, off the tank's centre line, rolls and pitches).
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

// On a periodic domain a pair across the periodic face acts along the image, a period from the
// fluid particle: the moment cannot be taken there, and the pass over the hull runs instead.
TEST(HullLoad, APeriodicDomainKeepsThePassOverTheHull) {
  const Load pass = run_floating_box("single", true, 2, 0.015, false, true);
  const Load plain = run_floating_box("single", false, 2, 0.015, false, true);
  ASSERT_GT(pass.force.z(), 1.0);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(plain.force[a], pass.force[a]) << a;
    EXPECT_EQ(plain.moment[a], pass.moment[a]) << a;
  }
}

}  // namespace
}  // namespace shelter
