#include "reports/martin_moyce_reference.h"

#include <cmath>

#include "reports/series_lookup.h"

namespace shelter {

namespace {

struct Point {
  double x, y;
};

// Martin & Moyce (1952), n^2 = 2: surge front Z = x/a at T = t sqrt(2 g / a) (their Table 2);
// the same values as tests/data/martin_moyce_1952_n2_2.csv, which cites them.
constexpr Point kFront[] = {{0.41, 1.11}, {0.84, 1.22}, {1.19, 1.44}, {1.43, 1.67}, {1.63, 1.89},
                            {1.83, 2.11}, {1.98, 2.33}, {2.20, 2.56}, {2.32, 2.78}, {2.51, 3.00},
                            {2.65, 3.22}, {2.83, 3.44}, {2.98, 3.67}, {3.11, 3.89}, {3.33, 4.11}};
// Residual column H = eta / (n^2 a) at tau = t sqrt(g / a) (their Table 6; the same values as
// tests/data/martin_moyce_1952_n2_2_residual.csv).
constexpr Point kResidual[] = {{0.56, 0.94}, {0.77, 0.89}, {0.93, 0.83}, {1.08, 0.78}, {1.28, 0.72},
                               {1.46, 0.67}, {1.66, 0.61}, {1.84, 0.56}, {2.00, 0.50}, {2.21, 0.44},
                               {2.45, 0.39}, {2.70, 0.33}, {3.06, 0.28}, {3.44, 0.22}, {4.20, 0.17},
                               {5.25, 0.11}, {7.40, 0.06}};

}  // namespace

std::optional<MartinMoyceErrors> martin_moyce_errors(const std::vector<double>& t,
                                                     const std::vector<double>& front_x,
                                                     const std::vector<double>& residual, double a,
                                                     double g) {
  if (!(a > 0)) return std::nullopt;
  MartinMoyceErrors e;
  double sum_front = 0, sum_residual = 0;
  for (const Point& p : kFront) {
    double x = 0;
    if (!interpolate(t, front_x, p.x / std::sqrt(2 * g / a), x)) continue;
    sum_front += std::pow((x / a - p.y) / p.y, 2);
    ++e.front_points;
  }
  for (const Point& p : kResidual) {
    double eta = 0;
    if (!interpolate(t, residual, p.x / std::sqrt(g / a), eta)) continue;
    sum_residual += std::pow((eta / (2 * a) - p.y) / p.y, 2);
    ++e.residual_points;
  }
  if (e.front_points < 3 || e.residual_points < 3) return std::nullopt;
  e.front_rms = std::sqrt(sum_front / e.front_points);
  e.residual_rms = std::sqrt(sum_residual / e.residual_points);
  return e;
}

}  // namespace shelter
