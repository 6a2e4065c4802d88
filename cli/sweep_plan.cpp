#include "sweep_plan.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include "cost/scene_cost.h"
#include "cost/study_time.h"
#include "cost_display.h"
#include "study/params_text.h"

namespace shelter::cli {

void print_sweep_plan(const ResolvedStudy& study, const SweepPlanCost* cost) {
  std::map<std::string, int> first_of;  // scene hash -> first trial with it
  double particles = 0, work = 0;
  int distinct = 0;
  for (const auto& p : study.points) {
    const std::string params = params_text(p.params, " ");
    const CostEstimate e = estimate_cost(p.parsed);
    std::printf("trial %-4d %s\n           scene %.12s  dp %g m  ~%.0f particles  ~%.0f steps",
                p.number, params.c_str(), p.scene_hash.c_str(), p.fidelity_dp, e.particles,
                e.steps);
    const auto [it, fresh] = first_of.emplace(p.scene_hash, p.number);
    if (!fresh) {
      std::printf("  same scene as trial %d (a cache hit, not run again)\n", it->second);
      continue;
    }
    ++distinct;
    particles += e.particles;
    work += e.cost;
    if (cost && cost->stored.count(p.scene_hash)) {
      std::printf("  stored already (a cache hit)\n");
      continue;
    }
    if (cost) {
      const CostPrediction c = cost->model->predict(p.parsed, cost->threads_per_job);
      std::printf("  ~%.0f MB  %s", c.memory_mb, predicted_text(c.seconds).c_str());
    }
    std::printf("\n");
  }
  std::printf(
      "study %s: %zu trials, %d distinct scenes to run, ~%.3g particles in all, ~%.3g "
      "particle-steps",
      study.spec.name.c_str(), study.points.size(), distinct, particles, work);
  if (!cost) {
    std::printf(" (dry run: nothing stored or run)\n");
    return;
  }
  const StudyTime t =
      predict_sweep_time(study, *cost->model, cost->threads_per_job, cost->jobs, cost->stored);
  std::printf(
      "\nestimate: %d stored already, %d to run: %s of trial time, wall %s on %d job(s) x "
      "%d thread(s), peak ~%.0f MB a trial x %d at once (rate: %s; nothing stored or run)\n",
      t.stored, t.to_run, predicted_text(t.total_s).c_str(),
      predicted_text(t.wall_s).c_str(), cost->jobs, cost->threads_per_job, t.peak_mb,
      std::min(cost->jobs, t.to_run), t.basis.empty() ? "none needed" : t.basis.c_str());
}

}  // namespace shelter::cli
