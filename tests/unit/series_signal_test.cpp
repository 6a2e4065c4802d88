// The filters through which peaks are read: the low-pass of the accelerations (3 dB down at its
// cut-off, flat well below it, a stop band well above it, no phase shift) and the centred
// moving average of the loads (the mean over its window, the same fed whole or while it grows).
#include "core/series_signal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace shelter {
namespace {

/// Amplitude of a unit sine of frequency f (Hz), sampled at 500 Hz over 2 s, after low_pass
/// at fc, read over the middle second (away from the ends).
double gain(double f, double fc) {
  std::vector<double> t, v;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(i * 0.002);
    v.push_back(std::sin(2 * M_PI * f * t.back()));
  }
  const auto out = low_pass(t, v, fc);
  double peak = 0;
  for (std::size_t i = 250; i <= 750; ++i) peak = std::max(peak, std::abs(out[i]));
  return peak;
}

TEST(LowPass, ThreeDecibelsDownAtTheCutOffFlatBelowAndStoppedAbove) {
  for (double fc : {5.0, 10.0, 20.0}) {
    EXPECT_NEAR(gain(fc, fc), 1.0 / std::sqrt(2.0), 0.01) << fc;
    EXPECT_NEAR(gain(0.1 * fc, fc), 1.0, 0.002) << fc;
    // Four poles: 1 / (1 + (10 (sqrt(2) - 1)^(1/4))^4) = 2.4e-4 a decade above (the analogue
    // filter; the bilinear transform attenuates more towards the Nyquist frequency).
    EXPECT_LT(gain(10.0 * fc, fc), 2.5e-4) << fc;
    EXPECT_GT(gain(10.0 * fc, fc), 1e-6) << fc;
  }
}

TEST(LowPass, KeepsThePhaseAndRefusesACutOffTheSamplingCannotCarry) {
  std::vector<double> t, v;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(i * 0.002);
    v.push_back(std::exp(-std::pow((t.back() - 0.9) / 0.03, 2)));  // a 30 ms pulse at 0.9 s
  }
  const auto out = low_pass(t, v, 10.0);
  std::size_t at = 0;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i] > out[at]) at = i;
  EXPECT_NEAR(t[at], 0.9, 0.0021);  // zero phase: the peak stays where it was
  EXPECT_LT(out[at], 0.9);          // and is lowered: the pulse has energy above 10 Hz
  EXPECT_TRUE(low_pass_applies(t, 100.0));
  EXPECT_FALSE(low_pass_applies(t, 250.0));  // 0.4 x 500 Hz is the limit
  EXPECT_EQ(low_pass(t, v, 250.0), v);
}

/// Uneven samples of a rough signal: steps of 1 to 3 ms.
void rough_series(std::vector<double>& t, std::vector<double>& v) {
  double time = 0;
  for (int i = 0; i < 400; ++i) {
    t.push_back(time);
    v.push_back(std::sin(37.0 * time) + 0.3 * std::cos(911.0 * time) + (i % 7 == 0 ? 2.0 : 0.0));
    time += 0.001 * (1 + (i * 7919) % 3);
  }
}

TEST(MovingAverage, IsTheMeanOverTheCentredWindow) {
  std::vector<double> t, v;
  rough_series(t, v);
  const double width = 0.01;
  const auto out = moving_average(t, v, width);
  ASSERT_EQ(out.size(), v.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    double sum = 0;
    int n = 0;
    for (std::size_t j = 0; j < t.size(); ++j)
      if (t[j] >= t[i] - 0.5 * width && t[j] <= t[i] + 0.5 * width) sum += v[j], ++n;
    EXPECT_NEAR(out[i], sum / n, 1e-12) << i;
  }
}

TEST(MovingAverage, FedWhileTheSeriesGrowsGivesTheFinalAveragesBitForBit) {
  std::vector<double> t, v;
  rough_series(t, v);
  const double width = 0.01;
  const auto whole = moving_average(t, v, width);
  MovingAverage growing(width);
  for (std::size_t i = 0; i < t.size(); ++i) {
    growing.push(t[i], v[i]);
    const auto& done = growing.averages();
    // A sample's average is final once a later sample lies beyond its window, not before.
    std::size_t complete = 0;
    while (complete <= i && t[i] > t[complete] + 0.5 * width) ++complete;
    ASSERT_EQ(done.size(), complete) << i;
    for (std::size_t k = 0; k < done.size(); ++k) ASSERT_EQ(done[k], whole[k]) << i << " " << k;
  }
  growing.close();
  ASSERT_EQ(growing.averages().size(), whole.size());
  for (std::size_t k = 0; k < whole.size(); ++k) EXPECT_EQ(growing.averages()[k], whole[k]) << k;
}

}  // namespace
}  // namespace shelter
