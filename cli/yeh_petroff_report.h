#pragma once
/// `shelter report yeh-petroff RUN_DIR...`: runs of the Yeh & Petroff column (the scene
/// yeh_petroff) against the measured force and velocity (reports/yeh_petroff.h).
#include <string>
#include <vector>

namespace shelter::cli {

/// Prints one row per run directory (its summary.json, scene.json and series.csv) as a table,
/// or as JSON; the measurement is read from `data_dir`. Returns the exit code.
int report_yeh_petroff(const std::vector<std::string>& runs, const std::string& data_dir,
                       bool json);

}  // namespace shelter::cli
