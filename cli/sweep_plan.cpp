#include "sweep_plan.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "cost/scene_cost.h"
#include "cost_display.h"
#include "study/params_text.h"

namespace shelter::cli {

namespace {

/// Wall time of trials of these lengths on `jobs` slots, longest first to the freest slot.
double schedule_seconds(std::vector<double> seconds, int jobs) {
  std::sort(seconds.rbegin(), seconds.rend());
  std::vector<double> slot(static_cast<std::size_t>(std::max(1, jobs)), 0.0);
  for (double s : seconds) *std::min_element(slot.begin(), slot.end()) += s;
  return *std::max_element(slot.begin(), slot.end());
}

}  // namespace

double predicted_sweep_seconds(const ResolvedStudy& study, const SweepPlanCost& cost) {
  std::set<std::string> seen;
  std::vector<double> seconds;
  for (const auto& p : study.points)
    if (seen.insert(p.scene_hash).second && !cost.stored.count(p.scene_hash))
      seconds.push_back(cost.model->predict(p.parsed, cost.threads_per_job).seconds);
  return schedule_seconds(seconds, cost.jobs);
}

void print_sweep_plan(const ResolvedStudy& study, const SweepPlanCost* cost) {
  std::map<std::string, int> first_of;  // scene hash -> first trial with it
  double particles = 0, work = 0, peak_mb = 0;
  int distinct = 0, stored = 0;
  std::vector<double> seconds;
  std::string basis;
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
      ++stored;
      std::printf("  stored already (a cache hit)\n");
      continue;
    }
    if (cost) {
      const CostPrediction c = cost->model->predict(p.parsed, cost->threads_per_job);
      seconds.push_back(c.seconds);
      peak_mb = std::max(peak_mb, c.memory_mb);
      basis = c.basis;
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
  double total = 0;
  for (double s : seconds) total += s;
  std::printf(
      "\nestimate: %d stored already, %zu to run: %s of trial time, wall %s on %d job(s) x "
      "%d thread(s), peak ~%.0f MB a trial x %d at once (rate: %s; nothing stored or run)\n",
      stored, seconds.size(), predicted_text(total).c_str(),
      predicted_text(schedule_seconds(seconds, cost->jobs)).c_str(), cost->jobs,
      cost->threads_per_job, peak_mb, std::min<int>(cost->jobs, seconds.size()),
      basis.empty() ? "none needed" : basis.c_str());
}

}  // namespace shelter::cli
