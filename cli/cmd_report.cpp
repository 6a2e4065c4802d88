// `shelter report paper|accuracy-cost|cost-model --db FILE` and `shelter report yeh-petroff
// RUN...`: the seed paper's statements against a store (reports/paper_report.h), what accuracy
// costs in time (reports/accuracy_cost.h), the cost model's fit (cost_display.h) and runs against
// Yeh & Petroff's measured bore on a column (yeh_petroff_report.h).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "accuracy_cost_report.h"
#include "commands.h"
#include "cost_display.h"
#include "reports/paper_report.h"
#include "store/store_schema.h"
#include "store/study_export.h"
#include "store/study_store.h"
#include "yeh_petroff_report.h"

namespace shelter::cli {

namespace {

/// The options of the three reports (each reads the ones it has).
struct ReportArgs {
  std::string db;
  std::string study = "accuracy_cost";  // accuracy-cost: the study reported on
  double dp = 0.02;                     // paper: the statements' resolution (m)
  double fine_dp = 0.015;               // paper: the convergence checks' resolution (m)
  bool json = false;
  bool cases = false;             // paper: the seed-case trials as CSV instead of the report
  bool csv = false;               // accuracy-cost: the errors as CSV instead of the table
  std::vector<std::string> runs;  // yeh-petroff: run directories
  std::string data = SHELTER_DEFAULT_REFERENCE_DIR;  // yeh-petroff: the measurement's folder
};

/// The verdict rules, printed at the head of the paper report (reports/paper_checks.h).
const char* const kRules =
    "Rules: a direction claim (a < b, an order) agrees when the sign matches; \"about X%\" agrees "
    "within ±15 percentage points; \"over X%\" / \"X% or more\" agrees at X - 15 points or more; "
    "a limit (< 1.5, < 0.2 g, < 3 deg) is strict; \"about 3-4 deg\" agrees within 1 deg of the "
    "range. A check is inconclusive when a trial it needs is missing, unfinished, unstable or "
    "failed, or lacks the metric. A statement disagrees when any of its checks disagrees, else "
    "is inconclusive when any is, else agrees; checks at the finer dp give their own verdict.";

/// "N checks: a agree, d disagree, i inconclusive" over a statement's checks at `dp`.
std::string counts_text(const PaperStatement& s, double dp) {
  int n = 0, agree = 0, disagree = 0;
  for (const auto& c : s.checks) {
    if (c.dp != dp) continue;
    ++n;
    agree += c.verdict == Verdict::Agrees;
    disagree += c.verdict == Verdict::Disagrees;
  }
  return std::to_string(n) + " checks: " + std::to_string(agree) + " agree, " +
         std::to_string(disagree) + " disagree, " + std::to_string(n - agree - disagree) +
         " inconclusive";
}

/// The paper report as text: the verdicts, each check with its rule, the resolution table.
void print_text(const PaperReport& r, const std::string& db) {
  int tally[3] = {0, 0, 0};
  for (const auto& s : r.statements) ++tally[static_cast<int>(s.verdict)];
  std::printf(
      "Seed statements (Ardianti et al. 2017) against %s: %d seed-case trials; statements at dp "
      "%g m, finer checks at dp %g m\n",
      db.c_str(), r.trials, r.options.dp, r.options.fine_dp);
  std::printf("Statements: %d agree, %d disagree, %d inconclusive\n", tally[0], tally[1], tally[2]);
  std::printf("%s\n", kRules);
  for (const auto& s : r.statements) {
    std::printf("\n%d  %-12s %s (%s) [%s]", s.id, verdict_name(s.verdict), s.claim.c_str(),
                s.source.c_str(), counts_text(s, r.options.dp).c_str());
    if (s.fine_verdict)
      std::printf("; at dp %g m: %s", r.options.fine_dp, verdict_name(*s.fine_verdict));
    std::printf("\n");
    for (const auto& c : s.checks)
      std::printf("   %-12s %s | %s: %s | rule: %s\n", verdict_name(c.verdict), c.where.c_str(),
                  c.what.c_str(), c.result.c_str(), c.rule.c_str());
  }
  std::printf("\nResolution (fixed shelters; steady: within %g%% from dp %g m to the finest):\n",
              kSteadyChangePct, r.options.dp);
  if (r.resolution.empty())
    std::printf("   not available: no fixed seed shape is stored at two resolutions\n");
  for (const auto& row : r.resolution) {
    std::printf("   %s, column %.3f m, %s:", row.shape.c_str(), row.column, row.metric.c_str());
    for (const auto& [dp, v] : row.by_dp) std::printf(" dp %g %.3g;", dp, v);
    if (row.change_pct)
      std::printf(" change %+.0f%% (%s)\n", *row.change_pct,
                  std::abs(*row.change_pct) <= kSteadyChangePct ? "steady" : "not converged");
    else
      std::printf(" change not available (no trial at dp %g m)\n", r.options.dp);
  }
}

/// The seed-case trials as CSV, for scripts (scripts/plot_paper): which trial is which case.
void print_cases(const PaperTrials& trials) {
  static const char* const kMetrics[] = {
      "h2",           "u2",          "fx_max",       "fx_mean",       "fx_max_star",
      "fx_mean_star", "support_max", "support_mean", "tension_max",   "ax_max_g",
      "ay_max_g",     "az_max_g",    "roll_max_deg", "pitch_max_deg", "pitch_mean_deg"};
  std::printf("trial_id,study_id,study,number,shape,holding,line,column_m,dp_m,status");
  for (const char* m : kMetrics) std::printf(",%s", m);
  std::printf("\n");
  for (const auto& t : trials.all()) {
    std::printf("%lld,%lld,%s,%d,%s,%s,%s,%g,%g,%s", static_cast<long long>(t.id),
                static_cast<long long>(t.study_id), csv_field(t.study).c_str(), t.number,
                t.what.shape.c_str(), t.what.holding.c_str(), t.what.line.c_str(), t.what.column,
                t.what.dp, state_name(t.status));
    for (const char* m : kMetrics) {
      const auto it = t.metrics.find(m);
      if (it != t.metrics.end() && std::isfinite(it->second))
        std::printf(",%.9g", it->second);
      else
        std::printf(",");
    }
    std::printf("\n");
  }
}

/// `shelter report paper`.
int report(const ReportArgs& a) {
  if (const int bad = check_store_file(a.db); bad != kExitOk) return bad;
  if (!(a.dp > 0) || !(a.fine_dp > 0)) {
    std::fprintf(stderr, "error: --dp, --fine-dp: must be > 0 (m)\n");
    return kExitBadInput;
  }
  try {
    StudyStore store(a.db);
    PaperReportOptions o;
    o.dp = a.dp;
    o.fine_dp = a.fine_dp;
    const PaperTrials trials(collect_paper_trials(store));
    if (a.cases) {
      print_cases(trials);
      return kExitOk;
    }
    const PaperReport r = build_paper_report(trials, o);
    if (a.json)
      std::cout << paper_report_json(r).dump(2) << "\n";
    else
      print_text(r, a.db);
    return kExitOk;
  } catch (const StoreError& e) {
    std::fprintf(stderr, "error: --db %s: %s\n", a.db.c_str(), e.what());
    return kExitError;
  } catch (const nlohmann::json::exception& e) {
    std::fprintf(stderr, "error: --db %s: a stored scene is not valid JSON: %s\n", a.db.c_str(),
                 e.what());
    return kExitError;
  }
}

/// `shelter report accuracy-cost`.
int report_accuracy_cost(const ReportArgs& a) {
  if (const int bad = check_store_file(a.db); bad != kExitOk) return bad;
  try {
    StudyStore store(a.db);
    const AccuracyCostReport r =
        build_accuracy_cost_report(store, find_accuracy_cost_study(store, a.study));
    if (a.json)
      std::cout << accuracy_cost_json(r).dump(2) << "\n";
    else if (a.csv)
      print_accuracy_cost_csv(r);
    else
      print_accuracy_cost(r, a.db);
    return kExitOk;
  } catch (const InputError& e) {
    for (const auto& p : e.problems())
      std::fprintf(stderr, "error: %s: %s\n", p.path.c_str(), p.message.c_str());
    return kExitBadInput;
  } catch (const StoreError& e) {
    std::fprintf(stderr, "error: --db %s: %s\n", a.db.c_str(), e.what());
    return kExitError;
  }
}

}  // namespace

int check_store_file(const std::string& db) {
  if (!std::filesystem::is_regular_file(db)) {
    std::fprintf(stderr, "error: --db: %s: no such store\n", db.c_str());
    return kExitBadInput;
  }
  try {
    if (stored_schema_version(db) != 0) return kExitOk;
  } catch (const StoreError& e) {
    std::fprintf(stderr, "error: --db %s: %s\n", db.c_str(), e.what());
    return kExitError;  // a file SQLite cannot read
  }
  std::fprintf(stderr, "error: --db: %s: not a study store (no schema in it)\n", db.c_str());
  return kExitBadInput;
}

Runner add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report", "Reports over the trials of a store");
  cmd->require_subcommand(1);
  CLI::App* paper = cmd->add_subcommand(
      "paper", "The seed paper's statements (Ardianti et al. 2017) against the stored trials");
  paper->add_option("--db", args->db, "SQLite store (read; an older schema is migrated)")
      ->required();
  paper->add_option("--dp", args->dp, "Resolution of the statements (m; the seed's dp = 0.02)");
  paper->add_option("--fine-dp", args->fine_dp, "Finer resolution of the convergence checks (m)");
  paper->add_flag("--json", args->json, "The report as JSON");
  paper->add_flag("--cases", args->cases,
                  "Instead of the report, the seed-case trials found (CSV: ids, case, metrics)");
  CLI::App* ac = cmd->add_subcommand(
      "accuracy-cost",
      "What accuracy costs in time: error against wall time per knob of an accuracy-cost study");
  ac->add_option("--db", args->db, "SQLite store (read)")->required();
  ac->add_option("--study", args->study, "The study's name (the newest of that name)");
  CLI::Option* ac_json = ac->add_flag("--json", args->json, "The report as JSON");
  ac->add_flag("--csv", args->csv,
               "Instead of the table, each trial's cost and error per measure as CSV (the data "
               "scripts/plot_accuracy_cost draws the chart from)")
      ->excludes(ac_json);
  CLI::App* cm = cmd->add_subcommand(
      "cost-model", "The cost model's rates fitted to the stored runs and how far it was off");
  cm->add_option("--db", args->db, "SQLite store (read)")->required();
  CLI::App* yp = cmd->add_subcommand(
      "yeh-petroff",
      "Runs of the scene yeh_petroff against the measured bore force on a column and its velocity");
  yp->add_option("runs", args->runs, "Run directories (shelter run --out)")->required();
  yp->add_option("--data", args->data,
                 "Folder of yeh_petroff_force.csv and yeh_petroff_velocity.csv (default: the "
                 "clone's tests/data)");
  yp->add_flag("--json", args->json, "The comparison as JSON");
  return [args, cmd, paper, ac, cm, yp]() -> int {
    if (!*cmd) return -1;
    if (*cm) return report_cost_model(args->db);
    if (*yp) return report_yeh_petroff(args->runs, args->data, args->json);
    return *ac ? report_accuracy_cost(*args) : report(*args);
  };
}

}  // namespace shelter::cli
