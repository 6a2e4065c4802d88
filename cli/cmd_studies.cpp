// `shelter studies list|show ID|export ID --format csv|json [--series]|retry ID --db FILE`
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "optimize_report.h"
#include "store/study_export.h"
#include "store/study_store.h"
#include "study_table.h"

namespace shelter::cli {

namespace {

struct StudiesArgs {
  std::string db;
  std::int64_t id = 0;
  std::string format = "csv";
  bool series = false;
  bool table = false;
};

std::string date_text(double unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  return buf;
}

int list(StudyStore& store) {
  std::printf("%-4s %-24s %-8s %-11s %6s %8s %8s %6s %6s  %s\n", "id", "name", "kind", "status",
              "trials", "complete", "unstable", "failed", "queued", "created");
  for (const auto& s : store.studies()) {
    const TrialCounts c = store.counts(s.id);
    std::printf("%-4lld %-24s %-8s %-11s %6d %8d %8d %6d %6d  %s\n", static_cast<long long>(s.id),
                s.name.c_str(), s.kind.c_str(), s.status ? state_name(*s.status) : "-", c.total,
                c.complete, c.unstable, c.failed, c.queued + c.running + c.cancelled,
                date_text(s.created_at).c_str());
  }
  return kExitOk;
}

int show(StudyStore& store, const StudyRecord& s, bool table) {
  const TrialCounts c = store.counts(s.id);
  std::printf("study     %lld %s (%s), created %s\n", static_cast<long long>(s.id), s.name.c_str(),
              s.kind.c_str(), date_text(s.created_at).c_str());
  std::printf(
      "trials    %d: %d complete (%d cache hits), %d unstable, %d failed, %d pruned, %d queued, "
      "%d running, %d cancelled\n",
      c.total, c.complete, c.cache_hits, c.unstable, c.failed, c.pruned, c.queued, c.running,
      c.cancelled);
  if (s.status)
    std::printf("status    %s%s%s\n", state_name(*s.status), s.status_text.empty() ? "" : ": ",
                s.status_text.c_str());
  if (s.kind == "optimize") print_stored_answer(s.result);
  const auto trials = store.trials(s.id, false);
  const auto metrics = export_metric_names(s, trials);
  if (table) {
    std::printf("\n%s", trial_table(s, trials, metrics).c_str());
    return kExitOk;
  }
  for (const auto& t : trials) {
    std::printf("%-4d %-10s", t.number, state_name(t.status));
    if (t.phase != "grid")
      std::printf(" %-6s objective=%.6g%s", t.phase.c_str(), t.objective,
                  t.feasible ? "" : " infeasible");
    for (const auto& p : s.parameters)
      std::printf(" %s=%s", p.c_str(), t.params.contains(p) ? t.params[p].dump().c_str() : "");
    for (const auto& m : metrics)
      if (const auto it = t.metrics.find(m); it != t.metrics.end())
        std::printf(" %s=%.6g", m.c_str(), it->second);
    if (!t.reason.empty()) std::printf(" (%s)", t.reason.c_str());
    std::printf("\n");
  }
  return kExitOk;
}

/// Marks a failed study queued again: the next `shelter serve` start runs it.
int retry(StudyStore& store, const StudyRecord& s, const std::string& db) {
  if (s.status != StudyState::Failed) {
    std::fprintf(stderr, "error: ID: study %lld is %s; only a failed study can be retried\n",
                 static_cast<long long>(s.id), s.status ? state_name(*s.status) : "not failed");
    return kExitBadInput;
  }
  store.set_study_status(s.id, StudyState::Queued, "retry requested after: " + s.status_text);
  std::printf(
      "study %lld %s: queued for a retry; `shelter serve --db %s` runs it at its next start\n",
      static_cast<long long>(s.id), s.name.c_str(), db.c_str());
  return kExitOk;
}

int exporting(StudyStore& store, const StudyRecord& s, const StudiesArgs& a) {
  const auto trials = store.trials(s.id, a.series);
  if (a.format == "json")
    std::cout << export_json(s, trials).dump(2) << "\n";
  else
    std::cout << (a.series ? export_series_csv(trials) : export_csv(s, trials));
  return kExitOk;
}

int studies(const StudiesArgs& a, const CLI::App* list_cmd, const CLI::App* show_cmd,
            const CLI::App* retry_cmd) {
  if (!std::filesystem::is_regular_file(a.db)) {
    std::fprintf(stderr, "error: --db: %s: no such store\n", a.db.c_str());
    return kExitBadInput;
  }
  try {
    StudyStore store(a.db);
    if (*list_cmd) return list(store);
    const auto s = store.study(a.id);
    if (!s) {
      std::fprintf(stderr, "error: ID: no study %lld in %s\n", static_cast<long long>(a.id),
                   a.db.c_str());
      return kExitBadInput;
    }
    if (*retry_cmd) return retry(store, *s, a.db);
    return *show_cmd ? show(store, *s, a.table) : exporting(store, *s, a);
  } catch (const StoreError& e) {
    std::fprintf(stderr, "error: --db %s: %s\n", a.db.c_str(), e.what());
    return kExitError;
  }
}

}  // namespace

Runner add_studies_command(CLI::App& app) {
  auto args = std::make_shared<StudiesArgs>();
  CLI::App* cmd = app.add_subcommand("studies", "List, show and export the studies of a store");
  cmd->require_subcommand(1);
  CLI::App* list_cmd = cmd->add_subcommand("list", "Studies with their trial counts");
  CLI::App* show_cmd = cmd->add_subcommand("show", "One study and its trials");
  CLI::App* export_cmd = cmd->add_subcommand("export", "One study's trials as CSV or JSON");
  CLI::App* retry_cmd =
      cmd->add_subcommand("retry", "Queue a failed study again (the next serve start runs it)");
  for (CLI::App* sub : {list_cmd, show_cmd, export_cmd, retry_cmd})
    sub->add_option("--db", args->db, "SQLite store")->required();
  for (CLI::App* sub : {show_cmd, export_cmd, retry_cmd})
    sub->add_option("id", args->id, "Study id")->required();
  export_cmd->add_option("--format", args->format, "csv or json")
      ->check(CLI::IsMember({"csv", "json"}));
  show_cmd->add_flag("--table", args->table,
                     "The trials as an aligned table (parameters by short name, the study's "
                     "recorded metrics)");
  export_cmd->add_flag("--series", args->series, "Export the series (CSV: long form) too");
  return [args, cmd, list_cmd, show_cmd, retry_cmd]() -> int {
    return *cmd ? studies(*args, list_cmd, show_cmd, retry_cmd) : -1;
  };
}

}  // namespace shelter::cli
