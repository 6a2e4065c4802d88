#pragma once
/// A design tsunami's calibration as the CLI prints it: one line per run, then the column.
#include "study/tsunami_calibration.h"

namespace shelter::cli {

/// Prints the calibration's target, each run's column and reading, and how it ended; `reused`
/// says it came from the store without running.
void print_calibration(const TsunamiCalibration& c, bool reused);

}  // namespace shelter::cli
