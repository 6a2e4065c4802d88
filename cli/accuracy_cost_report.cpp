#include "accuracy_cost_report.h"

#include "search/answer_verification.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>

#include "store/study_export.h"

namespace shelter::cli {

namespace {

/// A knob's value as the table shows it ("-" when the label has none).
std::string value_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", v.get<double>());
    return buf;
  }
  return v.is_null() ? "-" : v.dump();
}

/// The value of `k` in `m`, when it is there and finite.
std::optional<double> finite_at(const std::map<std::string, double>& m, const std::string& k) {
  const auto it = m.find(k);
  if (it == m.end() || !std::isfinite(it->second)) return std::nullopt;
  return it->second;
}

/// A relative error as a percentage for the table ("-" when unknown).
std::string percent(const std::map<std::string, double>& m, const std::string& k) {
  const auto v = finite_at(m, k);
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f%%", 100 * *v);
  return buf;
}

/// A number for the CSV: the shortest text that reads back as the same double ("" when it is
/// not finite).
std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  return std::string(buf, end);
}

/// The value of `k` in `m` for the CSV ("" when unknown).
std::string csv_number(const std::map<std::string, double>& m, const std::string& k) {
  const auto v = finite_at(m, k);
  return v ? csv_number(*v) : "";
}

/// True when trial `number` is on the Pareto front `key` ("case/measure").
bool on_front(const AccuracyCostReport& r, const std::string& key, int number) {
  const auto it = r.pareto.find(key);
  return it != r.pareto.end() &&
         std::find(it->second.begin(), it->second.end(), number) != it->second.end();
}

/// The trial with grid position `n`, or null.
const AccuracyCostTrial* trial_number(const AccuracyCostReport& r, int n) {
  for (const auto& t : r.trials)
    if (t.number == n) return &t;
  return nullptr;
}

}  // namespace

void print_accuracy_cost(const AccuracyCostReport& r, const std::string& db) {
  std::printf("Accuracy against cost: study %s (id %lld) in %s, %zu trials\n", r.study.c_str(),
              static_cast<long long>(r.study_id), db.c_str(), r.trials.size());
  std::printf(
      "Error: a dam break against Martin & Moyce (1952) (relative RMS of the residual column and "
      "of the front); a shelter's metric against the Richardson extrapolation of its three finest "
      "spacings when they converge monotonically, else against the finest run (whose own error is "
      "then unknown: '-'). Wall time is the run's own (a cached trial's source run); memory is "
      "the particle arrays. * = on the Pareto front of error against wall time.\n");
  for (const auto& [case_name, measures] : r.measures) {
    std::printf("\n%s\n  %-5s %-18s %-8s %-8s %9s %7s %9s %3s %8s", case_name.c_str(), "trial",
                "knob", "value", "dp (m)", "particles", "steps", "wall (s)", "thr", "mem (MB)");
    for (const auto& m : measures) std::printf(" %13s", m.c_str());
    std::printf("\n");
    for (const auto& t : r.trials) {
      if (t.case_name != case_name) continue;
      std::printf("  %-5d %-18s %-8s %-8.4g %9.0f %7.0f %9.1f %3d %8.1f", t.number, t.knob.c_str(),
                  value_text(t.value).c_str(), t.dp, t.particles, t.steps, t.wall_s, t.threads,
                  t.memory_mb);
      for (const auto& m : measures) {
        const std::string cell =
            percent(t.errors, m) + (on_front(r, case_name + "/" + m, t.number) ? "*" : " ");
        std::printf(" %13s", cell.c_str());
      }
      if (t.status != TrialState::Complete) std::printf("  %s: %s", state_name(t.status), t.reason.c_str());
      std::printf("\n");
    }
  }
  if (!r.references.empty()) std::printf("\nReferences of the shelter measures:\n");
  for (const auto& f : r.references) {
    std::printf("  %-14s %-16s finest %.4g (dp %g m)", f.case_name.c_str(), f.measure.c_str(),
                f.finest, f.finest_dp);
    if (f.extrapolated) std::printf(", extrapolated %.4g", *f.extrapolated);
    if (std::isfinite(f.uncertainty))
      std::printf(", GCI %.1f%% (%s)", 100 * f.gci,
                  value_with_uncertainty(f.finest, f.uncertainty).c_str());
    std::printf(": %s\n", f.method.c_str());
  }
  std::printf(
      "\nCheapest setting within each tolerance (screening %.0f%%, search %.0f%%, final %.0f%%; a "
      "spacing only when every finer one is within it too):\n",
      100 * kScreeningTolerance, 100 * kSearchTolerance, 100 * kFinalTolerance);
  for (const auto& c : r.choices) {
    std::printf("  %-14s %-13s %-12s ", c.case_name.c_str(), c.measure.c_str(), c.use.c_str());
    const AccuracyCostTrial* t = trial_number(r, c.number);
    if (!t)
      std::printf("none of the trials is within %.0f%%\n", 100 * c.tolerance);
    else
      std::printf("trial %d (%s), %.1f s, error %.1f%%%s\n", t->number, t->variant.c_str(),
                  c.wall_s, 100 * c.error,
                  c.converged ? "" : " (against the finest run, not a converged value)");
  }
}

void print_accuracy_cost_csv(const AccuracyCostReport& r) {
  // Free text (the variant's name, the reason) last, so that a reader splitting on commas finds
  // every number in its place.
  std::printf(
      "case,measure,trial,knob,value,dp_m,particles,steps,wall_s,threads,memory_mb,cached,status,"
      "measured,error,error_vs_finest,on_front,variant,reason\n");
  for (const auto& [case_name, measures] : r.measures)
    for (const auto& m : measures)
      for (const auto& t : r.trials) {
        if (t.case_name != case_name) continue;
        const std::string value = t.value.is_string() ? t.value.get<std::string>()
                                  : t.value.is_null() ? ""
                                                      : t.value.dump();
        std::printf("%s,%s,%d,%s,%s,%s,%s,%s,%s,%d,%s,%d,%s,%s,%s,%s,%d,%s,%s\n",
                    csv_field(case_name).c_str(), csv_field(m).c_str(), t.number,
                    csv_field(t.knob).c_str(), csv_field(value).c_str(), csv_number(t.dp).c_str(),
                    csv_number(t.particles).c_str(), csv_number(t.steps).c_str(),
                    csv_number(t.wall_s).c_str(), t.threads, csv_number(t.memory_mb).c_str(),
                    t.cached ? 1 : 0, csv_field(state_name(t.status)).c_str(), csv_number(t.values, m).c_str(),
                    csv_number(t.errors, m).c_str(), csv_number(t.errors_vs_finest, m).c_str(),
                    on_front(r, case_name + "/" + m, t.number) ? 1 : 0,
                    csv_field(t.variant).c_str(), csv_field(t.reason).c_str());
      }
}

}  // namespace shelter::cli
