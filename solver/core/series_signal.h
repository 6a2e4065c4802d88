#pragma once
/// Reading the sampled series back for metrics: one column, and the centred moving average
/// through which peaks are read (a dynamometer or accelerometer of finite response sees it).
#include <string>
#include <vector>

#include "core/sim_state.h"

namespace shelter {

/// The named column of the run's series so far (empty when there is none).
std::vector<double> series_column(const SimState& st, const std::string& name);

/// Centred moving average over a window of `width` seconds, fed one sample at a time (uneven
/// samples allowed, t ascending). The average at sample i is final once a sample later than
/// t_i + width / 2 has come, or the series has ended; it is the same, to the last bit, whether
/// the series is fed whole or while it grows, so a running simulation can read what its final
/// metrics will read.
class MovingAverage {
 public:
  /// An empty series averaged over `width` seconds.
  explicit MovingAverage(double width) : half_(0.5 * width) {}
  /// Appends the sample v at t and works out the averages it completes.
  void push(double t, double v);
  /// Ends the series: every remaining window is complete.
  void close();
  /// The final averages so far, one per sample from the first.
  const std::vector<double>& averages() const { return out_; }

 private:
  void complete(bool closed);
  double half_;
  std::vector<double> t_, v_, out_;
  std::size_t lo_ = 0, hi_ = 0;  // the window [lo_, hi_) of the next average
  double sum_ = 0;               // of v_ over the window
};

/// Centred moving average of v(t) over a window of `width` seconds (MovingAverage over the
/// whole series).
std::vector<double> moving_average(const std::vector<double>& t, const std::vector<double>& v,
                                   double width);

/// Zero-phase low-pass of v(t): a second-order Butterworth filter (bilinear transform) run
/// forward and backward, as SAE J211-1 (2007, Appendix C) and ISO 6487 prescribe for impact
/// accelerations. The design frequency is raised by 1 / (sqrt(2) - 1)^(1/4) so that the two
/// passes together are 3 dB down at `cutoff_hz` (Winter 2009, Biomechanics and Motor Control
/// of Human Movement, 4th ed., §3.4.4.3), after pre-warping. The samples are taken as evenly spaced
/// at their mean interval; the ends are extended by their first and last values. Needs cutoff_hz
/// below 0.4 times the sampling rate: returns v unchanged otherwise (see low_pass_applies).
std::vector<double> low_pass(const std::vector<double>& t, const std::vector<double>& v,
                             double cutoff_hz);

/// True when the series is sampled finely enough for low_pass at `cutoff_hz`.
bool low_pass_applies(const std::vector<double>& t, double cutoff_hz);

}  // namespace shelter
