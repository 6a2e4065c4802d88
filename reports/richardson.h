#pragma once
/// Richardson extrapolation with the observed order of convergence, for spacings that need not
/// be in a constant ratio (Roache 1998, "Verification and Validation in Computational Science
/// and Engineering", §5.4; Celik et al. 2008, J. Fluids Eng. 130, 078001, Eqs. 2-4).
#include <string>

namespace shelter {

/// The limit h -> 0 of f = f0 + C h^p fitted through three (h, f) points.
struct RichardsonEstimate {
  bool ok = false;     ///< monotone convergence with an order in [0.5, 6]
  double value = 0;    ///< f0, the extrapolated value (when ok)
  double order = 0;    ///< p, the observed order (when ok)
  std::string reason;  ///< why not, when not ok: "oscillating", "order p out of range", ...
};

/// Fits f = f0 + C h^p through (h1, f1), (h2, f2), (h3, f3) with h1 > h2 > h3 > 0: p from
/// (f1 - f2) / (f2 - f3) = (h1^p - h2^p) / (h2^p - h3^p) by bisection, then C and f0.
RichardsonEstimate richardson_extrapolate(double h1, double f1, double h2, double f2, double h3,
                                          double f3);

}  // namespace shelter
