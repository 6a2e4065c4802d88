#pragma once
/// Wendland C2 kernel in 3D (Wendland 1995; Dehnen & Aly 2012, Table 1), support 2h.
#include <numbers>

namespace shelter {

/// Wendland C2 3D kernel W(r, h) = alpha (1 - q/2)^4 (2q + 1), q = r/h, alpha = 21 / (16 pi h^3).
class KernelWendland {
 public:
  /// Builds the kernel for smoothing length h.
  explicit KernelWendland(double h)
      : h_(h),
        inv_h_(1.0 / h),
        alpha_(21.0 / (16.0 * std::numbers::pi * h * h * h)),
        grad_factor_(-5.0 * alpha_ / (h * h)) {}

  /// Smoothing length h.
  double h() const { return h_; }
  /// Support radius 2h.
  double support() const { return 2.0 * h_; }
  /// W at distance r (0 beyond 2h).
  double value(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return alpha_ * t2 * t2 * (2.0 * q + 1.0);
  }
  /// F(r) such that grad_a W(r_ab) = F * r_ab; F = -5 alpha / h^2 (1 - q/2)^3, 0 beyond 2h.
  double gradient_over_r(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return grad_factor_ * t * t * t;
  }
  /// dW/dr at distance r.
  double derivative(double r) const { return gradient_over_r(r) * r; }

 private:
  double h_, inv_h_, alpha_, grad_factor_;
};

}  // namespace shelter
