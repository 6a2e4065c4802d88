#pragma once
/// The Martin & Moyce (1952) column collapse, n^2 = 2, as measured: the surge front and the
/// residual column, and a simulated run's errors against them (the accuracy-cost study).
#include <optional>
#include <vector>

namespace shelter {

/// A run's distance from the experiment, as relative RMS errors.
struct MartinMoyceErrors {
  double front_rms = 0;     ///< RMS of (Z_sim - Z_exp) / Z_exp over the experiment's T <= 3.3
  double residual_rms = 0;  ///< RMS of (H_sim - H_exp) / H_exp over the simulated time
  int front_points = 0;     ///< experiment points compared
  int residual_points = 0;  ///< experiment points compared
};

/// Compares a run's front x(t) (from the wall behind the column) and residual column height
/// eta(t) at the back wall with Martin & Moyce (1952), Phil. Trans. R. Soc. A 244, 312-324,
/// Tables 2 and 6: Z = x / a against T = t sqrt(2 g / a), H = eta / (2 a) against
/// tau = t sqrt(g / a), a the column width. Empty when the run ends before the experiment's
/// first points (fewer than 3 of each compared).
std::optional<MartinMoyceErrors> martin_moyce_errors(const std::vector<double>& t,
                                                     const std::vector<double>& front_x,
                                                     const std::vector<double>& residual,
                                                     double column_width, double g = 9.81);

}  // namespace shelter
