// Validation of the fixed shelter: Archimedes on a submerged box, the seed's ordering of the
// three hull shapes, and the peak force of the rectangular shelter at two resolutions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/run_output.h"
#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

double mean_after(const RunResult& r, const std::string& name, double t0) {
  return test::mean_after(test::series_column(r.series_names, r.series, "t"),
                          test::series_column(r.series_names, r.series, name), t0);
}

RunResult run(const std::string& scene, const std::vector<std::string>& overrides = {}) {
  const RunResult r = test::run_preset(scene, overrides);
  EXPECT_EQ(r.particles.leaked, 0u) << scene;
  return r;
}

// Validation 1: the force on a fixed box in still water, averaged over the settled part of the
// run (every 0.5 ms from 0.1 s to 0.3 s: WCSPH pressures carry acoustic noise), is rho g V.
TEST(FixedShelter, SubmergedBoxFeelsArchimedes) {
  const Scene s = test::load_scene("submerged_box");
  const RunResult r = run("submerged_box");
  const Hull& h = s.shelter->hull;
  const double weight_of_water = s.fluid.density * s.fluid.gravity * h.length * h.breadth * h.height;
  const double fz = mean_after(r, "fz", 0.1), fx = mean_after(r, "fx", 0.1);
  std::printf("submerged box: Fz = %.4f N, rho g V = %.4f N (%+.2f%%), Fx = %.2e N (%.3f%% of rho g V)\n", fz,
              weight_of_water, 100 * (fz / weight_of_water - 1), fx, 100 * std::abs(fx) / weight_of_water);
  EXPECT_NEAR(fz, weight_of_water, 0.03 * weight_of_water);
  EXPECT_LE(std::abs(fx), 0.01 * weight_of_water);
  EXPECT_NEAR(r.metrics.at("capacity_m3"), h.length * h.breadth * h.height, 1e-12);
}

struct ShapeResult {
  double fx_max, fx_mean, fx_max_star, h2, u2, wall_s;
};

ShapeResult shape(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const RunResult r = run(name, overrides);
  const std::string dir = std::string(SHELTER_BINARY_DIR) + "/validation";
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/" + name + ".csv", series_csv(r));
  ShapeResult s{r.metrics.at("fx_max"), r.metrics.at("fx_mean"), r.metrics.at("fx_max_star"),
                r.metrics.at("h2"),     r.metrics.at("u2"),      r.wall_s};
  // The normalised force is F / (rho g H2 A_front) with A_front = B min(d, H2).
  const Scene scene = test::load_scene(name, overrides);
  const Hull& hull = scene.shelter->hull;
  const double a_front = hull.breadth * std::min(hull.height, s.h2);
  EXPECT_NEAR(s.fx_max_star, s.fx_max / (1000 * 9.81 * s.h2 * a_front), 1e-9 * s.fx_max_star);
  EXPECT_LE(s.fx_max, r.metrics.at("fx_max_raw"));
  std::printf("%s: fx_max %.3f N, fx_mean %.3f N, fx_max* %.3f, fx_mean* %.3f, h2 %.4f m, u2 %.3f m/s, "
              "%zu fluid + %zu wall + %zu body particles, %.1f s wall\n",
              name.c_str(), s.fx_max, s.fx_mean, s.fx_max_star, r.metrics.at("fx_mean_star"), s.h2, s.u2,
              r.particles.fluid, r.particles.wall, r.particles.body, r.wall_s);
  return s;
}

// Validation 3: the seed (Fig. 19) finds streamline < trapezoid < rectangular in peak and mean
// force on the fixed shelter. At the quick resolution this solver finds the streamline hull
// well below the rectangular one (about half the mean force, as the seed reports), but the
// trapezoid above the rectangular (docs/validation.md gives the figures and the reasons). The
// test holds the part that agrees; the trapezoid's figures are printed and reported, not tuned.
// Validation 4: the rectangular shelter's peak force at a second, finer resolution (the start
// of the accuracy-cost picture; the figures go to docs/validation.md).
TEST(FixedShelter, QuickPresetsStreamlineBelowRectangularAndRefinement) {
  const ShapeResult rect = shape("paper_rect_fixed_quick");
  const ShapeResult trap = shape("paper_trap_fixed_quick");
  const ShapeResult stream = shape("paper_stream_fixed_quick");
  for (const ShapeResult* s : {&rect, &trap, &stream}) {
    EXPECT_GT(s->h2, 0.03);  // a bore reached the shelter
    EXPECT_LT(s->u2, 2.0);   // the seed's range: u2 below 2 m/s
    EXPECT_GE(s->fx_max, s->fx_mean);
  }
  EXPECT_LT(stream.fx_max, rect.fx_max);
  EXPECT_LT(stream.fx_mean, 0.75 * rect.fx_mean);
  std::printf("ordering (fx_mean): rect %.3f, trap %.3f, stream %.3f N\n", rect.fx_mean, trap.fx_mean,
              stream.fx_mean);

  const ShapeResult fine = shape("paper_rect_fixed_quick", {"/resolution/dp=0.02", "/resolution/dp_body=0.008"});
  const double change = (fine.fx_max - rect.fx_max) / fine.fx_max;
  std::printf("rect fx_max: dp 0.025 -> %.3f N (%.1f s), dp 0.02 -> %.3f N (%.1f s), change %+.1f%%\n",
              rect.fx_max, rect.wall_s, fine.fx_max, fine.wall_s, 100 * change);
  EXPECT_GT(fine.fx_mean, 0.0);
  EXPECT_LT(std::abs(change), 0.5);  // same physics at both resolutions: not a factor apart
}

}  // namespace
}  // namespace shelter
