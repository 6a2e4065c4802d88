#pragma once
/// Exact running lower bounds of max-type metrics from a growing series, for pruning: the part
/// of the final maximum already certain while the run is still going.
#include <limits>
#include <string>
#include <vector>

namespace shelter {

/// True for the metrics pruning may watch (a running max that never overestimates the final).
bool is_prunable_metric(const std::string& metric);

/// Names of the prunable metrics, for messages.
std::string prunable_metric_names();

/// Follows one prunable metric over the rows of a running simulation's series.
class RunningMax {
 public:
  /// Watches `metric` in a series with these columns ("t" first).
  RunningMax(const std::string& metric, const std::vector<std::string>& names);
  /// Takes in the rows sampled so far and returns the largest value of the metric the final
  /// result is certain to reach (only samples whose filter window is complete count);
  /// -infinity while none is known.
  double update(const std::vector<std::vector<double>>& rows);
  /// The bound of the last update.
  double value() const { return value_; }

 private:
  bool filtered(const std::vector<std::vector<double>>& rows, std::size_t i, int c,
                double& out) const;
  std::vector<int> columns_;  // one column (fx) or two (support_x, support_y: their magnitude)
  std::size_t next_ = 0;      // first row whose window was not complete yet
  double value_ = -std::numeric_limits<double>::infinity();
};

}  // namespace shelter
