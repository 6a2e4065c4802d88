#include "search/design_score.h"

#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "run/prototype_metrics.h"

namespace shelter {

namespace {

std::optional<double> metric(const std::map<std::string, double>& metrics, const std::string& k) {
  const auto it = metrics.find(k);
  if (it == metrics.end() || !std::isfinite(it->second)) return std::nullopt;
  return it->second;
}

// The metrics the solver's summary holds that a study may optimise or constrain (docs/solver.md,
// "Metrics"). The accelerations come per axis and per low-pass cut-off (rigid_body_6dof).
constexpr const char* kKnownMetrics[] = {"fx_max",
                                         "fx_mean",
                                         "fx_max_star",
                                         "fx_mean_star",
                                         "fx_max_raw",
                                         "fx_max_100ms",
                                         "fx_max_100ms_star",
                                         "fx_impulse_ns",
                                         "hull_contact_impulse_ratio",
                                         "support_max",
                                         "support_mean",
                                         "support_max_star",
                                         "support_mean_star",
                                         "support_max_100ms",
                                         "support_max_100ms_star",
                                         "roll_max_deg",
                                         "pitch_max_deg",
                                         "yaw_max_deg",
                                         "roll_mean_deg",
                                         "pitch_mean_deg",
                                         "capacity_m3",
                                         "h2",
                                         "u2",
                                         "h2_local",
                                         "u2_local",
                                         "h2_target",
                                         "u2_target",
                                         "h2_error",
                                         "u2_error",
                                         "a_front_m2",
                                         "dp_over_length",
                                         "impact_start_s",
                                         "tension_max",
                                         "anchor_tension_max",
                                         "lines_broken",
                                         "line_breaking_load_N",
                                         "mooring_safety_factor",
                                         "front_x_max",
                                         "front_x_final",
                                         "hu2_max_m3ps2",
                                         "code_asce7_cd",
                                         "code_asce7_drag_N",
                                         "code_asce7_bore_N",
                                         "code_asce7_hydrostatic_N",
                                         "code_asce7_buoyancy_N",
                                         "code_fema_p646_drag_N",
                                         "code_fema_p646_surge_N",
                                         "code_japan_a3_N",
                                         "code_japan_a2_N",
                                         "code_japan_a15_N",
                                         "fx_max_to_code_asce7_drag",
                                         "fx_max_to_code_asce7_bore",
                                         "fx_max_to_code_fema_p646_drag",
                                         "fx_max_to_code_fema_p646_surge",
                                         "fx_max_to_code_japan_a3"};

constexpr const char* kAccelAxes[] = {"ax", "ay", "az"};
constexpr const char* kAccelReadings[] = {"_max_g", "_max_g_5hz", "_max_g_20hz", "_max_g_raw"};

std::vector<std::string> known_metrics() {
  std::vector<std::string> names(std::begin(kKnownMetrics), std::end(kKnownMetrics));
  for (const char* axis : kAccelAxes)
    for (const char* reading : kAccelReadings) names.push_back(std::string(axis) + reading);
  // A scene that states its prototype's scale reports each dimensional metric at that scale
  // too (run/prototype_metrics.h).
  const std::size_t model = names.size();
  for (std::size_t i = 0; i < model; ++i)
    if (const auto d = metric_dimension(names[i]))
      names.push_back(prototype_metric_name(names[i], *d));
  names.push_back("scale_lambda");
  return names;
}

}  // namespace

bool is_known_metric(const std::string& metric) {
  for (const auto& m : known_metrics())
    if (metric == m) return true;
  return false;
}

std::string known_metric_names() {
  std::string s;
  for (const auto& m : known_metrics()) s += (s.empty() ? "" : ", ") + m;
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
