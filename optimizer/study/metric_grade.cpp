#include "study/metric_grade.h"

#include <cmath>

namespace shelter {

namespace {

/// dp / L bounds from docs/accuracy-cost.md. The bore (h2, u2) is within 1-8% at every spacing
/// run, dp / L 0.08 to 0.025. The means: the rectangle's fx_mean is 6.5% off its Richardson
/// limit at dp / L 0.03 and has a GCI of 4.6% at 0.025 (order 2.8), while at 0.04 it is 14% off.
/// The peaks converged at no spacing run (GCI above 100% at dp / L 0.025).
struct GradeRow {
  const char* metric;
  double max_dp_over_length;
};
constexpr GradeRow kGrades[] = {
    {"h2", 0.08},          {"u2", 0.08},
    {"fx_mean", 0.03},     {"fx_mean_star", 0.03},
    {"support_mean", 0.03}, {"support_mean_star", 0.03},
    {"fx_max", 0},         {"fx_max_star", 0},
    {"fx_max_raw", 0},     {"support_max", 0},
    {"support_max_star", 0}, {"tension_max", 0},
    {"anchor_tension_max", 0},
};

}  // namespace

std::optional<double> converged_dp_over_length(const std::string& metric) {
  for (const auto& g : kGrades)
    if (metric == g.metric) return g.max_dp_over_length;
  // The motions' peaks (ax_max_g, roll_max_deg, ...): no converged range was measured.
  if (metric.size() > 6 && metric.rfind("_max_g") == metric.size() - 6) return 0.0;
  return std::nullopt;
}

std::vector<std::string> screening_grade_metrics(const std::map<std::string, double>& metrics) {
  std::vector<std::string> out;
  const auto at = metrics.find(kDpOverLengthMetric);
  if (at == metrics.end() || !std::isfinite(at->second)) return out;
  for (const auto& [name, value] : metrics) {
    const auto bound = converged_dp_over_length(name);
    if (bound && std::isfinite(value) && at->second > *bound) out.push_back(name);
  }
  return out;
}

}  // namespace shelter
