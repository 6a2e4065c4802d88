// The paper report as JSON (paper_report.h).
#include "reports/paper_report.h"

namespace shelter {

using nlohmann::json;

json paper_report_json(const PaperReport& r) {
  json statements = json::array();
  for (const auto& s : r.statements) {
    json checks = json::array();
    for (const auto& c : s.checks)
      checks.push_back({{"what", c.what},
                        {"column_m", c.column},
                        {"dp_m", c.dp},
                        {"verdict", verdict_name(c.verdict)},
                        {"result", c.result},
                        {"rule", c.rule},
                        {"numbers", c.numbers},
                        {"trials", c.trials}});
    json st = {{"id", s.id},
               {"claim", s.claim},
               {"source", s.source},
               {"verdict", verdict_name(s.verdict)},
               {"checks", checks}};
    st["fine_verdict"] = s.fine_verdict ? json(verdict_name(*s.fine_verdict)) : json(nullptr);
    statements.push_back(st);
  }
  json resolution = json::array();
  for (const auto& row : r.resolution) {
    json by_dp = json::array();
    for (const auto& [dp, v] : row.by_dp) by_dp.push_back({{"dp_m", dp}, {"value", v}});
    resolution.push_back({{"shape", row.shape},
                          {"column_m", row.column},
                          {"metric", row.metric},
                          {"by_dp", by_dp},
                          {"change_pct", row.change_pct ? json(*row.change_pct) : json(nullptr)}});
  }
  return {{"dp_m", r.options.dp},
          {"fine_dp_m", r.options.fine_dp},
          {"columns_m", r.options.columns},
          {"seed_case_trials", r.trials},
          {"rules",
           {{"direction", "agrees when the sign matches"},
            {"about_percent", "agrees within ±15 percentage points of the seed's figure"},
            {"over_percent", "agrees at the seed's figure minus 15 percentage points or more"},
            {"limit", "agrees when strictly below the seed's limit"},
            {"angle_range", "agrees within 1 deg of the seed's range"},
            {"inconclusive",
             "a needed trial is missing, unfinished, unstable or failed, or lacks the metric"},
            {"statement",
             "disagrees when any check disagrees, else inconclusive when any is, else agrees"}}},
          {"statements", statements},
          {"resolution", resolution}};
}

}  // namespace shelter
