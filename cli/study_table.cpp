#include "study_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "study/metric_grade.h"

namespace shelter::cli {

std::string short_name(const std::string& pointer) {
  const auto at = pointer.rfind('/');
  return at == std::string::npos ? pointer : pointer.substr(at + 1);
}

namespace {

std::string cell(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.4g", v.get<double>());
    return buf;
  }
  return v.is_null() ? "" : v.dump();
}

}  // namespace

std::string trial_table(const StudyRecord& s, const std::vector<TrialRecord>& trials,
                        const std::vector<std::string>& metrics) {
  std::vector<std::string> header = {"trial", "status"};
  for (const auto& p : s.parameters) header.push_back(short_name(p));
  for (const auto& m : metrics) header.push_back(m);
  std::vector<std::vector<std::string>> rows;
  bool screening = false;
  for (const auto& t : trials) {
    std::vector<std::string> row = {std::to_string(t.number), state_name(t.status)};
    for (const auto& p : s.parameters) row.push_back(t.params.contains(p) ? cell(t.params[p]) : "");
    const std::vector<std::string> coarse = screening_grade_metrics(t.metrics);
    for (const auto& m : metrics) {
      const auto it = t.metrics.find(m);
      const bool mark = std::find(coarse.begin(), coarse.end(), m) != coarse.end();
      screening = screening || mark;
      row.push_back(it != t.metrics.end() && std::isfinite(it->second)
                        ? cell(it->second) + (mark ? "~" : "")
                        : "-");
    }
    rows.push_back(std::move(row));
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& r : rows) width[c] = std::max(width[c], r[c].size());
  }
  auto line = [&](const std::vector<std::string>& r) {
    std::string out;
    for (std::size_t c = 0; c < r.size(); ++c) {
      // text left, numbers right
      const bool left = c == 1 || (c >= 2 && c < 2 + s.parameters.size() &&
                                   !r[c].empty() && !std::isdigit(static_cast<unsigned char>(r[c][0])));
      std::string padded = r[c];
      const std::string pad(width[c] - r[c].size(), ' ');
      padded = left ? padded + pad : pad + padded;
      out += (c == 0 ? "" : "  ") + padded;
    }
    return out + "\n";
  };
  std::string out = line(header);
  std::size_t total = 0;
  for (auto w : width) total += w + 2;
  out += std::string(total - 2, '-') + "\n";
  for (const auto& r : rows) out += line(r);
  if (screening)
    out += "~ screening-grade: computed at a dp / L outside the metric's converged range in the "
           "accuracy-cost study (docs/accuracy-cost.md); good for ranking, not for sizing\n";
  return out;
}

}  // namespace shelter::cli
