#include "core/series_signal.h"

namespace shelter {

std::vector<double> series_column(const SimState& st, const std::string& name) {
  std::vector<double> out;
  for (std::size_t c = 0; c < st.series_names.size(); ++c)
    if (st.series_names[c] == name) {
      for (const auto& row : st.series) out.push_back(row[c]);
      break;
    }
  return out;
}

std::vector<double> moving_average(const std::vector<double>& t, const std::vector<double>& v, double width) {
  std::vector<double> out(v.size());
  std::size_t lo = 0, hi = 0;
  double sum = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    while (hi < v.size() && t[hi] <= t[i] + 0.5 * width) sum += v[hi++];
    while (t[lo] < t[i] - 0.5 * width) sum -= v[lo++];
    out[i] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

}  // namespace shelter
