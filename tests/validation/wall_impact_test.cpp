// Validation 9: pressure sensors on a wall struck by a dam-break surge
// (studies/scenes/dambreak_wall_impact.json: a Martin & Moyce column released 3 a from the wall,
// sensors 1 and 3 cm above the bed), under both schemes at two resolutions. What is asserted:
// - both schemes run through the impact and the run-up to 0.3 s;
// - the incompressible signal is the smooth one: its median swing between successive outputs
//   is under a quarter of WCSPH's at each resolution;
// - the pressure impulse the 1 cm sensor receives over the 100 ms after wetting (the momentum
//   the wall takes, which the scheme must not change) agrees between the schemes within 25%;
// - ISPH's impulse at 3 cm is the same at both resolutions within 10%.
// The raw peaks and the peaks through a 5 ms sensor (a centred moving average) are printed; they
// converge in neither scheme at these spacings (docs/validation.md §9 has three resolutions).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/test_support.h"

namespace shelter {
namespace {

/// What a wall sensor read, from the first wet sample (above 50 Pa) on.
struct SensorSignal {
  double t_wet = NAN;        // time of the first wet sample (s)
  double raw_peak = 0;       // largest sample (Pa)
  double peak_5ms = 0;       // largest value through the 5 ms centred moving average (Pa)
  double median_swing = 0;   // median |p(k+1) - p(k)| between outputs (Pa)
  double impulse_100ms = 0;  // integral of p over the 100 ms after wetting (Pa s)
};

SensorSignal read_sensor(const RunResult& r, const std::string& name) {
  const auto t = test::series_column(r.series_names, r.series, "t");
  const auto p = test::series_column(r.series_names, r.series, name);
  SensorSignal s;
  std::size_t wet = 0;
  while (wet < p.size() && p[wet] <= 50) ++wet;
  if (wet + 2 >= p.size()) return s;
  s.t_wet = t[wet];
  std::vector<double> swings;
  for (std::size_t k = wet; k < p.size(); ++k) {
    s.raw_peak = std::max(s.raw_peak, p[k]);
    if (k + 1 < p.size()) swings.push_back(std::abs(p[k + 1] - p[k]));
    double sum = 0;
    int n = 0;
    for (std::size_t j = wet; j < p.size(); ++j)
      if (std::abs(t[j] - t[k]) <= 0.0025) {
        sum += p[j];
        ++n;
      }
    s.peak_5ms = std::max(s.peak_5ms, sum / n);
  }
  std::nth_element(swings.begin(), swings.begin() + swings.size() / 2, swings.end());
  s.median_swing = swings[swings.size() / 2];
  for (std::size_t k = wet == 0 ? 0 : wet - 1; k + 1 < p.size() && t[k + 1] <= s.t_wet + 0.1; ++k)
    s.impulse_100ms += 0.5 * (p[k] + p[k + 1]) * (t[k + 1] - t[k]);
  return s;
}

/// The scene at spacing dp (the slab 8 dp thick, the sensors in its middle) under `scheme`.
RunResult run_impact(double dp, const std::string& scheme) {
  char thick[32], mid[32];
  std::snprintf(thick, sizeof(thick), "%.6g", 8 * dp);
  std::snprintf(mid, sizeof(mid), "%.6g", 4 * dp);
  return test::run_preset(
      "dambreak_wall_impact",
      {"/fluid/scheme=\"" + scheme + "\"", "/resolution/dp=" + std::to_string(dp),
       std::string("/domain/max/1=") + thick, std::string("/fluid/columns/0/max/1=") + thick,
       std::string("/probes/0/at/1=") + mid, std::string("/probes/1/at/1=") + mid});
}

TEST(WallImpact, IsphSensorIsSmoothAndItsImpulseAgreesWithWcsphAtTwoResolutions) {
  double isph_impulse_3cm[2] = {0, 0};
  const double dps[2] = {0.007, 0.005};
  for (int k = 0; k < 2; ++k) {
    const RunResult w = run_impact(dps[k], "wcsph"), i = run_impact(dps[k], "isph");
    SensorSignal sw[2], si[2];
    const char* names[2] = {"p_wall_1cm", "p_wall_3cm"};
    for (int s = 0; s < 2; ++s) {
      sw[s] = read_sensor(w, names[s]);
      si[s] = read_sensor(i, names[s]);
      for (const auto* r : {&sw[s], &si[s]})
        std::printf(
            "dp %.4g %s %s: wet at %.4f s, raw peak %.0f Pa, 5 ms peak %.0f Pa, median "
            "swing %.0f Pa, impulse over 100 ms %.2f Pa s\n",
            dps[k], r == &sw[s] ? "wcsph" : "isph ", names[s], r->t_wet, r->raw_peak, r->peak_5ms,
            r->median_swing, r->impulse_100ms);
      ASSERT_TRUE(std::isfinite(sw[s].t_wet) && std::isfinite(si[s].t_wet))
          << names[s] << " never wet";
    }
    std::printf("dp %.4g: %ld / %ld steps, %.1f / %.1f s wall (wcsph / isph)\n", dps[k], w.steps,
                i.steps, w.wall_s, i.wall_s);
    for (int s = 0; s < 2; ++s)
      EXPECT_LT(si[s].median_swing, 0.25 * sw[s].median_swing) << names[s];
    EXPECT_NEAR(si[0].impulse_100ms / sw[0].impulse_100ms, 1.0, 0.25) << "dp " << dps[k];
    isph_impulse_3cm[k] = si[1].impulse_100ms;
  }
  EXPECT_NEAR(isph_impulse_3cm[1] / isph_impulse_3cm[0], 1.0, 0.10);
}

}  // namespace
}  // namespace shelter
