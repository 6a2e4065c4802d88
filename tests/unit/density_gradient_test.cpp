// The renormalised density gradient (Antuono et al. 2010, Eq. 6) that the renormalised density
// diffusion subtracts: exact for a linear field in the bulk, at a free face and along an edge of a
// block of fluid (where the support is truncated), the hydrostatic gradient where the
// renormalisation matrix is near singular (a corner, a lone particle), the same on 1 and 2 threads,
// and AVX-512 equal to the portable build where the CPU has it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/float_passes.h"
#include "core/pair_kernel.h"
#include "scene/scene_json.h"

namespace shelter {
namespace {

constexpr double kDp = 0.01, kH = 1.3 * kDp, kRho0 = 1000, kC0 = 20, kG = 9.81;
/// The field's gradient (kg/m^4): a stagnation-like rise towards +x and a hydrostatic-like one
/// downwards, about 1% of rho0 over the block.
const Eigen::Vector3d kSlope(60.0, -25.0, -40.0);

/// A jittered block of fluid 10 x 8 x 9 spacings with density rho0 + kSlope . x, plus one lone
/// particle far from it (a splash), sorted and binned as the solver does.
SimState linear_block(unsigned seed) {
  SimState st(kH, kRho0, kC0, kG);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> fluid;
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 10; ++i)
        fluid.emplace_back(0.05 + kDp * (i + 0.2 * u(rng)), 0.05 + kDp * (j + 0.2 * u(rng)),
                           0.05 + kDp * (k + 0.2 * u(rng)));
  fluid.emplace_back(0.3, 0.3, 0.3);  // the splash
  st.geometry = GridGeometry::covering(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.4, 0.4, 0.4),
                                       st.kernel.support(), {false, false, false}, 2);
  std::vector<std::uint32_t> order, cells, counts;
  CellGrid::sort_order(st.geometry, fluid, order, cells, counts);
  permute_field(fluid, order);
  st.fluid_grid.bin_sorted(st.geometry, fluid);
  st.fluid.resize(fluid.size());
  st.fluid.mass = kRho0 * kDp * kDp * kDp;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    st.fluid.pos[i] = fluid[i];
    st.fluid.rho[i] = kRho0 + kSlope.dot(fluid[i] - Eigen::Vector3d(0.1, 0.1, 0.1));
    st.fluid.p[i] = st.eos.pressure(st.fluid.rho[i]);
  }
  load_fluid_f32(st);
  return st;
}

Eigen::Vector3d gradient(const SimState& st, std::size_t i) {
  const FloatFluid& f = st.fluid_f32;
  return Eigen::Vector3d(f.grad_x[i], f.grad_y[i], f.grad_z[i]);
}

TEST(DensityGradient, IsExactForALinearFieldInTheBulkAtAFaceAndAlongAnEdge) {
  for (const FloatBuild& b : float_builds()) {
    SCOPED_TRACE(b.name);
    SimState st = linear_block(7);
    density_gradient_f32(st, b);
    const FluidParticles& f = st.fluid;
    const Eigen::Vector3d hydrostatic(0, 0, -kRho0 * kG / (kC0 * kC0));
    int bulk = 0, face = 0, edge_exact = 0, edge_fallback = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Eigen::Vector3d x = f.pos[i];
      if (x.x() > 0.25) continue;  // the splash is checked below
      const int faces = (x.x() < 0.053) + (x.x() > 0.137) + (x.y() < 0.053) + (x.y() > 0.117) +
                        (x.z() < 0.053) + (x.z() > 0.127);
      // Float sums of differences of ~1 kg/m^3 over ~50 neighbours: a few 1e-4 of the slope.
      const bool exact = (gradient(st, i) - kSlope).norm() < 2e-3 * kSlope.norm();
      if (faces <= 1) {
        EXPECT_TRUE(exact) << "particle at " << x.transpose() << ": "
                           << gradient(st, i).transpose();
        (faces == 0 ? bulk : face)++;
      } else if (exact) {
        ++edge_exact;
      } else {
        // A corner's matrix is near singular: the hydrostatic gradient stands in.
        EXPECT_LT((gradient(st, i) - hydrostatic).norm(), 1e-6 * hydrostatic.norm())
            << x.transpose();
        ++edge_fallback;
      }
    }
    EXPECT_GT(bulk, 100);
    EXPECT_GT(face, 100);
    EXPECT_GT(edge_exact, 20);  // edges (a quarter of the support) are still renormalised
    EXPECT_GT(edge_fallback, 0);
  }
}

