#include "execution/running_max.h"

#include <cmath>

#include "effects/body/body_output.h"

namespace shelter {

namespace {

int column(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return static_cast<int>(c);
  return -1;
}

}  // namespace

bool is_prunable_metric(const std::string& metric) {
  return metric == "fx_max" || metric == "support_max";
}

std::string prunable_metric_names() {
  return "fx_max, support_max";
}

RunningMax::RunningMax(const std::string& metric, const std::vector<std::string>& names) {
  if (metric == "fx_max") columns_ = {column(names, "fx")};
  if (metric == "support_max") columns_ = {column(names, "support_x"), column(names, "support_y")};
  for (int c : columns_)
    if (c < 0) columns_.clear();
}

/// Centred moving average of column c at row i over BodyOutput::kFilterS, as the final metric
/// reads it; false while later samples may still fall inside the window.
bool RunningMax::filtered(const std::vector<std::vector<double>>& rows, std::size_t i, int c,
                          double& out) const {
  const double half = 0.5 * BodyOutput::kFilterS, ti = rows[i][0];
  if (!(rows.back()[0] > ti + half)) return false;
  double sum = 0;
  int n = 0;
  for (std::size_t j = i + 1; j-- > 0 && rows[j][0] >= ti - half;) sum += rows[j][c], ++n;
  for (std::size_t j = i + 1; j < rows.size() && rows[j][0] <= ti + half; ++j)
    sum += rows[j][c], ++n;
  out = sum / n;
  return true;
}

double RunningMax::update(const std::vector<std::vector<double>>& rows) {
  if (columns_.empty()) return value_;
  for (; next_ < rows.size(); ++next_) {
    double sq = 0, v = 0;
    for (int c : columns_) {
      if (!filtered(rows, next_, c, v)) return value_;
      sq += v * v;
    }
    // fx_max keeps its sign (a single column); support_max is a magnitude.
    value_ = std::max(value_, columns_.size() == 1 ? v : std::sqrt(sq));
  }
  return value_;
}

}  // namespace shelter
