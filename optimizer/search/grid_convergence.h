#pragma once
/// Grid convergence of a quantity computed at three spacings: Richardson extrapolation with the
/// observed order, for spacings that need not be in a constant ratio (Roache 1998, "Verification
/// and Validation in Computational Science and Engineering", §5.4; Celik et al. 2008, J. Fluids
/// Eng. 130, 078001, Eqs. 2-4), and the grid convergence index of the finest value (Celik et al.
/// 2008, Eqs. 5-10) as the number a designer reads beside it.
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

/// Safety factor of the GCI when three spacings give an observed order (Celik et al. 2008, Eq. 10).
constexpr double kGciSafetyObserved = 1.25;
/// Safety factor when they do not, applied at the assumed first order (Roache 1994, J. Fluids
/// Eng. 116, 405-413: Fs = 3 where the order is not observed). SPH's kernel truncation at a free
/// surface is first order.
constexpr double kGciSafetyAssumed = 3.0;

/// The discretisation uncertainty of the finest of three values.
struct GridUncertainty {
  double value = 0;         ///< the finest spacing's value (f3)
  double uncertainty = 0;   ///< absolute: the band f3 +- uncertainty holds the grid-converged value
  double gci = 0;           ///< relative: uncertainty / |f3| (infinite when f3 = 0)
  bool observed = false;    ///< the order was observed (monotone, in [0.5, 6]): Fs = 1.25
  double order = 0;         ///< the observed order, else the assumed 1
  double extrapolated = 0;  ///< Richardson's limit when observed, else f3
  std::string basis;        ///< how the band was found, in words (the reason when not observed)
};

/// GCI_fine of (h3, f3) from three spacings h1 > h2 > h3 > 0 (Celik et al. 2008, Eq. 10):
/// Fs |f2 - f3| / (r^p - 1) with r = h2 / h3. With an observed order, Fs = 1.25 at that order.
/// Without one (oscillating, out of range, two equal values), Fs = 3 at order 1, widened to the
/// three values' spread when that is larger: a band that does not pretend to a convergence the
/// values do not show. Spacings not strictly decreasing or a value not finite give an infinite
/// uncertainty with the reason.
GridUncertainty grid_uncertainty(double h1, double f1, double h2, double f2, double h3, double f3);

}  // namespace shelter
