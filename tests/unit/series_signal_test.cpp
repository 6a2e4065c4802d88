// The low-pass through which accelerations are read (issue 13): 3 dB down at its cut-off,
// flat well below it, a stop band well above it, and no phase shift.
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

}  // namespace
}  // namespace shelter
