// The `shelter` program: parses the command line and hands over to one subcommand.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "commands.h"
#include "optimizer_versions.h"
#include "server_versions.h"

int main(int argc, char** argv) {
  using namespace shelter::cli;
  shelter::MpiJob mpi(argc, argv);  // ranks 1..N-1 of an MPI job run trials sent by rank 0
  if (mpi.is_rank_worker()) return mpi.rank_worker_main();
  CLI::App app{"Shelter: tsunami-shelter simulation, sweeps and design optimisation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("shelter ") + SHELTER_VERSION + " (" +
                                        shelter::optimizer_library_versions() + ", " +
                                        shelter::server_library_version() + ")");
  std::vector<Runner> runners = {add_run_command(app),
                                 add_presets_command(app),
                                 add_sweep_command(app, mpi),
                                 add_optimize_command(app, mpi),
                                 add_studies_command(app),
                                 add_report_command(app),
                                 add_serve_command(app),
                                 add_worker_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return mpi.finish(code == 0 ? 0 : kExitBadInput);
  }
  for (auto& r : runners) {
    const int code = r();
    if (code >= 0) return mpi.finish(code);
  }
  return mpi.finish(kExitError);
}
