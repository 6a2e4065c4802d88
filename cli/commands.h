#pragma once
/// Subcommands of the `shelter` program; each registers its options and returns a runner.
#include <CLI/CLI.hpp>
#include <functional>

#include "execution/mpi_job.h"

namespace shelter::cli {

/// Exit codes shared by every subcommand.
enum ExitCode {
  kExitOk = 0,
  kExitError = 1,
  kExitBadInput = 2,
  kExitUnstable = 3,
  kExitTimeout = 4,
  kExitCancelled = 130
};

/// A subcommand's body, run after parsing.
using Runner = std::function<int()>;

/// kExitOk when `db` is an existing study store; else prints why (naming --db) and returns
/// kExitBadInput (absent, or no store in it) or kExitError (SQLite cannot read it). What every
/// report that reads a store checks first.
int check_store_file(const std::string& db);

/// `shelter run SCENE --out DIR ...`
Runner add_run_command(CLI::App& app);
/// `shelter presets`
Runner add_presets_command(CLI::App& app);
/// `shelter sweep STUDY.json --db FILE [--jobs N] [--threads-per-job M]` or `--dry-run`; under
/// mpirun its trials run on the MPI job's other ranks.
Runner add_sweep_command(CLI::App& app, MpiJob& mpi);
/// `shelter optimize STUDY.json --db FILE [--threads N]`
Runner add_optimize_command(CLI::App& app, MpiJob& mpi);
/// `shelter studies list|show ID|export ID --db FILE`
Runner add_studies_command(CLI::App& app);
/// `shelter report paper --db FILE [--dp M] [--fine-dp M] [--json | --cases]`
Runner add_report_command(CLI::App& app);
/// `shelter serve --db FILE [--host H] [--port P] [--workers N] [--token-file F] ...`
Runner add_serve_command(CLI::App& app);
/// `shelter worker --server URL --token-file F [--threads N] [--idle-exit S]`
Runner add_worker_command(CLI::App& app);

}  // namespace shelter::cli
