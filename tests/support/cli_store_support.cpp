#include "support/cli_store_support.h"

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace shelter::test {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& prefix, const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / (prefix + "_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string file_text(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CliResult run_shelter(const std::string& args, const fs::path& dir) {
  const fs::path log = dir / "out.log";
  const std::string cmd = std::string(SHELTER_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, file_text(log)};
}

std::vector<std::vector<std::string>> query_rows(const fs::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  std::vector<std::vector<std::string>> rows;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(h);
    return rows;
  }
  sqlite3_busy_timeout(h, 5000);
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(h, sql.c_str(), -1, &st, nullptr) == SQLITE_OK)
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int c = 0; c < sqlite3_column_count(st); ++c) {
        const auto* t = sqlite3_column_text(st, c);
        row.push_back(t ? reinterpret_cast<const char*>(t) : "NULL");
      }
      rows.push_back(row);
    }
  sqlite3_finalize(st);
  sqlite3_close(h);
  return rows;
}

std::string query_scalar(const fs::path& db, const std::string& sql) {
  const auto rows = query_rows(db, sql);
  return rows.empty() || rows[0].empty() ? "" : rows[0][0];
}

nlohmann::json tiny_optimize_study(const std::string& name, nlohmann::json variables) {
  return {{"kind", "optimize"},
          {"name", name},
          {"base_scene", "paper_stream_fixed_quick"},
          {"overrides",
           {{"/domain/max/0", 1.25},
            {"/domain/max/1", 0.2},
            {"/fluid/columns/0/max/0", 0.5},
            {"/fluid/columns/0/max/1", 0.2},
            {"/shelter/position/0", 0.95},
            {"/shelter/position/1", 0.1},
            {"/time/end", 0.35},
            {"/resolution/dp", 0.03},
            {"/resolution/dp_body", 0.02}}},
          {"variables", std::move(variables)},
          {"objective", "fx_max"},
          {"max_evals", 6}};
}

nlohmann::json tiny_sweep_study(const std::string& name, nlohmann::json grid, double end) {
  return {{"kind", "sweep"},
          {"name", name},
          {"base_scene", "dambreak_martin_moyce"},
          {"overrides",
           {{"/resolution/dp", 0.005},
            {"/domain/max/1", 0.04},
            {"/fluid/columns/0/max/1", 0.04},
            {"/probes/0/at/1", 0.02},
            {"/probes/1/at/1", 0.02},
            {"/time/end", end}}},
          {"grid", std::move(grid)},
          {"record", {"front_x_max"}}};
}

}  // namespace shelter::test
