#pragma once
/// The objective and constraints of an optimisation study applied to a design's metrics.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "study/optimize_spec.h"

namespace shelter {

/// True for a metric a shelter run reports (or will, with the mooring: tension_max,
/// lines_broken).
bool is_known_metric(const std::string& metric);

/// The known metric names, for messages.
std::string known_metric_names();

/// Metrics the evaluator gives before any simulation (design constraints use only these).
bool is_design_metric(const std::string& metric);

/// Sum of weight * metric / scale; empty when a metric is missing or not finite.
std::optional<double> objective_value(const std::vector<ObjectiveTerm>& terms,
                                      const std::map<std::string, double>& metrics);

/// A constraint normalised to NLopt's form g <= 0: (metric - limit) / |limit| for <=, the
/// opposite for >= (|limit| taken as 1 when the limit is 0); empty when the metric is missing.
std::optional<double> constraint_value(const MetricConstraint& c,
                                       const std::map<std::string, double>& metrics);

/// How far the metric is inside its bound, in the metric's unit (negative: violated).
std::optional<double> constraint_margin(const MetricConstraint& c,
                                        const std::map<std::string, double>& metrics);

/// The first design constraint the metrics violate, described; "" when all hold.
std::string violated_design_constraint(const std::vector<MetricConstraint>& constraints,
                                       const std::map<std::string, double>& metrics);

}  // namespace shelter
