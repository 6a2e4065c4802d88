#include "cost_display.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "commands.h"
#include "progress_bar.h"
#include "store/store_schema.h"
#include "store/study_store.h"

namespace shelter::cli {

CostModel cost_model_for(const std::string& db) {
  if (db.empty() || !std::filesystem::is_regular_file(db) || stored_schema_version(db) == 0)
    return CostModel();
  StudyStore store(db);
  return CostModel(stored_cost_samples(store));
}

std::string predicted_text(double seconds) {
  return "about " + format_duration(seconds);
}

void print_prediction(const CostPrediction& p, int threads) {
  std::printf("estimate  ~%.0f particles, dt ~%.3g s, ~%.0f steps (%.3g particle-steps)\n",
              p.size.particles, p.size.dt, p.size.steps, p.size.cost);
  std::printf("          memory ~%.0f MB, wall %s on %d thread(s)\n", p.memory_mb,
              predicted_text(p.seconds).c_str(), threads);
  std::printf("          rate: %s\n", p.basis.c_str());
}

int report_cost_model(const std::string& db) {
  if (const int bad = check_store_file(db); bad != kExitOk) return bad;
  StudyStore store(db);
  const auto samples = stored_cost_samples(store);
  std::printf(
      "Cost model of %s: wall = work x rate, work = estimated particles x steps x "
      "(h/dp / 1.3)^3, fitted to %zu stored runs (complete, not cache hits)\n",
      db.c_str(), samples.size());
  std::map<std::pair<std::string, int>, std::vector<double>> rates;
  for (const auto& s : samples)
    if (s.work > 0 && s.wall_s > 0) rates[{s.cost_class, s.threads}].push_back(s.wall_s / s.work);
  std::printf("  %-24s %7s %5s %14s %14s\n", "class", "threads", "runs", "median s/work", "work/s");
  for (auto& [k, v] : rates) {
    std::sort(v.begin(), v.end());
    const double m = v[v.size() / 2];
    std::printf("  %-24s %7d %5zu %14.3g %14.3g\n", k.first.c_str(), k.second, v.size(), m, 1 / m);
  }
  const CostModelCheck c = check_cost_model(samples);
  if (c.predicted == 0) {
    std::printf("Check: no run has another of its class to be predicted from\n");
    return kExitOk;
  }
  std::printf(
      "Check (each run predicted from all the others): %d runs, predicted / measured "
      "median %.2f, worst %.2f, %.0f%% within a factor 2\n",
      c.predicted, c.median_ratio, c.worst_ratio, 100 * c.within_2x);
  return kExitOk;
}

void add_estimate_flags(CLI::App& cmd, bool& estimate, bool& json,
                        const std::string& estimate_help) {
  cmd.add_flag("--estimate", estimate, estimate_help);
  cmd.add_flag("--json", json,
               "With --estimate: the prediction as JSON (the keys of the API's estimate)")
      ->needs("--estimate");
}

}  // namespace shelter::cli
