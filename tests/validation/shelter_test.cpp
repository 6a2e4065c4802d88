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
  const double weight_of_water =
      s.fluid.density * s.fluid.gravity * h.length * h.breadth * h.height;
  const double fz = mean_after(r, "fz", 0.1), fx = mean_after(r, "fx", 0.1);
  std::printf(
      "submerged box: Fz = %.4f N, rho g V = %.4f N (%+.2f%%), Fx = %.2e N (%.3f%% of rho g V)\n",
      fz, weight_of_water, 100 * (fz / weight_of_water - 1), fx,
      100 * std::abs(fx) / weight_of_water);
  EXPECT_NEAR(fz, weight_of_water, 0.03 * weight_of_water);
  EXPECT_LE(std::abs(fx), 0.01 * weight_of_water);
  EXPECT_NEAR(r.metrics.at("capacity_m3"), h.length * h.breadth * h.height, 1e-12);
}

struct ShapeResult {
  double fx_max, fx_mean, fx_max_star, h2, u2, wall_s;
  double toe_ritter;  ///< mean toe depth over t sqrt(g / H0) in [3.5, 5], over Ritter's 4/9 H0
};

/// The toe gauge's depth over Ritter's 4/9 H0: the gauge stands at the column's front face,
/// where Ritter's solution holds the depth at 4/9 H0 once the column has collapsed, until the
/// back wall's reflection returns (averaged over t sqrt(g/H0) in [3.5, 5]).
double toe_over_ritter(const Scene& scene, const RunResult& r) {
  const double h0 = scene.fluid.columns[0].max[2], t0 = std::sqrt(h0 / scene.fluid.gravity);
  const auto t = test::series_column(r.series_names, r.series, "t");
  const auto toe = test::series_column(r.series_names, r.series, "toe");
  double sum = 0, n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 3.5 * t0 && t[i] <= 5.0 * t0) {
      sum += toe[i];
      n += 1;
    }
  return n > 0 ? sum / n / (4.0 / 9.0 * h0) : 0.0;
}

ShapeResult shape(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const RunResult r = run(name, overrides);
  const std::string dir = std::string(SHELTER_BINARY_DIR) + "/validation";
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/" + name + ".csv", series_csv(r));
  ShapeResult s{r.metrics.at("fx_max"),
                r.metrics.at("fx_mean"),
                r.metrics.at("fx_max_star"),
                r.metrics.at("h2"),
                r.metrics.at("u2"),
                r.wall_s,
                0.0};
  // The normalised force is F / (rho g H2 A_front) with A_front = B min(d, H2).
  const Scene scene = test::load_scene(name, overrides);
  s.toe_ritter = toe_over_ritter(scene, r);
  // The momentum the wall_contact safeguard took from fluid moving into the hull is part of
  // the hull's load: positive (along the bore) and a share, not all, of its impulse.
  const double through_safeguard = r.metrics.at("hull_contact_impulse_x_ns");
  EXPECT_GT(through_safeguard, 0.0);
  EXPECT_LT(through_safeguard, r.metrics.at("fx_impulse_ns"));
  EXPECT_NEAR(r.metrics.at("hull_contact_impulse_ratio"),
              through_safeguard / r.metrics.at("fx_impulse_ns"), 1e-12);
  const Hull& hull = scene.shelter->hull;
  const double a_front = hull.breadth * std::min(hull.height, s.h2);
  EXPECT_NEAR(s.fx_max_star, s.fx_max / (1000 * 9.81 * s.h2 * a_front), 1e-9 * s.fx_max_star);
  EXPECT_LE(s.fx_max, r.metrics.at("fx_max_raw"));
  std::printf(
      "%s: fx_max %.3f N, fx_mean %.3f N, fx_max* %.3f, fx_mean* %.3f, h2 %.4f m (local %.4f), "
      "u2 %.3f m/s, toe/Ritter %.3f, through the safeguard %.1f%%, "
      "%zu fluid + %zu wall + %zu body particles, %.1f s wall\n",
      name.c_str(), s.fx_max, s.fx_mean, s.fx_max_star, r.metrics.at("fx_mean_star"), s.h2,
      r.metrics.at("h2_local"), s.u2, s.toe_ritter,
      100 * r.metrics.at("hull_contact_impulse_ratio"), r.particles.fluid, r.particles.wall,
      r.particles.body, r.wall_s);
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
    EXPECT_NEAR(s->toe_ritter, 1.0, 0.06);  // Ritter's 4/9 H0 at the toe
    // H2 is the incident bore: the hull's shape, 0.95 m downstream, does not change it.
    EXPECT_NEAR(s->h2, rect.h2, 0.03 * rect.h2);
  }
  EXPECT_LT(stream.fx_max, rect.fx_max);
  EXPECT_LT(stream.fx_mean, 0.75 * rect.fx_mean);
  std::printf("ordering (fx_mean): rect %.3f, trap %.3f, stream %.3f N\n", rect.fx_mean,
              trap.fx_mean, stream.fx_mean);

  const ShapeResult fine =
      shape("paper_rect_fixed_quick", {"/resolution/dp=0.02", "/resolution/dp_body=0.008"});
  const double change = (fine.fx_max - rect.fx_max) / fine.fx_max;
  std::printf(
      "rect fx_max: dp 0.025 -> %.3f N (%.1f s), dp 0.02 -> %.3f N (%.1f s), change %+.1f%%\n",
      rect.fx_max, rect.wall_s, fine.fx_max, fine.wall_s, 100 * change);
  EXPECT_GT(fine.fx_mean, 0.0);
  EXPECT_LT(std::abs(change), 0.5);  // same physics at both resolutions: not a factor apart
}

