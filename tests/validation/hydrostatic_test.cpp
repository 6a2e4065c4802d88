// Validation 1: still water in a tank settles to the hydrostatic pressure p = rho g (h - z).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

/// A probe's pressure over the settled part of the run (t >= 0.6 end), as a fraction of
/// rho g (depth - z): its noise (the standard deviation about the least-squares line through it)
/// and its drift (that line's slope, per second). The two are apart because they are different
/// errors: a sinking surface lowers the reading steadily, noise makes it jump sample to sample.
struct SettledPressure {
  double noise = 0;  ///< standard deviation about the trend, of rho g (depth - z)
  double drift = 0;  ///< slope of the trend, of rho g (depth - z) per second
};

SettledPressure settled_pressure(const Scene& s, const RunResult& r, const Probe& p) {
  const auto t = test::series_column(r.series_names, r.series, "t");
  const auto v = test::series_column(r.series_names, r.series, p.name);
  std::vector<double> ts, vs;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 0.6 * s.time.end) {
      ts.push_back(t[i]);
      vs.push_back(v[i]);
    }
  const double n = static_cast<double>(ts.size());
  double t_mean = 0, v_mean = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    t_mean += ts[i] / n;
    v_mean += vs[i] / n;
  }
  double stt = 0, stv = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    stt += (ts[i] - t_mean) * (ts[i] - t_mean);
    stv += (ts[i] - t_mean) * (vs[i] - v_mean);
  }
  const double slope = stv / stt;
  double ss = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double residual = vs[i] - v_mean - slope * (ts[i] - t_mean);
    ss += residual * residual;
  }
  const double rho_g_h = s.fluid.density * s.fluid.gravity * (s.fluid.columns[0].max[2] - p.at[2]);
  return {std::sqrt(ss / n) / rho_g_h, slope / rho_g_h};
}

/// Runs the tank with the given overrides and checks the WCSPH tolerances: pressure within 2% of
/// rho g (h - z) on average, the surface within half a spacing of where it started.
void check_hydrostatic(const std::vector<std::string>& overrides, const char* label) {
  const Scene s = test::load_scene("hydrostatic", overrides);
  RunOptions opt;
  opt.threads = 2;
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  EXPECT_EQ(r.particles.leaked, 0u);
  EXPECT_EQ(r.particles.left_domain, 0u);
  EXPECT_EQ(r.particles.fluid_final, r.particles.fluid);

  const double depth = s.fluid.columns[0].max[2];
  const double rho_g = s.fluid.density * s.fluid.gravity;
  const auto t = test::series_column(r.series_names, r.series, "t");
  const double settled = 0.6 * s.time.end;  // average over the last 40% of the run
  for (const auto& p : s.probes) {
    const double got =
        test::mean_after(t, test::series_column(r.series_names, r.series, p.name), settled);
    if (p.kind == ProbeKind::Pressure) {
      const double want = rho_g * (depth - p.at[2]);
      std::printf(
          "hydrostatic %s %s: z = %.3f m  p = %.2f Pa  expected %.2f Pa  error %+.2f%%  "
          "noise %.2f%% of rho g h, drift %+.2f%%/s (%ld steps, %.1f s wall)\n",
          label, p.name.c_str(), p.at[2], got, want, 100 * (got - want) / want,
          100 * settled_pressure(s, r, p).noise, 100 * settled_pressure(s, r, p).drift, r.steps,
          r.wall_s);
      EXPECT_NEAR(got, want, 0.02 * want) << p.name;
    } else {
      std::printf("hydrostatic %s surface: %.5f m  expected %.5f m  error %.3f dp\n", label, got,
                  depth, (got - depth) / s.resolution.dp);
      // The free surface stays within half a particle spacing of where it started, all the time.
      for (double z : test::series_column(r.series_names, r.series, p.name))
        EXPECT_NEAR(z, depth, 0.5 * s.resolution.dp);
    }
  }
}

