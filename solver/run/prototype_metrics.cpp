#include "run/prototype_metrics.h"

#include <cmath>
#include <regex>
#include <vector>

namespace shelter {

double froude_factor(Dimension d, const ModelScale& scale, double model_density) {
  const double l = scale.lambda, r = scale.prototype_density / model_density;
  switch (d) {
    case Dimension::Length:
      return l;
    case Dimension::Area:
    case Dimension::MomentumFlux:
      return l * l;
    case Dimension::Volume:
      return l * l * l;
    case Dimension::Time:
    case Dimension::Speed:
      return std::sqrt(l);
    case Dimension::Force:
      return r * l * l * l;
    case Dimension::Impulse:
      return r * l * l * l * std::sqrt(l);
    case Dimension::Stiffness:
      return r * l * l;
  }
  return 1;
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
      "(^lines_broken$)|(^code_asce7_cd$)|(^scale_lambda$)|(^full_.*)");
  if (std::regex_match(name, same)) return std::nullopt;
  static const std::vector<std::pair<std::regex, Dimension>> rules = {
      {std::regex(".*_ns$"), Dimension::Impulse},
      {std::regex(".*_m3ps2$"), Dimension::MomentumFlux},
      {std::regex(".*_m3$"), Dimension::Volume},
      {std::regex(".*_m2$"), Dimension::Area},
      {std::regex(".*_s$"), Dimension::Time},
      {std::regex("^code_.*_N$"), Dimension::Force},
      {std::regex("^(fx|fy|fz|support)_(max|mean)(_raw|_100ms)?$"), Dimension::Force},
      {std::regex("^(anchor_)?tension_max(_[0-9]+)?$"), Dimension::Force},
      {std::regex("^h2(_local)?$|^front_x_(max|final)$"), Dimension::Length},
      {std::regex("^u2(_local)?$"), Dimension::Speed},
  };
  for (const auto& [re, d] : rules)
    if (std::regex_match(name, re)) return d;
  return std::nullopt;
}

std::string prototype_metric_name(const std::string& name, Dimension d) {
  // Strip a unit the model's name carries, then give the prototype's.
  static const std::regex unit("_(N|ns|m3ps2|m3|m2|s)$");
  const std::string base = std::regex_replace(name, unit, "");
  switch (d) {
    case Dimension::Force:
      return "full_" + base + "_kN";
    case Dimension::Impulse:
      return "full_" + base + "_kNs";
    case Dimension::Length:
      return "full_" + base + "_m";
    case Dimension::Area:
      return "full_" + base + "_m2";
    case Dimension::Volume:
      return "full_" + base + "_m3";
    case Dimension::Time:
      return "full_" + base + "_s";
    case Dimension::Speed:
      return "full_" + base + "_mps";
    case Dimension::MomentumFlux:
      return "full_" + base + "_m3ps2";
    case Dimension::Stiffness:
      return "full_" + base + "_kNpm";
  }
  return "full_" + base;
}

void add_prototype_metrics(const ModelScale& scale, double model_density,
                           std::map<std::string, double>& metrics) {
  std::map<std::string, double> full;
  for (const auto& [name, value] : metrics) {
    const auto d = metric_dimension(name);
    if (!d) continue;
    double v = to_prototype(*d, value, scale, model_density);
    if (*d == Dimension::Force || *d == Dimension::Impulse || *d == Dimension::Stiffness)
      v /= 1000;  // kN, kN s, kN/m
    full[prototype_metric_name(name, *d)] = v;
  }
  metrics.insert(full.begin(), full.end());
  metrics["scale_lambda"] = scale.lambda;
}

}  // namespace shelter
