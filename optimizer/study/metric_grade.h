#pragma once
/// Which metrics a trial's resolution resolves: the converged ranges the accuracy-cost study
/// measured (docs/accuracy-cost.md, "Grid convergence of the design metrics"), as the one rule
/// the sweep table, the export, the API and the web page mark a value by. A value computed at a
/// spacing outside its metric's converged range is screening-grade: good for ranking shapes,
/// not for sizing a structure.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace shelter {

/// The metric a trial carries for where it sits on the accuracy-cost study's axis: the fluid
/// particle spacing over the hull length.
inline constexpr const char* kDpOverLengthMetric = "dp_over_length";

/// The largest dp / L at which the accuracy-cost study found `metric` converged (under WCSPH,
/// the default scheme); 0 when it found no converged range (the peaks: always screening-grade);
/// empty when the metric is not graded (geometry, counts, the safeguard's share).
std::optional<double> converged_dp_over_length(const std::string& metric);

/// The metrics among `metrics` that are screening-grade at the trial's dp / L (none when the
/// trial does not carry dp_over_length: an older store), in name order.
std::vector<std::string> screening_grade_metrics(const std::map<std::string, double>& metrics);

}  // namespace shelter
