#pragma once
/// Exact running lower bounds of max-type metrics from a growing series, for pruning: the part
/// of the final maximum already certain while the run is still going.
#include <limits>
#include <string>
#include <vector>

#include "run/peak_filter.h"

namespace shelter {

/// True for the metrics pruning may watch (a running max that never overestimates the final).
bool is_prunable_metric(const std::string& metric);

/// Names of the prunable metrics, for messages.
std::string prunable_metric_names();

/// Follows one prunable metric over the rows of a running simulation's series, through the
/// metric's own filter (peak_load_filter), so the bound is a value the final metric reaches.
class RunningMax {
 public:
  /// Watches `metric` in a series with these columns ("t" first).
  RunningMax(const std::string& metric, const std::vector<std::string>& names);
  /// Takes in the rows sampled so far (the rows given before and any new ones) and returns the
  /// largest value of the metric the final result is certain to reach (only samples whose
  /// filter window is complete count); -infinity while none is known.
  double update(const std::vector<std::vector<double>>& rows);
  /// Takes in the rows of a finished run: every window is then complete and the bound is the
  /// metric's final value.
  double finish(const std::vector<std::vector<double>>& rows);
  /// The bound of the last update.
  double value() const { return value_; }

 private:
  double take(const std::vector<std::vector<double>>& rows, bool closed);
  std::vector<int> columns_;  // one column (fx) or two (support_x, support_y: their magnitude)
  std::vector<MovingAverage> filters_;  // one per column
  std::size_t fed_ = 0;                 // rows fed to the filters
  std::size_t next_ = 0;                // first sample not in the bound yet
  double value_ = -std::numeric_limits<double>::infinity();
};

}  // namespace shelter
