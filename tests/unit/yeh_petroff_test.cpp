// The comparison with Yeh & Petroff's measured bore on a square column: the measurement as the
// reference folder describes it, and runs made from the measurement itself, shifted in time and
// scaled, whose distance from it is known.
#include "reports/yeh_petroff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace shelter {
namespace {

YehPetroffMeasurement measurement() {
  const std::string dir = SHELTER_REFERENCE_DIR;
  return {read_timed_csv(dir + "/yeh_petroff_force.csv"),
          read_timed_csv(dir + "/yeh_petroff_velocity.csv")};
}

/// The band's mean in bins of `bin` seconds, as a run sampled every `bin` from t = 0 would see
/// it on its own clock, `delay` later, scaled by `scale`; zero before the band starts.
TimedSeries run_from_band(const TimedSeries& band, double bin, double delay, double scale,
                          double end) {
  TimedSeries run;
  for (double t = 0; t <= end + 1e-12; t += bin) {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < band.t.size(); ++i)
      if (std::abs(band.t[i] + delay - t) <= 0.5 * bin) {
        sum += band.v[i];
        ++n;
      }
    run.t.push_back(t);
    run.v.push_back(n > 0 ? scale * sum / n : std::nan(""));
  }
  // Empty bins inside the band take their neighbours' mean; before it the value is zero.
  for (std::size_t i = 0; i < run.v.size(); ++i)
    if (std::isnan(run.v[i])) {
      const double before = i > 0 ? run.v[i - 1] : 0.0;
      double after = before;
      for (std::size_t j = i + 1; j < run.v.size(); ++j)
        if (!std::isnan(run.v[j])) {
          after = run.v[j];
          break;
        }
      run.v[i] = run.t[i] < band.t.front() + delay ? 0.0 : 0.5 * (before + after);
    }
  return run;
}

TEST(YehPetroff, TheMeasurementIsTheBandTheReferenceDescribes) {
  const YehPetroffMeasurement m = measurement();
  EXPECT_GT(m.force.t.size(), 300u);
  EXPECT_GT(m.velocity.t.size(), 140u);
  // An impact peak of about 33 N and a plateau near 18-19 N over 0.5-0.7 s; the velocity about
  // 2.1 m/s at arrival, 1 m/s by 0.5 s.
  const TimedSeries f = run_from_band(m.force, 0.002, 0, 1, 1.5);
  const TimedSeries u = run_from_band(m.velocity, 0.002, 0.3, 1, 1.5);
  const YehPetroffComparison c = compare_with_yeh_petroff(f.t, f.v, u.v, m);
  std::printf("measured: peak %.2f N, plateau %.2f N, first rise at %.3f s\n", c.peak_measured,
              c.plateau_measured, c.rise_measured_s);
  EXPECT_NEAR(c.peak_measured, 33, 1.0);
  EXPECT_GT(c.plateau_measured, 18.0);
  EXPECT_LT(c.plateau_measured, 19.0);
  EXPECT_GT(c.rise_measured_s, 0.3);
  EXPECT_LT(c.rise_measured_s, 0.4);
}

TEST(YehPetroff, ARunMadeOfTheBandDelayedAndScaledComparesAsItWasMade) {
  const YehPetroffMeasurement m = measurement();
  const double delay = 0.07, arrival = 0.25;
  for (double scale : {1.0, 1.2}) {
    const TimedSeries f = run_from_band(m.force, 0.002, delay, scale, 1.5);
    TimedSeries u = run_from_band(m.velocity, 0.002, arrival, 1.0, 1.5);
    const YehPetroffComparison c = compare_with_yeh_petroff(f.t, f.v, u.v, m);
    std::printf(
        "scale %.1f: offset %.4f s, plateau %.2f N, peaks %.2f / %.2f / %.2f N, "
        "arrival %.3f s, velocity RMS %.3f over %d points\n",
        scale, c.offset_s, c.plateau, c.peak_raw, c.peak_10ms, c.peak_20ms, c.arrival_s,
        c.velocity_rms, c.velocity_points);
    EXPECT_NEAR(c.offset_s, delay, 0.003);
    EXPECT_NEAR(c.plateau / c.plateau_measured, scale, 0.03 * scale);
    EXPECT_NEAR(c.peak_raw / c.peak_measured, scale, 0.1 * scale);  // the bins average the band
    EXPECT_LE(c.peak_20ms, c.peak_10ms);
    EXPECT_LE(c.peak_10ms, c.peak_raw);
    // The band's origin is the arrival; the synthetic run's first sample is its first row.
    EXPECT_NEAR(c.arrival_s, arrival + m.velocity.t.front(), 0.003);
    EXPECT_GT(c.velocity_points, 100);
    EXPECT_LT(c.velocity_rms, 0.10);  // the band's own spread about its bins
    // A bore 20% faster is 20% off at every point.
    for (double& v : u.v) v *= 1.2;
    const YehPetroffComparison fast = compare_with_yeh_petroff(f.t, f.v, u.v, m);
    EXPECT_GT(fast.velocity_rms, 0.15);
  }
}

TEST(YehPetroff, ARunThatNeverMeetsTheBoreOrStopsEarlyIsRefusedByName) {
  const YehPetroffMeasurement m = measurement();
  const TimedSeries f = run_from_band(m.force, 0.002, 0.07, 1.0, 1.5);
  const TimedSeries u = run_from_band(m.velocity, 0.002, 0.25, 1.0, 1.5);
  const std::vector<double> calm(f.t.size(), 0.1);
  auto refusal = [&](const std::vector<double>& t, const std::vector<double>& fx,
                     const std::vector<double>& ux) {
    try {
      compare_with_yeh_petroff(t, fx, ux, m);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal(f.t, calm, u.v).rfind("fx:", 0), 0u);
  EXPECT_EQ(refusal(f.t, f.v, calm).rfind("u:", 0), 0u);
  const std::size_t half = f.t.size() / 3;  // 0.5 s: before the plateau
  EXPECT_EQ(refusal({f.t.begin(), f.t.begin() + half}, {f.v.begin(), f.v.begin() + half},
                    {u.v.begin(), u.v.begin() + half})
                .rfind("t:", 0),
            0u);
}

TEST(YehPetroff, ADigitisedFileWithABadRowNamesItsLine) {
  const std::filesystem::path f = std::filesystem::temp_directory_path() / "yeh_petroff_bad.csv";
  std::ofstream(f) << "# a comment\nt_s,force_x_N\n0.1,2\n0.2;3\n";
  try {
    read_timed_csv(f.string());
    ADD_FAILURE() << "a bad row was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":4:"), std::string::npos) << e.what();
  }
  std::filesystem::remove(f);
}

}  // namespace
}  // namespace shelter
