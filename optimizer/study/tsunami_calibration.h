#pragma once
/// A design tsunami's column, corrected from runs of the scene itself until the `toe`
/// gauge reads the target depth and speed within a tolerance. Ritter's dam-break solution
/// (scene/design_tsunami.h; Ritter 1892, Z. Ver. Dtsch. Ing. 36, 947-954) is the model each
/// run corrects: a run at column (h0, gate) reads h2, u2 over the toe window centred t_w after
/// release, where Ritter predicts (h_R, u_R) = ritter_flow(h0, gate, x_toe, t_w); the next
/// column is Ritter's for the target divided by the run's ratios, h2* / (h2 / h_R) and
/// u2* / (u2 / u_R), at the same t_w: a fixed-point iteration whose Jacobian is Ritter's
/// (the height sets the depth, the gate's distance from the gauge the Froude number). A
/// column is made of whole particle layers, so each column is snapped to the scene's lattice
/// (height n dp, gate m dp from the domain's upstream end): of the four lattice columns
/// around Ritter's the one the corrected model puts closest to the target, not yet run.
/// It stops when a run reads both within the tolerance, when the next column has already run,
/// or after max_runs, and answers the closest run; the channel's bounds (the domain's top,
/// two particle columns, the hull's upstream end) say when a target cannot be made.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run/run_result.h"
#include "scene/scene.h"

namespace shelter {

/// How a calibration searches.
struct CalibrationTerms {
  double tolerance = 0.05;  ///< |h2 / h2* - 1| and |u2 / u2* - 1| at most this
  int max_runs = 8;         ///< runs at most
};

/// One calibration run: the column it ran and what the toe gauge read.
struct CalibrationRun {
  double height_m = 0;  ///< the column's height (m, model scale)
  double gate_x_m = 0;  ///< its downstream face (m)
  std::string status;   ///< the run's status ("ok", "unstable", ...)
  std::string reason;   ///< why, when not ok
  double h2 = 0;        ///< depth the toe gauge read (m)
  double u2 = 0;        ///< speed it read (m/s)
  double window_s = 0;  ///< the toe window's centre, seconds after release
  double wall_s = 0;    ///< the run's wall time (s)
  /// The larger of |h2 / h2* - 1| and |u2 / u2* - 1| (infinite for a failed run).
  double worst_error(double h2_target, double u2_target) const;
};

/// A calibration as stored: the target, the runs, and the closest.
struct TsunamiCalibration {
  std::string key;                   ///< calibration_key of the scene it calibrates
  double h2_target = 0;              ///< model-scale depth at the toe (m)
  double u2_target = 0;              ///< model-scale speed at the toe (m/s)
  double tolerance = 0.05;           ///< the terms' tolerance
  std::vector<CalibrationRun> runs;  ///< in the order run
  int best = -1;                     ///< index of the closest run; -1 when none ran ok
  bool reached = false;              ///< the closest is within the tolerance
  std::string note;                  ///< why it stopped, in words
  /// The closest run; throws std::logic_error when none ran ok.
  const CalibrationRun& closest() const;
};

/// Runs one calibration scene to its end (the caller picks threads and limits).
using BoreRunner = std::function<RunResult(const Scene&)>;

/// The key a calibration is stored by: the hash of the scene as its first guess resolves it
/// (every field but /tsunami/column), with the calibration's version and tolerance.
std::string calibration_key(const nlohmann::json& scene_doc, const CalibrationTerms& terms = {});

/// Calibrates the column of `scene_doc`, a scene with a /tsunami; throws InputError at
/// /tsunami when it has none or when the scene does not parse.
TsunamiCalibration calibrate_tsunami(const nlohmann::json& scene_doc, const BoreRunner& run,
                                     const CalibrationTerms& terms = {});

/// `scene_doc` with /tsunami/column set to the calibration's closest run.
nlohmann::json calibrated_scene(const nlohmann::json& scene_doc, const TsunamiCalibration& c);

/// The calibration as JSON, and back (throws nlohmann::json::exception on a malformed one).
nlohmann::json calibration_to_json(const TsunamiCalibration& c);
/// Reads what calibration_to_json wrote.
TsunamiCalibration calibration_from_json(const nlohmann::json& j);

}  // namespace shelter