TEST(DensityGradient, FallsBackToTheHydrostaticGradientForALoneParticle) {
  SimState st = linear_block(11);
  density_gradient_f32(st, best_float_build());
  std::size_t lone = 0;
  for (std::size_t i = 0; i < st.fluid.size(); ++i)
    if (st.fluid.pos[i].x() > 0.25) lone = i;
  const Eigen::Vector3d hydrostatic(0, 0, -kRho0 * kG / (kC0 * kC0));
  EXPECT_LT((gradient(st, lone) - hydrostatic).norm(), 1e-6 * hydrostatic.norm());
}

TEST(DensityGradient, IsThreadCountIndependentAndTheSameInEveryBuild) {
  SimState st = linear_block(3);
  st.threads = 1;
  density_gradient_f32(st, portable_float_build());
  const FloatFluid one = st.fluid_f32;
  for (const FloatBuild& b : float_builds()) {
    st.threads = 1;
    density_gradient_f32(st, b);
    const FloatFluid first = st.fluid_f32;
    st.threads = 2;
    density_gradient_f32(st, b);
    EXPECT_EQ(first.grad_x, st.fluid_f32.grad_x) << b.name;
    EXPECT_EQ(first.grad_z, st.fluid_f32.grad_z) << b.name;
    for (std::size_t i = 0; i < st.fluid.size(); ++i)
      EXPECT_LT(
          (gradient(st, i) - Eigen::Vector3d(one.grad_x[i], one.grad_y[i], one.grad_z[i])).norm(),
          1e-3 * kSlope.norm())
          << b.name;
  }
}

TEST(DensityGradient, ASceneNamesTheDiffusionGradientOrIsRefusedByField) {
  const std::string head = R"({"domain": {"min": [0,0,0], "max": [1,0.5,0.3]},
    "fluid": {"columns": [{"min": [0,0,0], "max": [0.3,0.5,0.2]}], "diffusion_gradient": )";
  const Scene renorm =
      parse_scene(nlohmann::json::parse(head + R"("renormalised"}, "resolution": {"dp": 0.05}})"));
  EXPECT_EQ(renorm.fluid.diffusion_gradient, "renormalised");
  const Scene plain = parse_scene(nlohmann::json::parse(
      R"({"domain": {"min": [0,0,0], "max": [1,0.5,0.3]}, "fluid": {"columns": [{"min": [0,0,0], "max": [0.3,0.5,0.2]}]}, "resolution": {"dp": 0.05}})"));
  EXPECT_EQ(plain.fluid.diffusion_gradient, "hydrostatic");
  // The default is not written, so scenes that leave it out keep their hashes.
  EXPECT_EQ(
      parse_scene(nlohmann::json::parse(head + R"("hydrostatic"}, "resolution": {"dp": 0.05}})"))
          .hash,
      plain.hash);
  EXPECT_NE(renorm.hash, plain.hash);
  auto refused = [&](const std::string& tail, const std::string& field, const std::string& word) {
    try {
      parse_scene(nlohmann::json::parse(head + tail));
      ADD_FAILURE() << "accepted: " << tail;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  refused(R"("linear"}, "resolution": {"dp": 0.05}})", "/fluid/diffusion_gradient", "linear");
  refused(R"("renormalised"}, "resolution": {"dp": 0.05, "precision": "double"}})",
          "/fluid/diffusion_gradient", "single");
}

}  // namespace
}  // namespace shelter
