// The moored shelter (validations 1, 3, 5, 6 and 7), run through scenes as a user runs
// them: a mass hanging from a line, the shelter pulled sideways on four and six lines, a line
// 100 times stiffer, a line that breaks, and the moored shelter in the bore against the fixed one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

RunResult run(const std::string& scene, const std::vector<std::string>& overrides = {}) {
  return test::run_preset(scene, overrides);
}

struct Oscillation {
  double mean = 0;    // mean over whole periods
  double period = 0;  // mean period
  int periods = 0;
};

// Mean and period of an oscillating signal from its upward crossings of the overall mean,
// averaging over whole periods only.
Oscillation oscillation(const std::vector<double>& t, const std::vector<double>& v) {
  double level = 0;
  for (double x : v) level += x;
  level /= v.size();
  std::vector<double> up;
  std::vector<std::size_t> at;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i - 1] < level && v[i] >= level) {
      up.push_back(t[i - 1] + (level - v[i - 1]) / (v[i] - v[i - 1]) * (t[i] - t[i - 1]));
      at.push_back(i);
    }
  Oscillation o;
  if (up.size() < 2) return o;
  o.periods = static_cast<int>(up.size()) - 1;
  o.period = (up.back() - up.front()) / o.periods;
  double sum = 0, span = 0;
  for (std::size_t i = at.front(); i < at.back(); ++i) {
    sum += 0.5 * (v[i] + v[i - 1]) * (t[i] - t[i - 1]);
    span += t[i] - t[i - 1];
  }
  o.mean = sum / span;
  return o;
}

TEST(Mooring, AHangingMassStretchesTheLineByMgOverKAndOscillatesAtItsPeriod) {
  const RunResult r = run("mooring_hanging_mass");
  const auto t = test::series_column(r.series_names, r.series, "t");
  const auto z = test::series_column(r.series_names, r.series, "z");
  const double m = 1.7, k = 298, g = 9.81;
  const Oscillation o = oscillation(t, z);
  const double stretch = z.front() - o.mean, period = 2 * M_PI * std::sqrt(m / k);
  std::printf(
      "hanging mass: stretch %.5f m (m g / k %.5f, %+.2f%%), period %.5f s (theory %.5f, %+.3f%%), "
      "%d periods\n",
      stretch, m * g / k, 100 * (stretch / (m * g / k) - 1), o.period, period,
      100 * (o.period / period - 1), o.periods);
  ASSERT_GE(o.periods, 3);
  EXPECT_NEAR(stretch / (m * g / k), 1.0, 0.02);
  EXPECT_NEAR(o.period / period, 1.0, 0.03);
  // No fluid: the pipeline has no SPH at all.
  for (const auto& e : r.effects_ran) {
    EXPECT_NE(e.name, "pressure_wcsph");
    EXPECT_NE(e.name, "mooring_hydrodynamics");
  }
}

double sway(const RunResult& r) {
  const auto t = test::series_column(r.series_names, r.series, "t");
  const auto y = test::series_column(r.series_names, r.series, "y");
  const Oscillation o = oscillation(t, y);
  EXPECT_GE(o.periods, 3);
  return o.mean - y.front();
}

TEST(Mooring, AHullPulledSidewaysSwaysAsTheLinearSpringSystem) {
  const double f = 1.192, k = 298;
  const RunResult four = run("mooring_sideways_pull");
  // The six-point layout: two more lines from the middle of the long sides, square to them.
  const nlohmann::json sides = nlohmann::json::parse(R"([
      {"fairlead": [0, -0.07, 0.0245], "anchor": [0.5, 0.23, 0.0245]},
      {"fairlead": [0, 0.07, 0.0245], "anchor": [0.5, 0.77, 0.0245]}])");
  nlohmann::json lines = test::scene_json("mooring_sideways_pull")["mooring"]["lines"];
  for (const auto& l : sides) lines.push_back(l);
  const RunResult six = run("mooring_sideways_pull", {"/mooring/lines=" + lines.dump()});
  const double s4 = sway(four), s6 = sway(six);
  // Lines from the corners at the height of the centre of gravity (so the pull makes no roll
  // couple), 45 degrees out: the two on the -y side stretch, k_y = 2 k sin^2 45 = k.
  // Six lines: the -y side line adds k in line with the pull.
  std::printf(
      "sideways pull: sway %.5f m on 4 lines (linear %.5f, %+.2f%%), %.5f m on 6 lines (linear "
      "%.5f, %+.2f%%)\n",
      s4, f / k, 100 * (s4 / (f / k) - 1), s6, f / (2 * k), 100 * (s6 / (f / (2 * k)) - 1));
  EXPECT_NEAR(s4 / (f / k), 1.0, 0.05);
  EXPECT_NEAR(s6 / (f / (2 * k)), 1.0, 0.05);
}

