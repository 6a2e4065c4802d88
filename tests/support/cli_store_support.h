#pragma once
/// Helpers of the CLI tests on study stores: a scratch directory, the `shelter` binary run as
/// a user runs it, and read-only queries on the SQLite file it wrote.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace shelter::test {

/// Exit code and combined stdout + stderr of one `shelter` run.
struct CliResult {
  int code;            ///< exit code (-1 when killed)
  std::string output;  ///< stdout and stderr
};

/// A fresh directory under the system temp dir, unique to this process.
std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name);

/// The bytes of a file ("" when absent).
std::string file_text(const std::filesystem::path& f);

/// Runs `shelter ARGS` in `dir`, output captured to dir/out.log.
CliResult run_shelter(const std::string& args, const std::filesystem::path& dir);

/// Rows of one SQL query on the file, as text cells ("NULL" for NULL); none when it fails.
std::vector<std::vector<std::string>> query_rows(const std::filesystem::path& db,
                                                 const std::string& sql);

/// The first cell of a query ("" when there is none).
std::string query_scalar(const std::filesystem::path& db, const std::string& sql);

/// An optimisation of the streamline quick preset made tiny (714 particles, 0.35 s a run, dp
/// 30 mm): minimise fx_max over `variables` in at most 6 evaluations.
nlohmann::json tiny_optimize_study(const std::string& name, nlohmann::json variables);

/// The tiny dam break sweep of the CLI and server tests over `grid`: about 6000 particles,
/// 0.4 s of wall time per 10 ms simulated on one thread.
nlohmann::json tiny_sweep_study(const std::string& name, nlohmann::json grid, double end = 0.01);

}  // namespace shelter::test
