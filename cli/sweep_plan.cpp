#include "sweep_plan.h"

#include <cstdio>
#include <map>
#include <string>

#include "cost_estimate.h"

namespace shelter::cli {

void print_sweep_plan(const ResolvedStudy& study) {
  std::map<std::string, int> first_of;  // scene hash -> first trial with it
  double particles = 0, cost = 0;
  int distinct = 0;
  for (const auto& p : study.points) {
    std::string params;
    for (const auto& [k, v] : p.params.items())
      params += (params.empty() ? "" : " ") + k + "=" + v.dump();
    const CostEstimate e = estimate_cost(p.parsed);
    std::printf("trial %-4d %s\n           scene %.12s  dp %g m  ~%.0f particles  ~%.0f steps",
                p.number, params.c_str(), p.scene_hash.c_str(), p.fidelity_dp, e.particles,
                e.steps);
    const auto [it, fresh] = first_of.emplace(p.scene_hash, p.number);
    if (fresh) {
      ++distinct;
      particles += e.particles;
      cost += e.cost;
      std::printf("\n");
    } else {
      std::printf("  same scene as trial %d (a cache hit, not run again)\n", it->second);
    }
  }
  std::printf(
      "study %s: %zu trials, %d distinct scenes to run, ~%.3g particles in all, ~%.3g "
      "particle-steps (dry run: nothing stored or run)\n",
      study.spec.name.c_str(), study.points.size(), distinct, particles, cost);
}

}  // namespace shelter::cli
