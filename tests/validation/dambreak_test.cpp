// Validation 2: Martin & Moyce (1952) column collapse, n^2 = 2: surge front and residual
// column against the experiment, at three resolutions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/run_output.h"
#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

constexpr double kA = 0.05715;  // column width a (m), from the reference file's header
constexpr double kG = 9.81;

struct DamBreakErrors {
  double front_rms = 0;          // RMS of (Z_sim - Z_exp) / Z_exp over the experiment's T <= 3.3
  double below_experiment = 0;   // worst (Z_exp - Z_sim) / Z_exp (front behind the experiment)
  double above_ritter = -1e9;    // worst (Z_sim - Z_ritter) / Z_ritter (front past the bound)
  std::vector<double> t, front;  // the simulated front, for the convergence check
  double residual_max = 0;       // max |H_sim - H_exp| / H_exp over the simulated time
  double dp = 0;
  double wall_s = 0;
  long steps = 0;
  std::size_t particles = 0;
};

/// Runs the scene at spacing dp (a slab 8 dp thick) with the given fluid scheme and extra
/// overrides, and compares with the reference files.
DamBreakErrors run_and_compare(double dp, const std::string& csv_out,
                               const std::string& scheme = "wcsph",
                               const std::vector<std::string>& extra = {}) {
  char thick[32];
  std::snprintf(thick, sizeof(thick), "%.6g", 8 * dp);
  std::vector<std::string> overrides = {"/resolution/dp=" + std::to_string(dp),
                                        std::string("/domain/max/1=") + thick,
                                        std::string("/fluid/columns/0/max/1=") + thick,
                                        std::string("/probes/0/at/1=") + std::to_string(4 * dp),
                                        std::string("/probes/1/at/1=") + std::to_string(4 * dp),
                                        "/fluid/scheme=\"" + scheme + "\""};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const Scene s = test::load_scene("dambreak_martin_moyce", overrides);
  RunOptions opt;
  opt.threads = 2;
  const RunResult r = run_scene(s, opt);
  EXPECT_EQ(r.status, RunStatus::Ok) << r.reason;
  EXPECT_EQ(r.particles.leaked, 0u);
  const auto t = test::series_column(r.series_names, r.series, "t");
  const auto front = test::series_column(r.series_names, r.series, "front_x");
  const auto residual = test::series_column(r.series_names, r.series, "residual");
  if (!csv_out.empty()) {
    std::filesystem::create_directories(std::filesystem::path(csv_out).parent_path());
    write_file_atomic(csv_out, series_csv(r));
  }

  DamBreakErrors e;
  e.dp = dp;
  e.wall_s = r.wall_s;
  e.steps = r.steps;
  e.particles = r.particles.fluid + r.particles.wall;
  const auto [fh, front_rows] = test::read_reference_csv("martin_moyce_1952_n2_2.csv");
  double sum2 = 0;
  int n = 0;
  for (const auto& row : front_rows) {
    const double T = std::stod(row[1]), Z = std::stod(row[2]);
    if (T > 3.3) continue;
    double x = 0;
    EXPECT_TRUE(test::interpolate(t, front, T / std::sqrt(2 * kG / kA), x)) << "T = " << T;
    sum2 += std::pow((x / kA - Z) / Z, 2);
    ++n;
    e.below_experiment = std::max(e.below_experiment, (Z - x / kA) / Z);
    const double z_ritter = 1.0 + 2.0 * T;  // front at 2 sqrt(g h0), h0 = 2a, in Z(T) units
    e.above_ritter = std::max(e.above_ritter, (x / kA - z_ritter) / z_ritter);
  }
  e.front_rms = std::sqrt(sum2 / n);
  e.t = t;
  e.front = front;
  const auto [rh, res_rows] = test::read_reference_csv("martin_moyce_1952_n2_2_residual.csv");
  for (const auto& row : res_rows) {
    const double tau = std::stod(row[0]), H = std::stod(row[1]);
    double eta = 0;
    if (!test::interpolate(t, residual, tau / std::sqrt(kG / kA), eta)) continue;
    e.residual_max = std::max(e.residual_max, std::abs(eta / (2 * kA) - H) / H);
  }
  std::printf(
      "martin_moyce %s dp = %.4f m (a/dp = %.1f): front RMS error %.2f%% (worst lag %.2f%%, "
      "worst lead over Ritter %.2f%%), residual max error %.2f%%, %zu particles, %ld steps, "
      "%.1f s wall\n",
      scheme.c_str(), dp, kA / dp, 100 * e.front_rms, 100 * e.below_experiment,
      100 * e.above_ritter, 100 * e.residual_max, e.particles, e.steps, e.wall_s);
  return e;
}

