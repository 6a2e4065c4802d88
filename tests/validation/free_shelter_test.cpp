// The free shelter: at rest on dry ground, dropped onto it, and floating (validation 2: a box of
// density 500 kg/m^3 settles to the Archimedes draft and its heave decays).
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

double range_after(const std::vector<double>& t, const std::vector<double>& v, double t0) {
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) {
      lo = std::min(lo, v[i]);
      hi = std::max(hi, v[i]);
    }
  return hi - lo;
}

TEST(FreeShelter, RestsOnDryGroundWithoutDriftOrJitter) {
  const RunResult r = run("shelter_on_ground");
  const auto t = test::series_column(r.series_names, r.series, "t");
  double drift = 0, sink = 0;
  for (const char* c : {"x", "y"}) {
    const auto v = test::series_column(r.series_names, r.series, c);
    for (double x : v) drift = std::max(drift, std::abs(x - v.front()));
  }
  const auto z = test::series_column(r.series_names, r.series, "z");
  for (double x : z) sink = std::max(sink, std::abs(x - z.front()));
  std::printf(
      "on ground: horizontal drift %.3g m, sink %.3g m, z range over the last 0.5 s %.3g m\n",
      drift, sink, range_after(t, z, 0.5));
  EXPECT_LT(drift, 1e-4);
  EXPECT_LT(sink, 1e-4);
  EXPECT_LT(range_after(t, z, 0.5), 1e-7);  // no jitter once settled
  EXPECT_LT(r.metrics.at("pitch_max_deg"), 0.01);
}

TEST(FreeShelter, DroppedFromOneCentimetreSettles) {
  const RunResult rest = run("shelter_on_ground", {"/time/end=0.2"});
  const RunResult drop = run("shelter_on_ground", {"/shelter/elevation=0.01"});
  const double z_rest = test::series_column(rest.series_names, rest.series, "z").back();
  const auto t = test::series_column(drop.series_names, drop.series, "t");
  const auto z = test::series_column(drop.series_names, drop.series, "z");
  std::printf("drop: final z %.6f m, resting z %.6f m, impact %.2f g\n", z.back(), z_rest,
              drop.metrics.at("az_max_g"));
  EXPECT_NEAR(z.back(), z_rest, 1e-5);
  EXPECT_LT(range_after(t, z, 0.7), 1e-7);
  EXPECT_GT(drop.metrics.at("az_max_g"), 0.9);  // it fell (1 g) and was stopped by the ground
}

// The landing a motion sensor reads (through the 10 Hz low-pass) is set by the
// momentum the ground takes, not by the contact law: halving or doubling the pad's stiffness
// moves the peak deceleration of a hull dropped 1 cm by under 10%. The raw peak, set by the
// contact's frequency, moves by about sqrt(2) and is printed for contrast.
TEST(FreeShelter, LandingDecelerationDoesNotDependOnTheContactStiffness) {
  const std::vector<std::string> drop = {"/shelter/elevation=0.01", "/time/end=0.5",
                                         "/time/output_every=0.001"};
  auto landing = [&](double modulus) {
    auto o = drop;
    o.push_back("/shelter/ground_contact/modulus=" + std::to_string(modulus));
    return run("shelter_on_ground", o).metrics;
  };
  const auto base = landing(5e6), soft = landing(2.5e6), stiff = landing(1e7);
  for (const auto* m : {&soft, &base, &stiff})
    std::printf("pad modulus: az_max_g %.3f (10 Hz), %.3f (5 Hz), %.3f (20 Hz), raw %.1f g\n",
                m->at("az_max_g"), m->at("az_max_g_5hz"), m->at("az_max_g_20hz"),
                m->at("az_max_g_raw"));
  EXPECT_EQ(base.at("accel_cutoff_hz"), 10.0);
  EXPECT_GT(base.at("az_max_g"), 0.5);  // a 0.44 m/s landing, not nothing
  EXPECT_LT(std::abs(soft.at("az_max_g") / base.at("az_max_g") - 1.0), 0.1);
  EXPECT_LT(std::abs(stiff.at("az_max_g") / base.at("az_max_g") - 1.0), 0.1);
  EXPECT_GT(stiff.at("az_max_g_raw"), 1.2 * base.at("az_max_g_raw"));  // the raw peak is the law's
}

/// The floating box's settling: the draft (gauge level minus keel) over its first and last heave
/// periods, and the draft the keel's position gives against the level that volume conservation
/// leaves (the level gauge reads the free surface a fraction of a spacing low, differently per
/// scheme; the keel's position does not depend on it).
struct Settling {
  double draft_archimedes = 0, mean_first = 0, swing_first = 0, mean_last = 0, swing_last = 0;
  double keel_draft_last = 0, period = 0;
  long steps = 0;
  double wall_s = 0;
};