/// Scatter of Fx about its own 20 ms running mean after the impact, over the mean force: the
/// high-frequency content of the force history (the seed's Fig. 18 discusses it).
double force_scatter(const RunResult& r) {
  const auto t = test::series_column(r.series_names, r.series, "t");
  const auto fx = test::series_column(r.series_names, r.series, "fx");
  const double t0 = r.metrics.at("impact_start_s");
  double sum2 = 0, sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0) continue;
    double m = 0;
    int k = 0;
    for (std::size_t j = 0; j < t.size(); ++j)
      if (std::abs(t[j] - t[i]) <= 0.01) {
        m += fx[j];
        ++k;
      }
    sum2 += std::pow(fx[i] - m / k, 2);
    sum += fx[i];
    ++n;
  }
  return n > 0 && sum > 0 ? std::sqrt(sum2 / n) / (sum / n) : 0.0;
}

// The fixed rectangle under both schemes at the quick resolution. The bore that
// reaches the hull must be Ritter's (it is the water column's, not the scheme's); the
// incompressible force is the smoother one, its raw peak nearer its 10 ms filtered peak. The
// forces themselves are printed: ISPH's peak and mean lie well below WCSPH's at this spacing
// and near WCSPH's finest (docs/validation.md §9), so no band around WCSPH's is asserted.
TEST(FixedShelter, IsphSameBoreSmootherForceThanWcsph) {
  const RunResult w = test::run_preset("paper_rect_fixed_quick", {"/fluid/scheme=\"wcsph\""});
  const RunResult i = test::run_preset("paper_rect_fixed_quick", {"/fluid/scheme=\"isph\""});
  const double hf_w = force_scatter(w), hf_i = force_scatter(i);
  for (const auto* r : {&w, &i})
    std::printf(
        "rect quick %s: fx_max %.2f N (raw %.2f N), fx_mean %.2f N, h2 %.4f m, u2 %.3f m/s, "
        "high-frequency scatter %.2f of the mean, %ld steps, %.1f s wall\n",
        r == &w ? "wcsph" : "isph", r->metrics.at("fx_max"), r->metrics.at("fx_max_raw"),
        r->metrics.at("fx_mean"), r->metrics.at("h2"), r->metrics.at("u2"), r == &w ? hf_w : hf_i,
        r->steps, r->wall_s);
  // The bore is Ritter's under both schemes (the WCSPH shape test's bound).
  const Scene scene = test::load_scene("paper_rect_fixed_quick");
  for (const auto* r : {&w, &i})
    EXPECT_NEAR(toe_over_ritter(scene, *r), 1.0, 0.06) << (r == &w ? "wcsph" : "isph");
  EXPECT_GT(i.metrics.at("fx_mean"), 0.0);
  EXPECT_GE(i.metrics.at("fx_max"), i.metrics.at("fx_mean"));
  EXPECT_LT(i.metrics.at("fx_max_raw") / i.metrics.at("fx_max"),
            w.metrics.at("fx_max_raw") / w.metrics.at("fx_max"));
  EXPECT_LT(hf_i, hf_w);
  // The safeguard's share is the hull's edges, as docs/validation.md section 11 fits it: each
  // vertical edge's strip 2 dp / B and an overtopped top's dp / H, weighed 30.6% and 16.0% under
  // ISPH (intercept -0.3%), 45.6% and 35.6% under WCSPH (intercept 9.9%, the diffusion's drain of
  // the face). A boundary that let water through the faces would read well above its line.
  const Hull& hull = scene.shelter->hull;
  const double dp = scene.resolution.dp;
  const double width = scene.domain.box.max[1] - scene.domain.box.min[1];
  const double e_v = hull.breadth < width ? 2 * dp / hull.breadth : 0.0;
  auto e_t = [&](const RunResult& r) {
    return hull.height < 2 * r.metrics.at("h2") ? dp / hull.height : 0.0;
  };
  const double law_i = -0.003 + 0.306 * e_v + 0.160 * e_t(i);
  const double law_w = 0.099 + 0.456 * e_v + 0.356 * e_t(w);
  const double share_i = i.metrics.at("hull_contact_impulse_ratio");
  const double share_w = w.metrics.at("hull_contact_impulse_ratio");
  std::printf("safeguard share: isph %.1f%% (edge law %.1f%%), wcsph %.1f%% (edge law %.1f%%)\n",
              100 * share_i, 100 * law_i, 100 * share_w, 100 * law_w);
  EXPECT_NEAR(share_i, law_i, 0.03);
  EXPECT_NEAR(share_w, law_w, 0.04);
}

