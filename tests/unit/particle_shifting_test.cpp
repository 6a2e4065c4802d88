// Particle shifting's concentration gradient (Lind et al. 2012, Eq. 13) summed in the same pass
// as the divergence of position: against a direct sum over every particle pair, and a run on it
// against a run with the pass of its own it replaced, bit for bit under both schemes.
#include "effects/fluid/particle_shifting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/free_surface.h"
#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

TEST(AntiClusteringWeight, IsOnePlusRTimesTheFourthPowerOfTheKernelRatio) {
  EXPECT_DOUBLE_EQ(anti_clustering_weight(1.0, 0.2), 1.2);
  EXPECT_DOUBLE_EQ(anti_clustering_weight(0.5, 0.2), 1.0 + 0.2 / 16.0);
  EXPECT_DOUBLE_EQ(anti_clustering_weight(0.0, 0.2), 1.0);
}

// On the floating box in a walled tank after a few steps (a free surface, walls and a hull in
// the supports): the pass's gradient is the sum over every pair within 2h, taken here by brute
// force.
TEST(ConcentrationGradient, IsTheDirectSumOverEveryPairWithinTheSupport) {
  const Scene s = test::load_scene(
      "floating_box", {"/fluid/scheme=\"isph\"", "/time/end=0.01", "/domain/periodic=[]",
                       R"(/domain/walls=["x-","x+","y-","y+","z-"])", "/domain/max/1=0.16"});
  RunOptions opt;
  opt.threads = 2;
  Simulation sim(s, opt);
  while (!sim.done()) sim.step();
  const SimState& st = sim.state();
  ASSERT_FALSE(st.unstable);
  const KernelWendland& k = st.kernel;
  const double w_dp = k.value(s.resolution.dp), R = ParticleShifting::kR;
  std::vector<double> div_r;
  std::vector<Eigen::Vector3d> grad_c;
  const ConcentrationGradient request{w_dp, R, &grad_c};
  position_divergence(st, div_r, nullptr, {}, &request);
  ASSERT_EQ(grad_c.size(), st.fluid.size());

  const double rho0 = st.eos.rho0();
  auto direct = [&](std::size_t i) {
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    auto add = [&](const std::vector<Eigen::Vector3d>& pos, double volume, bool fluid) {
      for (std::size_t j = 0; j < pos.size(); ++j) {
        if (fluid && j == i) continue;
        const Eigen::Vector3d r = st.fluid.pos[i] - pos[j];
        const double d = r.norm();
        if (d >= k.support()) continue;
        const double ratio = k.value(d) / w_dp;
        g += volume * (1.0 + R * std::pow(ratio, 4)) * k.gradient_over_r(d) * r;
      }
    };
    add(st.fluid.pos, st.fluid.mass / rho0, true);
    add(st.wall.pos, st.wall.mass / rho0, false);
    add(st.body.pos, st.body.mass / rho0, false);
    return g;
  };
  // A particle every few hundred, and the one whose gradient is largest (the surface or a wall).
  std::size_t largest = 0;
  for (std::size_t i = 0; i < grad_c.size(); ++i)
    if (grad_c[i].norm() > grad_c[largest].norm()) largest = i;
  ASSERT_GT(grad_c[largest].norm(), 1.0);  // 1/m: an unbalanced support, not round-off
  std::vector<std::size_t> picked{largest};
  for (std::size_t i = 0; i < grad_c.size(); i += 397) picked.push_back(i);
  for (std::size_t i : picked) {
    const Eigen::Vector3d want = direct(i);
    EXPECT_LT((grad_c[i] - want).norm(), 1e-9 * (1.0 + want.norm()))
        << i << ": " << grad_c[i].transpose() << " against " << want.transpose();
  }
}

struct ShiftedRun {
  std::vector<Eigen::Vector3d> pos;
  double shift_max = 0;
  long steps = 0;
};

ShiftedRun run_box(const std::string& scheme, bool separate_pass) {
  std::vector<std::string> set = {"/fluid/scheme=\"" + scheme + "\"", "/time/end=0.04",
                                  "/fluid/shifting=true"};
  const Scene s = test::load_scene("floating_box", set);
  RunOptions opt;
  opt.threads = 2;
  opt.shifting_pass = separate_pass;
  Simulation sim(s, opt);
  while (!sim.done()) sim.step();
  EXPECT_FALSE(sim.state().unstable) << sim.state().unstable->reason;
  std::vector<Eigen::Vector3d> pos = sim.state().fluid.pos;
  const long steps = sim.state().step;
  const RunResult r = sim.finish();
  return {pos, r.numerics.at("shifting_max_over_dp"), steps};
}

// The same neighbours in the same order with the same terms: no bit moves, under the
// incompressible scheme (whose Poisson pass sums it) and the weakly compressible one (whose
// shifting takes it from its own divergence pass).
TEST(ConcentrationGradient, SummedInTheDivergencePassMovesNoBitOfARun) {
  for (const char* scheme : {"isph", "wcsph"}) {
    const ShiftedRun fused = run_box(scheme, false);
    const ShiftedRun separate = run_box(scheme, true);
    ASSERT_GT(separate.steps, 5) << scheme;
    ASSERT_EQ(fused.steps, separate.steps) << scheme;
    EXPECT_GT(separate.shift_max, 1e-4) << scheme;  // shifting moved the particles
    ASSERT_EQ(fused.pos.size(), separate.pos.size()) << scheme;
    EXPECT_EQ(std::memcmp(fused.pos.data(), separate.pos.data(),
                          sizeof(Eigen::Vector3d) * fused.pos.size()),
              0)
        << scheme;
  }
}

}  // namespace
}  // namespace shelter
