#pragma once
/// Design-tsunami calibrations kept in the study store, so that the same target on the same
/// scene is calibrated once (study/tsunami_calibration.h): one row per key, its runs and the
/// column they found as JSON.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "store/study_store.h"
#include "study/tsunami_calibration.h"

namespace shelter {

/// The stored calibration with this key; empty when there is none.
std::optional<TsunamiCalibration> stored_calibration(StudyStore& store, const std::string& key);

/// Stores a calibration under its key (replacing one stored before), at unix time `now`.
void store_calibration(StudyStore& store, const TsunamiCalibration& c, double now);

/// The calibration of `scene_doc`: the stored one of its key, else made now with `run` and
/// stored; `reused` (when given) says which.
TsunamiCalibration calibration_for(StudyStore& store, const nlohmann::json& scene_doc,
                                   const BoreRunner& run, bool* reused = nullptr,
                                   const CalibrationTerms& terms = {});

/// True when `scene_doc` asks for a design tsunami whose column is not given yet.
bool needs_calibration(const nlohmann::json& scene_doc);

/// `scene_doc` with its calibrated column; throws InputError at /tsunami, with the closest
/// run's figures and why it stopped, when the calibration did not reach its tolerance.
nlohmann::json reached_scene(const nlohmann::json& scene_doc, const TsunamiCalibration& c);

}  // namespace shelter