// The hull's boundary condition on a face the flow does not turn round: the quick rectangle
// widened to span the channel (0.5 m, between the free-slip side walls) and raised above the
// reflected bore (0.2 m), so that its bow is a wall with no edge in the water. Under ISPH the
// pressure then holds the water off the face and the wall_contact safeguard carries under 2% of
// the impulse (0.8% measured). On the seed's 0.14 m x 0.049 m bow it carries 19.5%: the share
// comes from the edges, about 31% x 2 dp / B from the vertical ones and 16% x dp / H from an
// overtopped top (docs/validation.md section 11, "Where the share comes from",
// scripts/study_edge_share). A boundary that lets water through its faces fails here.
TEST(FixedShelter, IsphFaceWithoutEdgesHoldsTheWaterOffWithoutTheSafeguard) {
  const RunResult r =
      run("paper_rect_fixed_quick",
          {"/fluid/scheme=\"isph\"", "/shelter/hull/breadth=0.5", "/shelter/hull/height=0.2"});
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  const double share = r.metrics.at("hull_contact_impulse_ratio");
  std::printf(
      "isph wall across the channel: safeguard %.2f%% of the impulse (%.3f of %.2f N s), "
      "fx_mean %.2f N, fx_max %.2f N, %zu corrections, %.1f s wall\n",
      100 * share, r.metrics.at("hull_contact_impulse_x_ns"), r.metrics.at("fx_impulse_ns"),
      r.metrics.at("fx_mean"), r.metrics.at("fx_max"), r.particles.wall_contact_corrections,
      r.wall_s);
  // The whole column's bore reached the face: several times the seed hull's 4.6 N s.
  EXPECT_GT(r.metrics.at("fx_impulse_ns"), 20.0);
  EXPECT_GE(share, 0.0);
  EXPECT_LT(share, 0.02);
}

}  // namespace
}  // namespace shelter
