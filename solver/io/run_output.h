#pragma once
/// summary.json (schema 1) and series.csv of a run, written atomically.
#include <nlohmann/json.hpp>
#include <string>

#include "run/run_result.h"
#include "scene/scene.h"

namespace shelter {

/// Version of the summary.json layout.
constexpr int kSummarySchema = 1;

/// The summary document of a run.
nlohmann::json summary_json(const RunResult& result, const Scene& scene);

/// The series as CSV text: a header row, then one row per sample.
std::string series_csv(const RunResult& result);

/// Writes `text` to `file` through a temporary file and a rename, so that a reader sees the
/// old file or the whole new one, never a part.
void write_file_atomic(const std::string& file, const std::string& text);

/// Writes DIR/summary.json, DIR/series.csv and DIR/scene.json (the resolved scene).
void write_run_outputs(const std::string& dir, const RunResult& result, const Scene& scene);

}  // namespace shelter
