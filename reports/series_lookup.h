#pragma once
/// Reading a simulated series where a measurement has a point.
#include <cmath>
#include <vector>

namespace shelter {

/// Linear interpolation of y(t) at t0 over ascending t; false outside the sampled range or where
/// the value is not finite.
inline bool interpolate(const std::vector<double>& t, const std::vector<double>& y, double t0,
                        double& out) {
  for (std::size_t i = 1; i < t.size() && i < y.size(); ++i) {
    if (t[i] < t0) continue;
    if (t[i - 1] > t0) return false;
    const double w = t[i] > t[i - 1] ? (t0 - t[i - 1]) / (t[i] - t[i - 1]) : 0.0;
    out = y[i - 1] + w * (y[i] - y[i - 1]);
    return std::isfinite(out);
  }
  return false;
}

}  // namespace shelter