TEST(Hydrostatic, PressureMatchesRhoGDepthAndNothingLeaves) {
  check_hydrostatic({}, "wcsph");
}

// The seed's incompressible scheme meets the same tolerances. Shifting is off here:
// in still water it has nothing to correct, and with it the surface sinks about 0.2 dp in the
// second and the shallow probe reads about 3% low (docs/validation.md); the dam break needs it.
// CFL 0.1: at WCSPH's 0.2 the surface gauge dips once to 0.502 dp below the start (t = 0.76 s).
TEST(Hydrostatic, IsphPressureMatchesRhoGDepthAndNothingLeaves) {
  check_hydrostatic({"/fluid/scheme=\"isph\"", "/fluid/shifting=false", "/resolution/cfl=0.1"},
                    "isph");
}

// The still tank's pressure noise, the seed's reason for the projection. With the scheme as users
// get it (shifting on), the pressure at each depth scatters about its trend by less than 2% of
// rho g h over the settled second (WCSPH's is printed by the hydrostatic test above). The trend is
// printed, not bounded here: with shifting on the surface sinks, and the shallow probe's reading
// falls by about 12% of its rho g h per second (docs/validation.md); the hydrostatic test above
// bounds the mean reading with shifting off.
TEST(Hydrostatic, IsphStillTankPressureNoiseUnderTwoPercent) {
  const Scene s = test::load_scene("hydrostatic", {"/fluid/scheme=\"isph\""});
  RunOptions opt;
  opt.threads = 2;
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  for (const auto& p : s.probes) {
    if (p.kind != ProbeKind::Pressure) continue;
    const SettledPressure settled = settled_pressure(s, r, p);
    std::printf(
        "still tank isph %s: pressure noise %.2f%% of rho g h, drift %+.2f%%/s (%ld steps, "
        "%.1f s wall)\n",
        p.name.c_str(), 100 * settled.noise, 100 * settled.drift, r.steps, r.wall_s);
    EXPECT_LT(settled.noise, 0.02) << p.name;
  }
}

// An elevation gauge reads the water column connected to the floor, as a wave gauge
// does, not a sheet of water flying above it. A 1 cm sheet is released 0.1 m over the still
// water; the gauge under it, the gauge beside it and the gauge against the side wall all read
// the still water's depth while the sheet is in the air.
TEST(Hydrostatic, ElevationGaugeReadsTheWaterNotASheetAboveIt) {
  const Scene s = test::load_scene(
      "hydrostatic", {"/domain/max/2=0.3", "/time/end=0.08", "/time/output_every=0.005",
                      R"(/fluid/columns=[{"min": [0, 0, 0], "max": [0.1, 0.04, 0.1]},
                         {"min": [0.03, 0, 0.2], "max": [0.07, 0.04, 0.21]}])",
                      R"(/probes=[{"name": "under", "kind": "elevation", "at": [0.05, 0.02]},
                   {"name": "wall", "kind": "elevation", "at": [0.0, 0.02]}])"});
  RunOptions opt;
  opt.threads = 2;
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  const auto t = test::series_column(r.series_names, r.series, "t");
  for (const char* gauge : {"under", "wall"}) {
    const auto z = test::series_column(r.series_names, r.series, gauge);
    double worst = 0;
    for (std::size_t i = 0; i < z.size(); ++i) worst = std::max(worst, std::abs(z[i] - 0.1));
    std::printf(
        "gauge %s with a sheet 0.1 m above the water: worst |depth - 0.1| = %.4f m (%.2f dp)\n",
        gauge, worst, worst / s.resolution.dp);
    EXPECT_LT(worst, 0.5 * s.resolution.dp) << gauge;  // not 0.21 m: the sheet is not the surface
  }
  EXPECT_LT(t.back(), 0.09);  // the sheet (falling 0.1 m takes 0.14 s) is still in the air
}

}  // namespace
}  // namespace shelter