TEST(Mooring, AHundredTimesStifferLineStaysStableAndStretchesAsExpected) {
  const double k = 29800, f = 119.2;
  const RunResult base = run("mooring_sideways_pull", {"/time/end=0.3"});
  const RunResult stiff =
      run("mooring_sideways_pull",
          {"/mooring/stiffness=29800", "/shelter/applied_force/1=119.2", "/time/end=0.3"});
  const double s = sway(stiff);
  const double per_step_base = base.metrics.at("solid_substeps") / base.steps;
  const double per_step_stiff = stiff.metrics.at("solid_substeps") / stiff.steps;
  std::printf(
      "100x stiffness: sway %.6f m (linear %.6f, %+.2f%%); solid sub-steps per step %.0f against "
      "%.0f\n",
      s, f / k, 100 * (s / (f / k) - 1), per_step_stiff, per_step_base);
  EXPECT_NEAR(s / (f / k), 1.0, 0.05);
  EXPECT_GT(per_step_stiff, 8 * per_step_base);  // the sub-step shrank with sqrt(k)
}

TEST(Mooring, ALinePastItsBreakingStrainBreaksAndNotBefore) {
  // Released unstretched, the hanging mass overshoots to twice the static strain: 0.56.
  const RunResult holds =
      run("mooring_hanging_mass", {"/mooring/breaking_strain=0.6", "/time/end=0.5"});
  // With a floor under it, the shelter of the broken line falls and comes to rest there: it
  // lands at 2.3 m/s and bounces on the neoprene pad (restitution 0.73) for about 1.3 s.
  const RunResult breaks = run("mooring_hanging_mass", {"/mooring/breaking_strain=0.5",
                                                        "/domain/walls=[\"z-\"]", "/time/end=2.0"});
  const auto z = test::series_column(breaks.series_names, breaks.series, "z");
  std::printf(
      "breaking: strain limit 0.6: %g lines broken, limit 0.5: %g broken, the shelter fell from "
      "%.4f m to %.4f m\n",
      holds.metrics.at("lines_broken"), breaks.metrics.at("lines_broken"), z.front(), z.back());
  EXPECT_EQ(holds.metrics.at("lines_broken"), 0);
  EXPECT_EQ(breaks.metrics.at("lines_broken"), 1);
  EXPECT_NEAR(z.back(), 0.5 * 0.049, 1e-3);  // resting on the floor, centre half a hull height up
  bool listed = false;
  for (const auto& e : breaks.effects_ran) listed = listed || e.name == "bond_breaking";
  EXPECT_TRUE(listed);
  for (const auto& e : holds.effects_skipped) EXPECT_NE(e.name, "mooring_edem");
}