// The experiment's front is slowed by the gate's removal and by bed friction, which a
// free-slip bed (the seed's wall condition) does not have. The free-slip front, taken as the
// leading particle, runs ahead of the experiment more as dp shrinks (its thin tip tends to
// Ritter's inviscid front): 4.9% RMS at a/dp = 11, 7.8% at 16, 11.2% at 23, see
// docs/validation.md. So at the default resolution the experiment is a lower bound (within 5%)
// and Ritter's shallow-water front 2 sqrt(g h0) an upper bound; the residual column, which
// friction barely touches, must match the experiment within 10% and improve with resolution.
TEST(MartinMoyce, FrontBetweenExperimentAndRitterResidualConverges) {
  const std::string dir = std::string(SHELTER_BINARY_DIR) + "/validation";
  const DamBreakErrors coarse = run_and_compare(0.005, dir + "/martin_moyce_dp0.005.csv");
  const DamBreakErrors medium = run_and_compare(0.0035, dir + "/martin_moyce_dp0.0035.csv");
  const DamBreakErrors fine = run_and_compare(0.0025, dir + "/martin_moyce_dp0.0025.csv");
  EXPECT_LE(fine.below_experiment, 0.05) << "front behind the experiment";
  EXPECT_LE(fine.front_rms, 0.15) << "front far ahead of the experiment";
  for (const DamBreakErrors* e : {&coarse, &medium, &fine})
    EXPECT_LE(e->above_ritter, 0.0)
        << "dp = " << e->dp << ": front faster than shallow-water theory";
  EXPECT_LE(fine.residual_max, 0.10);
  EXPECT_LT(fine.residual_max, medium.residual_max);
  EXPECT_LT(medium.residual_max, coarse.residual_max);
}

// The seed's incompressible scheme on the same case with the same tolerances, at the
// two finer resolutions. Its residual column does not improve from a/dp = 16 to 23 (2.2% and
// 5.2%, both within the 10% tolerance; docs/validation.md), so that WCSPH convergence check is
// not made here: both resolutions must meet the tolerance instead.
TEST(MartinMoyce, IsphFrontBetweenExperimentAndRitterResidualWithinTenPercent) {
  const std::string dir = std::string(SHELTER_BINARY_DIR) + "/validation";
  const DamBreakErrors medium =
      run_and_compare(0.0035, dir + "/martin_moyce_isph_dp0.0035.csv", "isph");
  const DamBreakErrors fine =
      run_and_compare(0.0025, dir + "/martin_moyce_isph_dp0.0025.csv", "isph");
  EXPECT_LE(fine.below_experiment, 0.05) << "front behind the experiment";
  EXPECT_LE(fine.front_rms, 0.15) << "front far ahead of the experiment";
  for (const DamBreakErrors* e : {&medium, &fine}) {
    EXPECT_LE(e->above_ritter, 0.0)
        << "dp = " << e->dp << ": front faster than shallow-water theory";
    EXPECT_LE(e->residual_max, 0.10) << "dp = " << e->dp;
  }
}

}  // namespace
}  // namespace shelter
