#pragma once
/// A study's design tsunami, calibrated once for its base scene before any trial is made. The
/// bore is the channel's, as a flume's is calibrated once before the models go in: every
/// design and grid point of the study runs the base's calibrated column, and each trial reports
/// its own h2_error and u2_error. So a study may not vary the tsunami, the scale or the first
/// column: each tsunami is a sweep's variant or an optimisation's scenario, calibrated once.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "store/calibration_store.h"
#include "study/optimize_spec.h"
#include "study/study_resolution.h"
#include "study/study_spec.h"

namespace shelter {

/// A calibration made or reused for one of a study's base scenes.
struct BaseCalibration {
  std::string where;               ///< the case: "" for the study's base, else the variant's name
  TsunamiCalibration calibration;  ///< as stored
  bool reused = false;             ///< read from the store without running
};

/// Opens the store when a calibration first needs it (a study without a design tsunami opens
/// none, and so creates no file).
using StoreOpener = std::function<StudyStore&()>;

/// A scene pointer a study varies, with where the study file names it (e.g. "/grid/~1x").
using VariedPointer = std::pair<std::string, std::string>;

/// Calibrates, through `store`, the design tsunami of `base_scene` with `overrides` when it
/// asks for one whose column is not given; returns the column ({height_m, gate_x_m}), or null
/// when the base needs none. Throws InputError at the varied pointer's path for a pointer under
/// /tsunami, /scale or /fluid/columns, and at `path` for a target not reached.
nlohmann::json calibrate_study_base(const nlohmann::json& base_scene,
                                    const std::vector<Override>& overrides,
                                    const std::vector<VariedPointer>& varied,
                                    const SceneLoader& load, const StoreOpener& store,
                                    const BoreRunner& run, const std::string& path,
                                    BaseCalibration& done);

/// Calibrates the design tsunami of a study document's base scenes (a sweep's, each of its
/// variants', an optimisation's or each of its scenarios') and writes each column into the
/// document's overrides (the study's, the variant's or the scenario's), so that
/// the stored study, its hash and every resume carry it; returns the calibrations done. A
/// document of another kind, or whose bases ask for none, is left as it is.
std::vector<BaseCalibration> calibrate_study_document(nlohmann::json& doc, const SceneLoader& load,
                                                      const StoreOpener& store,
                                                      const BoreRunner& run);

}  // namespace shelter
