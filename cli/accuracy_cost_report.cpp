#include "accuracy_cost_report.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

namespace shelter::cli {

namespace {

std::string value_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", v.get<double>());
    return buf;
  }
  return v.is_null() ? "-" : v.dump();
}

std::string percent(const std::map<std::string, double>& m, const std::string& k) {
  const auto it = m.find(k);
  if (it == m.end() || !std::isfinite(it->second)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f%%", 100 * it->second);
  return buf;
}

bool on_front(const AccuracyCostReport& r, const std::string& key, int number) {
  const auto it = r.pareto.find(key);
  return it != r.pareto.end() &&
         std::find(it->second.begin(), it->second.end(), number) != it->second.end();
}

const AccuracyCostTrial* trial_number(const AccuracyCostReport& r, int n) {
  for (const auto& t : r.trials)
    if (t.number == n) return &t;
  return nullptr;
}

/// The trials of a case's knob, in the knob's order, with the dp line's trial at the same
/// spacing as the knob's base setting (the point every knob line passes through).
std::vector<const AccuracyCostTrial*> knob_line(const AccuracyCostReport& r,
                                                const std::string& case_name,
                                                const std::string& knob) {
  std::vector<const AccuracyCostTrial*> line;
  for (const auto& t : r.trials)
    if (t.case_name == case_name && t.knob == knob) line.push_back(&t);
  if (knob != "dp" && !line.empty())
    for (const auto& t : r.trials)
      if (t.case_name == case_name && t.knob == "dp" && std::abs(t.dp - line[0]->dp) < 1e-9)
        line.push_back(&t);
  std::sort(line.begin(), line.end(), [](const AccuracyCostTrial* a, const AccuracyCostTrial* b) {
    return a->wall_s < b->wall_s;
  });
  return line;
}

std::vector<std::string> knobs_of(const AccuracyCostReport& r, const std::string& case_name) {
  std::vector<std::string> k;
  for (const auto& t : r.trials)
    if (t.case_name == case_name && std::find(k.begin(), k.end(), t.knob) == k.end())
      k.push_back(t.knob);
  return k;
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
    std::printf("  %-14s %-9s finest %.4g (dp %g m)", f.case_name.c_str(), f.measure.c_str(),
                f.finest, f.finest_dp);
    if (f.extrapolated) std::printf(", extrapolated %.4g", *f.extrapolated);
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

std::string write_accuracy_cost_chart(const AccuracyCostReport& r, const std::string& png) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> panels;  // (case, measure)
  for (const auto& [case_name, measures] : r.measures)
    for (const auto& m : measures) panels.push_back({case_name, m});
  if (panels.empty()) return "no trial has an error to draw";
  std::error_code ec;
  const fs::path dir =
      fs::temp_directory_path() / ("shelter_accuracy_" + std::to_string(::getpid()));
  fs::create_directories(dir, ec);
  if (ec) return "cannot make a scratch folder: " + ec.message();
  const int cols = panels.size() < 3 ? static_cast<int>(panels.size()) : 3;
  const int rows = static_cast<int>((panels.size() + cols - 1) / cols);
  std::ofstream gp(dir / "chart.gp");
  gp << "set terminal pngcairo noenhanced size " << 520 * cols << "," << 400 * rows
     << " font \",9\"\nset output '" << png << "'\nset logscale xy\nset grid\n"
     << "set key top right font \",8\"\nset multiplot layout " << rows << "," << cols << "\n";
  int file = 0;
  for (const auto& [case_name, measure] : panels) {
    std::string plot;
    auto data = [&](const std::vector<const AccuracyCostTrial*>& ts) {
      std::string name = std::to_string(file++);
      name.append(".dat");
      const fs::path f = dir / name;
      std::ofstream out(f);
      int n = 0;
      for (const auto* t : ts) {
        const auto it = t->errors.find(measure);
        if (it == t->errors.end() || !(it->second > 0) || !(t->wall_s > 0)) continue;
        out << t->wall_s << " " << 100 * it->second << "\n";
        ++n;
      }
      return std::make_pair(f.string(), n);
    };
    for (const auto& knob : knobs_of(r, case_name)) {
      const auto [f, n] = data(knob_line(r, case_name, knob));
      if (n == 0) continue;
      plot.append(plot.empty() ? "plot '" : ", '").append(f);
      plot.append("' using 1:2 with linespoints lw 1.5 pt 7 title '").append(knob).append("'");
    }
    std::vector<const AccuracyCostTrial*> front;
    for (int n : r.pareto.at(case_name + "/" + measure)) front.push_back(trial_number(r, n));
    const auto [f, n] = data(front);
    if (n > 0) {
      plot.append(plot.empty() ? "plot '" : ", '").append(f);
      plot.append("' using 1:2 with steps dt 2 lc rgb 'black' title 'Pareto front'");
    }
    gp << "set title '" << case_name << ": " << measure << "'\nset xlabel 'wall time (s)'\n"
       << "set ylabel 'error (%)'\n";
    if (plot.empty())
      gp << "set multiplot next\n";
    else
      gp << plot << "\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  const std::string cmd =
      "gnuplot '" + (dir / "chart.gp").string() + "' 2>'" + (dir / "gnuplot.err").string() + "'";
  const int rc = std::system(cmd.c_str());
  std::string why;
  if (rc != 0) {
    std::ifstream err(dir / "gnuplot.err");
    std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    why = "gnuplot failed (is it installed? scripts/setup installs gnuplot-nox): " + text;
  }
  fs::remove_all(dir, ec);
  return why;
}

}  // namespace shelter::cli
