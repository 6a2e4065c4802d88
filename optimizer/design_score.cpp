#include "design_score.h"

#include <cmath>
#include <cstdio>

namespace shelter {

namespace {

std::optional<double> metric(const std::map<std::string, double>& metrics, const std::string& k) {
  const auto it = metrics.find(k);
  if (it == metrics.end() || !std::isfinite(it->second)) return std::nullopt;
  return it->second;
}

constexpr const char* kKnownMetrics[] = {"fx_max",
                                         "fx_mean",
                                         "fx_max_star",
                                         "fx_mean_star",
                                         "fx_max_raw",
                                         "support_max",
                                         "support_mean",
                                         "support_max_star",
                                         "support_mean_star",
                                         "ax_max_g",
                                         "roll_max_deg",
                                         "pitch_max_deg",
                                         "capacity_m3",
                                         "h2",
                                         "u2",
                                         "a_front_m2",
                                         "impact_start_s",
                                         "tension_max",
                                         "lines_broken",
                                         "front_x_max",
                                         "front_x_final"};

}  // namespace

bool is_known_metric(const std::string& metric) {
  for (const char* m : kKnownMetrics)
    if (metric == m) return true;
  return false;
}

std::string known_metric_names() {
  std::string s;
  for (const char* m : kKnownMetrics) s += (s.empty() ? "" : ", ") + std::string(m);
  return s;
}

bool is_design_metric(const std::string& name) {
  return name == "capacity_m3";
}

std::optional<double> objective_value(const std::vector<ObjectiveTerm>& terms,
                                      const std::map<std::string, double>& metrics) {
  double sum = 0;
  for (const auto& t : terms) {
    const auto v = metric(metrics, t.metric);
    if (!v) return std::nullopt;
    sum += t.weight * *v / t.scale;
  }
  return sum;
}

std::optional<double> constraint_margin(const MetricConstraint& c,
                                        const std::map<std::string, double>& metrics) {
  const auto v = metric(metrics, c.metric);
  if (!v) return std::nullopt;
  return c.upper ? c.limit - *v : *v - c.limit;
}

std::optional<double> constraint_value(const MetricConstraint& c,
                                       const std::map<std::string, double>& metrics) {
  const auto margin = constraint_margin(c, metrics);
  if (!margin) return std::nullopt;
  const double scale = c.limit != 0 ? std::abs(c.limit) : 1.0;
  return -*margin / scale;
}

std::string violated_design_constraint(const std::vector<MetricConstraint>& constraints,
                                       const std::map<std::string, double>& metrics) {
  for (const auto& c : constraints) {
    if (!is_design_metric(c.metric)) continue;
    const auto margin = constraint_margin(c, metrics);
    if (margin && *margin >= 0) continue;
    char buf[256];
    std::snprintf(buf, sizeof(buf), "design constraint %s violated (%s = %.6g); not simulated",
                  c.text.c_str(), c.metric.c_str(),
                  metrics.count(c.metric) ? metrics.at(c.metric) : NAN);
    return buf;
  }
  return "";
}

}  // namespace shelter
