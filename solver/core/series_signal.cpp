#include "core/series_signal.h"

#include <algorithm>
#include <cmath>

namespace shelter {

std::vector<double> series_column(const SimState& st, const std::string& name) {
  std::vector<double> out;
  for (std::size_t c = 0; c < st.series_names.size(); ++c)
    if (st.series_names[c] == name) {
      for (const auto& row : st.series) out.push_back(row[c]);
      break;
    }
  return out;
}

void MovingAverage::push(double t, double v) {
  t_.push_back(t);
  v_.push_back(v);
  complete(false);
}

void MovingAverage::close() {
  complete(true);
}

void MovingAverage::complete(bool closed) {
  // The window of sample i runs from the first sample at or after t_i - width/2 to the last at
  // or before t_i + width/2; its sum is kept running, so each sample is added and taken out
  // once, in the same order however the series arrives.
  for (std::size_t i = out_.size(); i < t_.size(); ++i) {
    if (!closed && !(t_.back() > t_[i] + half_)) return;  // later samples may still fall inside
    while (hi_ < v_.size() && t_[hi_] <= t_[i] + half_) sum_ += v_[hi_++];
    while (t_[lo_] < t_[i] - half_) sum_ -= v_[lo_++];
    out_.push_back(sum_ / static_cast<double>(hi_ - lo_));
  }
}

std::vector<double> moving_average(const std::vector<double>& t, const std::vector<double>& v,
                                   double width) {
  MovingAverage filter(width);
  for (std::size_t i = 0; i < v.size(); ++i) filter.push(t[i], v[i]);
  filter.close();
  return filter.averages();
}

namespace {

double mean_interval(const std::vector<double>& t) {
  return t.size() > 1 ? (t.back() - t.front()) / static_cast<double>(t.size() - 1) : 0.0;
}

/// One causal pass of the second-order Butterworth section over x, started at rest on x[0].
void butterworth_pass(std::vector<double>& x, double b0, double b1, double b2, double a1,
                      double a2) {
  double x1 = x.front(), x2 = x.front(), y1 = x.front(), y2 = x.front();
  for (double& xi : x) {
    const double y = b0 * xi + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1;
    x1 = xi;
    y2 = y1;
    y1 = y;
    xi = y;
  }
}

}  // namespace

bool low_pass_applies(const std::vector<double>& t, double cutoff_hz) {
  const double dt = mean_interval(t);
  return dt > 0 && cutoff_hz > 0 && cutoff_hz * dt < 0.4;
}

std::vector<double> low_pass(const std::vector<double>& t, const std::vector<double>& v,
                             double cutoff_hz) {
  if (v.size() < 3 || !low_pass_applies(t, cutoff_hz)) return v;
  const double dt = mean_interval(t);
  const double two_pass = std::pow(std::sqrt(2.0) - 1.0, 0.25);  // Winter's correction
  const double fd = cutoff_hz / two_pass;
  // Pre-warped: the pair of passes is 3 dB down where tan(pi f dt) = k (sqrt(2) - 1)^(1/4).
  const double k = std::tan(M_PI * cutoff_hz * dt) / two_pass;
  const double norm = 1.0 + std::sqrt(2.0) * k + k * k;
  const double b0 = k * k / norm, b1 = 2.0 * b0, b2 = b0;
  const double a1 = 2.0 * (k * k - 1.0) / norm, a2 = (1.0 - std::sqrt(2.0) * k + k * k) / norm;
  // Extend each end by the settling length of the filter, about three periods of fd.
  const std::size_t pad = static_cast<std::size_t>(std::ceil(3.0 / (fd * dt)));
  std::vector<double> x(pad, v.front());
  x.insert(x.end(), v.begin(), v.end());
  x.insert(x.end(), pad, v.back());
  butterworth_pass(x, b0, b1, b2, a1, a2);
  std::reverse(x.begin(), x.end());
  butterworth_pass(x, b0, b1, b2, a1, a2);
  std::reverse(x.begin(), x.end());
  return std::vector<double>(x.begin() + static_cast<long>(pad), x.end() - static_cast<long>(pad));
}

}  // namespace shelter
