#pragma once
/// A design tsunami's calibration as the CLI prints it: one line per run, then the column.
#include <atomic>
#include <vector>

#include "store/study_calibration.h"
#include "study/tsunami_calibration.h"

namespace shelter::cli {

/// Prints the calibration's target, each run's column and reading, and how it ended; `reused`
/// says it came from the store without running.
void print_calibration(const TsunamiCalibration& c, bool reused);

/// Prints each of a study's base calibrations, named by its variant when it has one.
void print_base_calibrations(const std::vector<BaseCalibration>& done);

/// Runs a calibration scene on `threads` threads (0 = all cores) until `cancel` is set.
BoreRunner calibration_runner(int threads, const std::atomic<bool>* cancel);

}  // namespace shelter::cli
