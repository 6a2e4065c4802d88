#include "optimize_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "search/answer_verification.h"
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

void print_verification(const json& v) {
  if (!v.is_object()) return;
  std::printf("verification at dp =");
  for (const auto& h : v.value("spacings", json::array()))
    if (h.is_number()) std::printf(" %g", h.get<double>());
  std::printf(" m (grid convergence index, Celik et al. 2008)");
  if (v.value("scatter", false))
    std::printf(", and at the finest with the time step perturbed (run-to-run scatter)");
  std::printf("\n");
  int rank = 0;
  for (const auto& d : v.value("designs", json::array())) {
    std::printf("  %-10s %s\n", rank++ == 0 ? "answer" : "runner-up",
                params_text(d.value("params", json::object())).c_str());
    std::printf("    objective by spacing:");
    for (const auto& x : d.value("values", json::array()))
      x.is_number() ? std::printf(" %.6g", x.get<double>()) : std::printf(" -");
    std::printf("  (trials");
    for (const auto& t : d.value("trials", json::array())) std::printf(" %d", t.get<int>());
    std::printf(")\n");
    if (d.contains("scatter_run")) {
      const json& s = d["scatter_run"];
      std::printf("    scatter run: ");
      s["value"].is_number() ? std::printf("%.6g", s["value"].get<double>()) : std::printf("-");
      std::printf("  (trial %d, CFL x %g)\n", s.value("trial", -1), s.value("cfl_factor", 1.0));
    }
    if (!d.value("ok", false)) {
      std::printf("    not verified: %s\n", d.value("reason", "").c_str());
      continue;
    }
    const json& o = d["objective"];
    auto parts = [](const json& b) {
      auto num = [&b](const char* k) {
        return b.contains(k) && b[k].is_number() ? b[k].get<double>() : NAN;
      };
      char buf[96];
      if (std::isfinite(num("scatter")))
        std::snprintf(buf, sizeof(buf), "grid %.2g, scatter %.2g", num("grid_uncertainty"),
                      num("scatter"));
      else
        std::snprintf(buf, sizeof(buf), "grid %.2g, scatter not measured", num("grid_uncertainty"));
      return std::string(buf);
    };
    std::printf("    objective  %s (%s; GCI %.1f%%; %s)", o.value("text", "").c_str(),
                parts(o).c_str(), o["gci"].is_number() ? 100 * o["gci"].get<double>() : INFINITY,
                o.value("basis", "").c_str());
    if (o.value("observed_order", false) && o["extrapolated"].is_number())
      std::printf(", extrapolated %.6g", o["extrapolated"].get<double>());
    std::printf("\n");
    const json metrics = d.value("metrics", json::object());
    for (const auto& [name, m] : metrics.items())
      std::printf("    %-10s %s (%s)\n", name.c_str(), m.value("text", "").c_str(),
                  parts(m).c_str());
  }
  std::printf("verdict: %s: %s\n", v.value("verdict", "").c_str(), v.value("text", "").c_str());
}

void print_stored_answer(const json& result) {
  if (!result.is_object() || !result.contains("answer")) return;
  const json& a = result["answer"];
  std::printf("answer    trial %d (%s, dp = %g m): objective %.6g", a.value("trial", -1),
              a.value("phase", "").c_str(), a.value("fidelity_dp", 0.0), a.value("objective", NAN));
  if (a.contains("uncertainty") && a["uncertainty"].is_number())
    std::printf(
        ", verified %s (%s)",
        value_with_uncertainty(a.value("verified_objective", NAN), a["uncertainty"].get<double>())
            .c_str(),
        a.value("verdict", "").c_str());
  std::printf("\n          %s\n", params_text(a.value("params", json::object())).c_str());
  if (result.contains("verification")) print_verification(result["verification"]);
}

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
  if (r.verification) {
    print_verification(verification_json(*r.verification, spec));
  } else if (!spec.verify.empty()) {
    std::printf("verification: not run (no feasible design, or the study stopped before it)\n");
  }
}

}  // namespace shelter::cli
