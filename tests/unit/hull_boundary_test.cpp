// The hull's boundary pressure: the first-order ghost-node fit (resolution.hull_boundary =
// "first_order") continues a linearly rising fluid pressure into the hull, where Adami's kernel
// average reads it low; on a thin sheet of fluid it falls back to the average plus the
// hydrostatic rise; and a scene names the option or is refused, by field.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "effects/body/body_boundary_adami.h"
#include "effects/walls/wall_boundary_adami.h"
#include "scene/scene_json.h"

namespace shelter {
namespace {

constexpr double kDp = 0.01, kH = 1.3 * kDp, kRho0 = 1000, kC0 = 20, kG = 9.81;
constexpr double kFace = 0.1;  // the hull's face, x = kFace; the hull lies beyond it

/// The fluid pressure the tests lay: rising towards the face as in a stagnation zone, plus
/// hydrostatics.
double laid_pressure(const Eigen::Vector3d& x) {
  return 2000 + 30000 * x.x() + 9810 * (0.1 - x.z());
}

/// Jittered fluid in x < kFace (only `layers` thick when given), three layers of hull particles
/// behind the face with their ghosts mirrored across it, sorted and binned.
SimState face_state(int layers = 0) {
  SimState st(kH, kRho0, kC0, kG);
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> fluid, body;
  const double x_start = layers > 0 ? kFace - layers * kDp + 0.5 * kDp : 0.005;
  for (double z = 0.005; z < 0.1; z += kDp)
    for (double y = 0.005; y < 0.1; y += kDp)
      for (double x = x_start; x < kFace; x += kDp)
        fluid.emplace_back(x + 0.15 * kDp * u(rng), y + 0.15 * kDp * u(rng),
                           z + 0.15 * kDp * u(rng));
  for (double z = 0.005; z < 0.1; z += kDp)
    for (double y = 0.005; y < 0.1; y += kDp)
      for (double x = kFace + 0.5 * kDp; x < kFace + 3 * kDp; x += kDp) body.emplace_back(x, y, z);
  st.geometry =
      GridGeometry::covering(Eigen::Vector3d(-0.05, -0.05, -0.05), Eigen::Vector3d(0.2, 0.15, 0.15),
                             st.kernel.support(), {false, false, false}, 1);
  std::vector<std::uint32_t> order, cells, counts;
  for (auto* pos : {&fluid, &body}) {
    CellGrid::sort_order(st.geometry, *pos, order, cells, counts);
    permute_field(*pos, order);
    (pos == &fluid ? st.fluid_grid : st.body_grid).bin_sorted(st.geometry, *pos);
  }
  st.fluid.resize(fluid.size());
  st.fluid.mass = kRho0 * kDp * kDp * kDp;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    st.fluid.pos[i] = fluid[i];
    st.fluid.p[i] = laid_pressure(fluid[i]);
    st.fluid.rho[i] = st.eos.density(st.fluid.p[i]);
  }
  WallParticles& b = st.body;
  b.pos = body;
  b.mass = st.fluid.mass;
  b.p.assign(body.size(), 0.0);
  b.rho.assign(body.size(), kRho0);
  for (const auto& x : body) b.ghost.emplace_back(-2.0 * (x.x() - kFace), 0.0, 0.0);
  return st;
}

/// Whether a hull particle's ghost sees fluid all round (away from the box's edges).
bool well_inside(const Eigen::Vector3d& x) {
  return x.y() > 0.035 && x.y() < 0.065 && x.z() > 0.035 && x.z() < 0.065;
}

TEST(HullBoundary, TheGhostNodeFitContinuesARisingPressureIntoTheHullWhereAdamisAverageReadsLow) {
  SimState fit = face_state(), average = face_state();
  ghost_node_pressure(fit, fit.body);
  adami_boundary_pressure(average, average.body, false);
  int checked = 0;
  double worst_fit = 0, least_shortfall = 1e300;
  for (std::size_t i = 0; i < fit.body.size(); ++i) {
    const Eigen::Vector3d& x = fit.body.pos[i];
    if (!well_inside(x)) continue;
    ++checked;
    const double exact = laid_pressure(x);
    worst_fit = std::max(worst_fit, std::abs(fit.body.p[i] - exact) / exact);
    least_shortfall = std::min(least_shortfall, (exact - average.body.p[i]) / exact);
    EXPECT_NEAR(fit.body.rho[i], fit.eos.density(fit.body.p[i]), 1e-9);
  }
  ASSERT_GE(checked, 12);
  std::printf("fit error %.2e, Adami shortfall at least %.1f%%\n", worst_fit,
              100 * least_shortfall);
  // A linear field is fitted exactly, however the fluid is jittered: only rounding remains.
  EXPECT_LT(worst_fit, 1e-9);
  // Adami's average sees the fluid up to 2h behind the face and misses the rise: here
  // 30 kPa/m over about h, 5.1% of the face pressure at the least (measured 2026-12-21).
  EXPECT_GT(least_shortfall, 0.03);
}

TEST(HullBoundary, OnAThinSheetTheFitFallsBackToTheAverageAtTheGhostPlusHydrostatics) {
  SimState st = face_state(1);  // one layer of fluid on the face: no spread along x
  ghost_node_pressure(st, st.body);
  int checked = 0;
  for (std::size_t i = 0; i < st.body.size(); ++i) {
    const Eigen::Vector3d& x = st.body.pos[i];
    if (!well_inside(x)) continue;
    const Eigen::Vector3d ghost = x + st.body.ghost[i];
    double sum_w = 0, sum_wp = 0;
    for (std::size_t j = 0; j < st.fluid.size(); ++j) {
      const double r = (st.fluid.pos[j] - ghost).norm();
      if (r >= st.kernel.support()) continue;
      const double w = st.kernel.value(r) / st.fluid.rho[j];
      sum_w += w;
      sum_wp += w * st.fluid.p[j];
    }
    if (sum_w == 0) continue;
    ++checked;
    const double expected = sum_wp / sum_w + kRho0 * kG * (ghost.z() - x.z());
    EXPECT_NEAR(st.body.p[i], expected, 1e-9 * expected) << "at x = " << x.transpose();
  }
  EXPECT_GT(checked, 5);
}

TEST(HullBoundary, ASceneNamesTheHullBoundaryOrIsRefusedByField) {
  const std::string base = R"({"domain": {"min": [0,0,0], "max": [1,0.5,0.3]},
    "fluid": {"columns": [{"min": [0,0,0], "max": [0.3,0.5,0.2]}]},
    "resolution": {"dp": 0.05, "hull_boundary": )";
  const Scene fo = parse_scene(nlohmann::json::parse(base + R"("first_order"}})"));
  EXPECT_EQ(fo.resolution.hull_boundary, "first_order");
  const Scene plain = parse_scene(nlohmann::json::parse(
      R"({"domain": {"min": [0,0,0], "max": [1,0.5,0.3]}, "fluid": {"columns": [{"min": [0,0,0], "max": [0.3,0.5,0.2]}]}, "resolution": {"dp": 0.05}})"));
  EXPECT_EQ(plain.resolution.hull_boundary, "adami");
  // The default is not written, so scenes that leave it out keep their hashes.
  const Scene named_default = parse_scene(nlohmann::json::parse(base + R"("adami"}})"));
  EXPECT_EQ(named_default.hash, plain.hash);
  EXPECT_NE(fo.hash, plain.hash);
  try {
    parse_scene(nlohmann::json::parse(base + R"("mirror"}})"));
    FAIL() << "an unknown hull boundary was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/resolution/hull_boundary"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("mirror"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shelter
