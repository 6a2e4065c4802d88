#include "search/grid_convergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shelter {

namespace {

constexpr double kMinOrder = 0.5, kMaxOrder = 6.0;

/// (h1^p - h2^p) / (h2^p - h3^p): grows monotonically with p for h1 > h2 > h3.
double spacing_ratio(double h1, double h2, double h3, double p) {
  return (std::pow(h1, p) - std::pow(h2, p)) / (std::pow(h2, p) - std::pow(h3, p));
}

}  // namespace

RichardsonEstimate richardson_extrapolate(double h1, double f1, double h2, double f2, double h3,
                                          double f3) {
  RichardsonEstimate r;
  if (!(h1 > h2 && h2 > h3 && h3 > 0)) {
    r.reason = "spacings not strictly decreasing";
    return r;
  }
  if (!std::isfinite(f1) || !std::isfinite(f2) || !std::isfinite(f3)) {
    r.reason = "a value is not finite";
    return r;
  }
  const double d21 = f1 - f2, d32 = f2 - f3;
  if (d32 == 0 || d21 == 0) {
    r.reason = "two spacings give the same value";
    return r;
  }
  const double target = d21 / d32;
  if (target <= 0) {
    r.reason = "oscillating (the changes between spacings differ in sign)";
    return r;
  }
  double lo = 0.05, hi = 12.0;  // ratio(p) is increasing: bracket, then bisect
  if (target < spacing_ratio(h1, h2, h3, lo) || target > spacing_ratio(h1, h2, h3, hi)) {
    r.reason = "no order fits the three values";
    return r;
  }
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (spacing_ratio(h1, h2, h3, mid) < target ? lo : hi) = mid;
  }
  r.order = 0.5 * (lo + hi);
  if (r.order < kMinOrder || r.order > kMaxOrder) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "observed order %.2f outside [%.1f, %.1f]", r.order, kMinOrder,
                  kMaxOrder);
    r.reason = buf;
    return r;
  }
  const double c = d32 / (std::pow(h2, r.order) - std::pow(h3, r.order));
  r.value = f3 - c * std::pow(h3, r.order);
  r.ok = std::isfinite(r.value);
  if (!r.ok) r.reason = "extrapolated value not finite";
  return r;
}

}  // namespace shelter

namespace shelter {

GridUncertainty grid_uncertainty(double h1, double f1, double h2, double f2, double h3, double f3) {
  GridUncertainty u;
  u.value = f3;
  u.extrapolated = f3;
  u.order = 1;
  const bool decreasing = h1 > h2 && h2 > h3 && h3 > 0;
  if (!decreasing || !std::isfinite(f1) || !std::isfinite(f2) || !std::isfinite(f3)) {
    u.uncertainty = INFINITY;
    u.gci = INFINITY;
    u.basis = decreasing ? "a value is not finite" : "spacings not strictly decreasing";
    return u;
  }
  const double r = h2 / h3;
  const RichardsonEstimate e = richardson_extrapolate(h1, f1, h2, f2, h3, f3);
  if (e.ok) {
    u.observed = true;
    u.order = e.order;
    u.extrapolated = e.value;
    u.uncertainty = kGciSafetyObserved * std::fabs(f2 - f3) / (std::pow(r, e.order) - 1);
    char buf[96];
    std::snprintf(buf, sizeof(buf), "observed order %.2f, Fs = 1.25", e.order);
    u.basis = buf;
  } else {
    const double spread = std::max({f1, f2, f3}) - std::min({f1, f2, f3});
    u.uncertainty = std::max(kGciSafetyAssumed * std::fabs(f2 - f3) / (r - 1), spread);
    u.basis = e.reason + ": Fs = 3 at order 1, at least the three values' spread";
  }
  u.gci = f3 != 0 ? u.uncertainty / std::fabs(f3) : INFINITY;
  return u;
}

}  // namespace shelter
