#include "yeh_petroff_report.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "commands.h"
#include "reports/yeh_petroff.h"

namespace shelter::cli {

namespace {

using nlohmann::json;

/// The named columns of a run's series.csv.
std::map<std::string, std::vector<double>> read_series(const std::string& file,
                                                       const std::vector<std::string>& names) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot be read");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  }
  std::map<std::string, std::size_t> at;
  for (const auto& n : names) {
    std::size_t i = 0;
    while (i < header.size() && header[i] != n) ++i;
    if (i == header.size())
      throw std::runtime_error(file + ": no column '" + n +
                               "' (a run of the scene yeh_petroff has t, fx and upstream_u)");
    at[n] = i;
  }
  std::map<std::string, std::vector<double>> out;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<double> row;
    std::istringstream r(line);
    for (std::string cell; std::getline(r, cell, ',');) {
      char* end = nullptr;
      row.push_back(std::strtod(cell.c_str(), &end));
      if (end == cell.c_str())
        throw std::runtime_error(file + ":" + std::to_string(number) + ": '" + cell +
                                 "' is not a number");
    }
    if (row.size() != header.size())
      throw std::runtime_error(file + ":" + std::to_string(number) + ": " +
                               std::to_string(row.size()) + " values for " +
                               std::to_string(header.size()) + " columns");
    for (const auto& [n, i] : at) out[n].push_back(row[i]);
  }
  return out;
}

json read_json(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot be read");
  return json::parse(in);
}

}  // namespace

int report_yeh_petroff(const std::vector<std::string>& runs, const std::string& data_dir,
                       bool as_json) {
  YehPetroffMeasurement measured;
  try {
    measured = {read_timed_csv(data_dir + "/yeh_petroff_force.csv"),
                read_timed_csv(data_dir + "/yeh_petroff_velocity.csv")};
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: --data: %s\n", e.what());
    return kExitBadInput;
  }
  json rows = json::array();
  for (const auto& dir : runs) {
    try {
      const json summary = read_json(dir + "/summary.json");
      const json scene = read_json(dir + "/scene.json");
      const auto s = read_series(dir + "/series.csv", {"t", "fx", "upstream_u"});
      const YehPetroffComparison c =
          compare_with_yeh_petroff(s.at("t"), s.at("fx"), s.at("upstream_u"), measured);
      rows.push_back({{"run", dir},
                      {"scheme", scene["fluid"].value("scheme", std::string("wcsph"))},
                      {"dp", scene["resolution"]["dp"]},
                      {"status", summary["status"]},
                      {"wall_s", summary["wall_s"]},
                      {"peak_measured", c.peak_measured},
                      {"peak_raw", c.peak_raw},
                      {"peak_10ms", c.peak_10ms},
                      {"peak_20ms", c.peak_20ms},
                      {"plateau_measured", c.plateau_measured},
                      {"plateau", c.plateau},
                      {"rise_measured_s", c.rise_measured_s},
                      {"rise_s", c.rise_s},
                      {"offset_s", c.offset_s},
                      {"arrival_s", c.arrival_s},
                      {"velocity_rms", c.velocity_rms},
                      {"velocity_points", c.velocity_points}});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s: %s\n", dir.c_str(), e.what());
      return kExitBadInput;
    }
  }
  if (as_json) {
    std::cout << rows.dump(2) << "\n";
    return kExitOk;
  }
  std::printf("Yeh & Petroff column: measured impact peak %.1f N, plateau (0.5-0.7 s) %.2f N\n",
              rows.front()["peak_measured"].get<double>(),
              rows.front()["plateau_measured"].get<double>());
  std::printf("%-6s %-7s %8s %8s %8s %8s %9s %9s %8s %9s %8s\n", "scheme", "dp (m)", "raw", "10 ms",
              "20 ms", "10ms err", "plateau", "plat err", "offset", "u RMS", "wall");
  for (const auto& r : rows) {
    const double p10 = r["peak_10ms"], pm = r["peak_measured"], pl = r["plateau"],
                 plm = r["plateau_measured"];
    std::printf(
        "%-6s %-7.4g %7.1fN %7.1fN %7.1fN %+7.0f%% %8.2fN %+8.0f%% %+6.0fms %8.0f%% %7.0fs\n",
        r["scheme"].get<std::string>().c_str(), r["dp"].get<double>(), r["peak_raw"].get<double>(),
        p10, r["peak_20ms"].get<double>(), 100 * (p10 / pm - 1), pl, 100 * (pl / plm - 1),
        1000 * r["offset_s"].get<double>(), 100 * r["velocity_rms"].get<double>(),
        r["wall_s"].get<double>());
  }
  return kExitOk;
}

}  // namespace shelter::cli