Settling settle_floating_box(const std::vector<std::string>& overrides, const char* label) {
  const Scene s = test::load_scene("floating_box", overrides);
  const RunResult r = run("floating_box", overrides);
  const Hull& h = s.shelter->hull;
  Settling out;
  out.draft_archimedes = s.shelter->mass / (s.fluid.density * h.length * h.breadth);
  out.steps = r.steps;
  out.wall_s = r.wall_s;
  const auto t = test::series_column(r.series_names, r.series, "t");
  const auto level = test::series_column(r.series_names, r.series, "level");
  const auto z = test::series_column(r.series_names, r.series, "z");
  std::vector<double> draft, keel;  // water level (far from the box) minus keel
  for (std::size_t i = 0; i < t.size(); ++i) {
    keel.push_back(z[i] - 0.5 * h.height);
    draft.push_back(level[i] - keel.back());
  }
  // Volume conservation: water W = L0 A - a (L0 - k0) with the box's plan a, so a keel at k
  // leaves the level (W - a k) / (A - a).
  const double area =
      (s.domain.box.max[0] - s.domain.box.min[0]) * (s.domain.box.max[1] - s.domain.box.min[1]);
  const double plan = h.length * h.breadth, l0 = *s.fluid.still_water_depth;
  const double water = l0 * area - plan * (l0 - keel.front());
  // Minima of the heave, then the mean over the last full period and the swing of each period.
  std::vector<std::size_t> minima;
  for (std::size_t i = 5; i + 5 < draft.size(); ++i) {
    bool is_min = t[i] > 0.1;
    for (std::size_t k = i - 5; k <= i + 5; ++k) is_min = is_min && draft[i] <= draft[k];
    if (is_min && (minima.empty() || t[i] - t[minima.back()] > 0.1)) minima.push_back(i);
  }
  EXPECT_GE(minima.size(), 3u) << "no heave oscillation seen";
  if (minima.size() < 3) return out;
  auto period_stats = [&](std::size_t a, std::size_t b, double& mean, double& swing) {
    double sum = 0, lo = 1e300, hi = -1e300;
    for (std::size_t i = a; i < b; ++i) {
      sum += draft[i];
      lo = std::min(lo, draft[i]);
      hi = std::max(hi, draft[i]);
    }
    mean = sum / static_cast<double>(b - a);
    swing = hi - lo;
  };
  period_stats(minima[0], minima[1], out.mean_first, out.swing_first);
  period_stats(minima[minima.size() - 2], minima.back(), out.mean_last, out.swing_last);
  double keel_sum = 0;
  for (std::size_t i = minima[minima.size() - 2]; i < minima.back(); ++i)
    keel_sum += (water - plan * keel[i]) / (area - plan) - keel[i];
  out.keel_draft_last = keel_sum / static_cast<double>(minima.back() - minima[minima.size() - 2]);
  out.period = t[minima.back()] - t[minima[minima.size() - 2]];
  std::printf(
      "floating box %s: draft %.5f m over the last period (Archimedes %.5f m, %+.1f%%), from the "
      "keel's position %.5f m (%+.1f%%), heave swing %.4f m -> %.4f m, period %.3f s, %ld steps, "
      "%.1f s wall\n",
      label, out.mean_last, out.draft_archimedes, 100 * (out.mean_last / out.draft_archimedes - 1),
      out.keel_draft_last, 100 * (out.keel_draft_last / out.draft_archimedes - 1), out.swing_first,
      out.swing_last, out.period, out.steps, out.wall_s);
  return out;
}

TEST(FreeShelter, FloatingBoxSettlesToTheArchimedesDraftAndItsHeaveDecays) {
  const Settling b = settle_floating_box({"/fluid/scheme=\"wcsph\""}, "wcsph");
  EXPECT_NEAR(b.mean_last, b.draft_archimedes, 0.05 * b.draft_archimedes);
  EXPECT_LT(b.swing_last, 0.9 * b.swing_first);
}

// Under isph the box's velocity is an unknown of the Poisson solve (monolithic
// coupling); the explicit coupling it replaced ended unstable at step 12. The box settles at
// the Archimedes draft within WCSPH's 5%, measured from the keel's position against the level
// that volume conservation leaves: the isph level gauge reads the surface 0.3 mm (0.04 dp)
// lower than WCSPH's here, which puts the gauge's draft at -6% (docs/validation.md §9).
TEST(FreeShelter, IsphFloatingBoxSettlesToTheArchimedesDraftAndItsHeaveDecays) {
  const Settling b = settle_floating_box({"/fluid/scheme=\"isph\""}, "isph");
  EXPECT_NEAR(b.keel_draft_last, b.draft_archimedes, 0.05 * b.draft_archimedes);
  EXPECT_LT(b.swing_last, 0.9 * b.swing_first);
  EXPECT_NEAR(b.period, 0.44, 0.05);  // WCSPH's heave period here, 0.444 s
}

}  // namespace
}  // namespace shelter
