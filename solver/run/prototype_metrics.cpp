#include "run/prototype_metrics.h"

#include <cmath>
#include <regex>
#include <vector>

namespace shelter {

namespace {

/// How a dimension scales and what its prototype unit is: the factor is lambda^length_power,
/// times rho_p / rho_m for a quantity carrying a mass, and the prototype value is divided by
/// `unit_divisor` into `unit`.
struct DimensionRule {
  double length_power;
  bool carries_mass;
  const char* unit;
  double unit_divisor;
};

const DimensionRule& rule_of(Dimension d) {
  // In the order of Dimension's enumerators.
  static const DimensionRule kRules[] = {
      {1, false, "m", 1},       {2, false, "m2", 1},    {3, false, "m3", 1},
      {0.5, false, "s", 1},     {0.5, false, "mps", 1}, {3, true, "kN", 1000},
      {3.5, true, "kNs", 1000}, {2, false, "m3ps2", 1}, {2, true, "kNpm", 1000}};
  return kRules[static_cast<int>(d)];
}

}  // namespace

double froude_factor(Dimension d, const ModelScale& scale, double model_density) {
  const DimensionRule& r = rule_of(d);
  const double mass = r.carries_mass ? scale.prototype_density / model_density : 1.0;
  return std::pow(scale.lambda, r.length_power) * mass;
}

double to_model(Dimension d, double value, const ModelScale& scale, double model_density) {
  return value / froude_factor(d, scale, model_density);
}

double to_prototype(Dimension d, double value, const ModelScale& scale, double model_density) {
  return value * froude_factor(d, scale, model_density);
}

std::optional<Dimension> metric_dimension(const std::string& name) {
  // Dimensionless first: normalised, ratios, angles, accelerations in g, counts.
  static const std::regex same(
      "(.*_star$)|(.*_to_code_.*)|(.*_ratio$)|(.*_deg$)|(.*_g$)|(.*_g_.*)|(^dp_over_length$)|"
      "(^lines_broken$)|(^code_asce7_cd$)|(^scale_lambda$)|(^full_.*)|(.*_error$)");
  if (std::regex_match(name, same)) return std::nullopt;
  static const std::vector<std::pair<std::regex, Dimension>> rules = {
      {std::regex(".*_ns$"), Dimension::Impulse},
      {std::regex(".*_m3ps2$"), Dimension::MomentumFlux},
      {std::regex(".*_m3$"), Dimension::Volume},
      {std::regex(".*_m2$"), Dimension::Area},
      {std::regex(".*_s$"), Dimension::Time},
      {std::regex(".*_N$"), Dimension::Force},
      {std::regex("^(fx|fy|fz|support)_(max|mean)(_raw|_100ms)?$"), Dimension::Force},
      {std::regex("^(anchor_)?tension_max(_[0-9]+)?$"), Dimension::Force},
      {std::regex("^h2(_local|_target)?$|^front_x_(max|final)$"), Dimension::Length},
      {std::regex("^u2(_local|_target)?$"), Dimension::Speed},
  };
  for (const auto& [re, d] : rules)
    if (std::regex_match(name, re)) return d;
  return std::nullopt;
}

std::string prototype_metric_name(const std::string& name, Dimension d) {
  // Strip a unit the model's name carries, then give the prototype's.
  static const std::regex unit("_(N|ns|m3ps2|m3|m2|s)$");
  return "full_" + std::regex_replace(name, unit, "") + "_" + rule_of(d).unit;
}

void add_prototype_metrics(const ModelScale& scale, double model_density,
                           std::map<std::string, double>& metrics) {
  std::map<std::string, double> full;
  for (const auto& [name, value] : metrics) {
    const auto d = metric_dimension(name);
    if (!d) continue;
    full[prototype_metric_name(name, *d)] =
        to_prototype(*d, value, scale, model_density) / rule_of(*d).unit_divisor;
  }
  metrics.insert(full.begin(), full.end());
  metrics["scale_lambda"] = scale.lambda;
}

}  // namespace shelter
