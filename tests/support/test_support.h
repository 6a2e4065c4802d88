#pragma once
/// Helpers shared by the tests: loading scenes with overrides, reading reference CSV files.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "run/run_result.h"
#include "scene/scene.h"

namespace shelter::test {

/// The JSON document of studies/scenes/NAME.json.
nlohmann::json scene_json(const std::string& name);

/// True when parsing `doc` is refused with a problem at JSON pointer `path`.
bool scene_refused_at(const nlohmann::json& doc, const std::string& path);

/// Loads studies/scenes/NAME.json, applies "pointer=value" overrides, parses it.
Scene load_scene(const std::string& name, const std::vector<std::string>& overrides = {});

/// Runs a preset (with overrides) on 2 threads, expecting it to end ok (a failed expectation
/// names the reason otherwise).
RunResult run_preset(const std::string& name, const std::vector<std::string>& overrides = {});

/// Rows of a reference CSV in tests/data (comment lines start with '#'; first
/// non-comment line is the header). Returns header and rows as strings.
std::pair<std::vector<std::string>, std::vector<std::vector<std::string>>> read_reference_csv(
    const std::string& file);

/// Linear interpolation of y(x) at x (x ascending); false when outside the range.
bool interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x, double& y);

/// One named column of a run's series.
std::vector<double> series_column(const std::vector<std::string>& names,
                                  const std::vector<std::vector<double>>& rows,
                                  const std::string& name);

/// Mean of the samples of v whose time t is at least t0.
double mean_after(const std::vector<double>& t, const std::vector<double>& v, double t0);

}  // namespace shelter::test