TEST(Mooring, TheMooredShelterLiftsOffDriftsAndCarriesLessToTheGroundThanTheFixedOne) {
  const RunResult fixed = run("paper_rect_fixed_quick");
  const RunResult moored = run("paper_rect_moored4_quick");
  const auto x = test::series_column(moored.series_names, moored.series, "x");
  const auto z = test::series_column(moored.series_names, moored.series, "z");
  double lift = 0, drift = 0;
  for (double v : z) lift = std::max(lift, v - z.front());
  for (double v : x) drift = std::max(drift, v - x.front());
  std::printf(
      "moored rectangular (quick): lift %.4f m, largest drift downstream %.4f m, tension_max %.3f "
      "N, support_max %.3f N, "
      "support_mean %.3f N, fx_max %.2f N, h2 %.3f m, u2 %.2f m/s\n",
      lift, drift, moored.metrics.at("tension_max"), moored.metrics.at("support_max"),
      moored.metrics.at("support_mean"), moored.metrics.at("fx_max"), moored.metrics.at("h2"),
      moored.metrics.at("u2"));
  std::printf(
      "fixed rectangular (quick): support_max %.3f N, support_mean %.3f N, fx_max %.2f N, h2 %.3f "
      "m, u2 %.2f m/s\n",
      fixed.metrics.at("support_max"), fixed.metrics.at("support_mean"), fixed.metrics.at("fx_max"),
      fixed.metrics.at("h2"), fixed.metrics.at("u2"));
  std::printf("moored rectangular (quick): pitch_max %.2f deg, surge %.4f m\n",
              moored.metrics.at("pitch_max_deg"), drift);
  EXPECT_GT(lift, 0.005);                            // the water floated it off the ground
  EXPECT_GT(drift, 0.005);                           // and pushed it downstream
  EXPECT_GT(moored.metrics.at("tension_max"), 0.1);  // where the lines held it
  EXPECT_EQ(moored.metrics.at("lines_broken"), 0);
  EXPECT_LT(moored.metrics.at("support_max"), fixed.metrics.at("support_max"));
}

// The moored quick rectangle under isph, its velocity an unknown of the Poisson solve.
// With the explicit coupling it pitched to 33 degrees; so did the monolithic one until the keel
// uplift stopped sampling the floor's Neumann pressure (keel_uplift.h), the cause of both. Against
// WCSPH at the same resolution (figures of Mooring.TheMooredShelterLiftsOff... when it ran WCSPH,
// before shelter scenes defaulted to isph:
// pitch_max 5.87 deg, surge 0.053 m, tension_max 12.2 N, lift 0.031 m; measured isph 7.07 deg,
// 0.040 m, 9.59 N), pitch, surge and tension stay within 40% of WCSPH's. The WCSPH run is not
// repeated here (its 70 s would double this test's time).
TEST(Mooring, IsphMooredQuickRectangleMovesAsWcsphWithinFortyPercent) {
  constexpr double kWcsphPitch = 5.87, kWcsphSurge = 0.053, kWcsphTension = 12.2;
  const RunResult r = run("paper_rect_moored4_quick", {"/fluid/scheme=\"isph\""});
  const auto x = test::series_column(r.series_names, r.series, "x");
  const auto z = test::series_column(r.series_names, r.series, "z");
  double lift = 0, surge = 0;
  for (double v : z) lift = std::max(lift, v - z.front());
  for (double v : x) surge = std::max(surge, v - x.front());
  const double pitch = r.metrics.at("pitch_max_deg"), tension = r.metrics.at("tension_max");
  std::printf(
      "moored rectangular (quick) isph: pitch_max %.2f deg (wcsph %.2f), surge %.4f m (%.3f), "
      "tension_max %.3f N (%.1f), lift %.4f m, fx_max %.2f N, %ld steps, %.1f s wall\n",
      pitch, kWcsphPitch, surge, kWcsphSurge, tension, kWcsphTension, lift, r.metrics.at("fx_max"),
      r.steps, r.wall_s);
  EXPECT_NEAR(pitch, kWcsphPitch, 0.4 * kWcsphPitch);
  EXPECT_NEAR(surge, kWcsphSurge, 0.4 * kWcsphSurge);
  EXPECT_NEAR(tension, kWcsphTension, 0.4 * kWcsphTension);
  EXPECT_GT(lift, 0.005);  // floated off the ground, as under WCSPH
  EXPECT_LT(lift, 0.06);   // and not thrown out of the water (0.19 m before)
  EXPECT_EQ(r.metrics.at("lines_broken"), 0);
}

}  // namespace
}  // namespace shelter
