#include "optimize_report.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "search/design_score.h"

namespace shelter::cli {

using nlohmann::json;

namespace {

std::string params_text(const json& params) {
  std::string s;
  for (const auto& [k, v] : params.items()) {
    char buf[64];
    if (v.is_number_float())
      std::snprintf(buf, sizeof(buf), "%.6g", v.get<double>());
    else
      std::snprintf(buf, sizeof(buf), "%s", v.dump().c_str());
    s += (s.empty() ? "" : " ") + k + "=" + buf;
  }
  return s;
}

/// The metrics worth showing: the record list, else those of the objective and constraints.
std::vector<std::string> shown_metrics(const OptimizeSpec& spec) {
  if (!spec.record.empty()) return spec.record;
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& t : spec.objective)
    if (seen.insert(t.metric).second) out.push_back(t.metric);
  for (const auto& c : spec.constraints)
    if (seen.insert(c.metric).second) out.push_back(c.metric);
  return out;
}

void print_design(const char* title, const Evaluation& e, const OptimizeSpec& spec) {
  std::printf("%s: trial %d (%s, dp = %g m)\n", title, e.trial, e.phase.c_str(), e.fidelity_dp);
  std::printf("  design     %s\n", params_text(e.params).c_str());
  std::printf("  objective  %.6g\n", e.objective);
  std::printf("  metrics   ");
  for (const auto& [k, v] : e.metrics)
    if (is_known_metric(k)) std::printf(" %s=%.6g", k.c_str(), v);
  std::printf("\n");
  for (const auto& c : spec.constraints) {
    const auto margin = constraint_margin(c, e.metrics);
    if (margin)
      std::printf("  constraint %-28s margin %+.6g (%s)\n", c.text.c_str(), *margin,
                  *margin >= 0 ? "met" : "VIOLATED");
    else
      std::printf("  constraint %-28s not measured\n", c.text.c_str());
  }
}

}  // namespace

void print_evaluation(const Evaluation& e, const OptimizeSpec& spec) {
  std::printf("trial %-4d %-6s %s -> %s", e.trial, e.phase.c_str(), params_text(e.params).c_str(),
              state_name(e.status));
  if (e.cached) std::printf(" (cached)");
  if (e.simulated) std::printf(" %.2f s", e.wall_s);
  std::printf(" objective=%.6g%s", e.objective, e.feasible ? "" : " infeasible");
  for (const auto& m : shown_metrics(spec))
    if (const auto it = e.metrics.find(m); it != e.metrics.end())
      std::printf(" %s=%.6g", m.c_str(), it->second);
  if (!e.reason.empty()) std::printf(" (%s)", e.reason.c_str());
  std::printf("\n");
  std::fflush(stdout);
}

void print_report(const OptimizeReport& r, const OptimizeSpec& spec, long long study_id,
                  int replayed) {
  int simulated = 0, cached = 0, pruned = 0, skipped = 0;
  for (const auto& e : r.evaluations) {
    simulated += e.simulated;
    cached += e.cached;
    pruned += e.status == TrialState::Pruned && e.simulated;
    skipped += e.status == TrialState::Pruned && !e.simulated && !std::isfinite(e.pruned_bound);
  }
  std::printf("\nstudy %lld %s: %s in %.1f s\n", study_id, spec.name.c_str(), state_name(r.status),
              r.wall_s);
  std::printf("  %s\n", r.status_text.c_str());
  std::printf(
      "  %zu evaluations: %d simulated, %d cache hits, %d replayed, %d pruned, %d not "
      "simulated (design constraint)\n",
      r.evaluations.size(), simulated, cached, replayed, pruned, skipped);
  if (r.best_search < 0) {
    std::printf("no feasible design found\n");
    return;
  }
  print_design("best design (search)", r.evaluations[r.best_search], spec);
  for (int i : r.refined) print_design("refined", r.evaluations[i], spec);
  if (r.answer >= 0 && r.answer != r.best_search)
    std::printf("answer: trial %d (best refined design)\n", r.evaluations[r.answer].trial);
  else if (!r.refined.empty())
    std::printf("answer: trial %d (no refined design was feasible: the best search design)\n",
                r.evaluations[r.best_search].trial);
}

}  // namespace shelter::cli
