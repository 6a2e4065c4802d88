#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "run/simulation.h"
#include "scene/scene_json.h"

namespace shelter::test {

bool scene_refused_at(const nlohmann::json& doc, const std::string& path) {
  try {
    parse_scene(doc);
  } catch (const InputError& e) {
    for (const auto& p : e.problems())
      if (p.path == path) return true;
  }
  return false;
}

nlohmann::json scene_json(const std::string& name) {
  return read_json_file(std::string(SHELTER_SCENES_DIR) + "/" + name + ".json");
}

Scene load_scene(const std::string& name, const std::vector<std::string>& overrides) {
  nlohmann::json doc = scene_json(name);
  std::vector<Override> list;
  for (const auto& o : overrides) list.push_back(parse_override(o));
  apply_overrides(doc, list);
  return parse_scene(doc);
}

RunResult run_preset(const std::string& name, const std::vector<std::string>& overrides) {
  RunOptions opt;
  opt.threads = 2;
  const RunResult r = run_scene(load_scene(name, overrides), opt);
  EXPECT_EQ(r.status, RunStatus::Ok) << name << ": " << r.reason;
  return r;
}

std::pair<std::vector<std::string>, std::vector<std::vector<std::string>>> read_reference_csv(
    const std::string& file) {
  const std::string path = std::string(SHELTER_REFERENCE_DIR) + "/" + file;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("missing reference file " + path);
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (header.empty())
      header = cells;
    else
      rows.push_back(cells);
  }
  return {header, rows};
}

bool interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x,
                 double& y) {
  for (std::size_t i = 1; i < xs.size(); ++i)
    if (xs[i] >= x && xs[i - 1] <= x) {
      const double w = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
      y = ys[i - 1] + w * (ys[i] - ys[i - 1]);
      return true;
    }
  return false;
}

std::vector<double> series_column(const std::vector<std::string>& names,
                                  const std::vector<std::vector<double>>& rows,
                                  const std::string& name) {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) {
      std::vector<double> out;
      for (const auto& r : rows) out.push_back(r[c]);
      return out;
    }
  throw std::runtime_error("no series column " + name);
}

double mean_after(const std::vector<double>& t, const std::vector<double>& v, double t0) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) {
      sum += v[i];
      ++n;
    }
  return n ? sum / n : std::nan("");
}

}  // namespace shelter::test
