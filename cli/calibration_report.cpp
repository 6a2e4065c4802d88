#include "calibration_report.h"

#include <cstdio>
#include <optional>

#include "execution/guarded_run.h"

namespace shelter::cli {

void print_calibration(const TsunamiCalibration& c, bool reused) {
  std::printf("tsunami   target at the toe gauge: h2 %.4f m, u2 %.3f m/s (model scale)\n",
              c.h2_target, c.u2_target);
  if (reused)
    std::printf("tsunami   calibration %s from the store (%zu runs, none run now)\n",
                c.key.substr(0, 12).c_str(), c.runs.size());
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const CalibrationRun& r = c.runs[i];
    std::printf("calibrate %zu  column %.4f m, gate x %.4f m: ", i + 1, r.height_m, r.gate_x_m);
    if (r.status == "ok")
      std::printf("h2 %.4f m (%+.1f%%), u2 %.3f m/s (%+.1f%%), %.1f s%s\n", r.h2,
                  100 * (r.h2 / c.h2_target - 1), r.u2, 100 * (r.u2 / c.u2_target - 1), r.wall_s,
                  static_cast<int>(i) == c.best ? "  <- closest" : "");
    else
      std::printf("%s%s%s\n", r.status.c_str(), r.reason.empty() ? "" : ": ", r.reason.c_str());
  }
  std::printf("tsunami   %s: %s\n", c.reached ? "calibrated" : "not reached", c.note.c_str());
}

void print_base_calibrations(const std::vector<BaseCalibration>& done) {
  for (const auto& c : done) {
    if (!c.where.empty()) std::printf("variant   %s\n", c.where.c_str());
    print_calibration(c.calibration, c.reused);
  }
  std::fflush(stdout);
}

BoreRunner calibration_runner(int threads, const std::atomic<bool>* cancel) {
  return [threads, cancel](const Scene& s) {
    return run_guarded(s, threads, cancel, std::nullopt, std::nullopt).result;
  };
}

}  // namespace shelter::cli
