#include "store/calibration_store.h"

#include <chrono>
#include <cstdio>

#include "scene/scene_error.h"

namespace shelter {

std::optional<TsunamiCalibration> stored_calibration(StudyStore& store, const std::string& key) {
  SqliteStmt q(store.db(), "SELECT result_json FROM tsunami_calibrations WHERE key = ?");
  q.bind(1, key);
  if (!q.step()) return std::nullopt;
  try {
    return calibration_from_json(nlohmann::json::parse(q.text(0)));
  } catch (const nlohmann::json::exception& e) {
    throw StoreError("the stored tsunami calibration " + key + " does not read: " + e.what());
  }
}

void store_calibration(StudyStore& store, const TsunamiCalibration& c, double now) {
  SqliteStmt q(store.db(),
               "INSERT INTO tsunami_calibrations (key, result_json, created_at) VALUES (?, ?, ?) "
               "ON CONFLICT (key) DO UPDATE SET result_json = excluded.result_json, "
               "created_at = excluded.created_at");
  q.bind(1, c.key).bind(2, calibration_to_json(c).dump()).bind(3, now);
  q.run();
}

TsunamiCalibration calibration_for(StudyStore& store, const nlohmann::json& scene_doc,
                                   const BoreRunner& run, bool* reused,
                                   const CalibrationTerms& terms) {
  const std::string key = calibration_key(scene_doc, terms);
  if (auto stored = stored_calibration(store, key)) {
    if (reused) *reused = true;
    return *stored;
  }
  if (reused) *reused = false;
  const TsunamiCalibration c = calibrate_tsunami(scene_doc, run, terms);
  const double now =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  store_calibration(store, c, now);
  return c;
}

bool needs_calibration(const nlohmann::json& scene_doc) {
  return scene_doc.is_object() && scene_doc.contains("tsunami") &&
         scene_doc["tsunami"].is_object() && !scene_doc["tsunami"].contains("column");
}

nlohmann::json reached_scene(const nlohmann::json& scene_doc, const TsunamiCalibration& c) {
  if (c.reached) return calibrated_scene(scene_doc, c);
  std::string closest = "no calibration run ended ok";
  if (c.best >= 0) {
    const CalibrationRun& r = c.closest();
    char text[200];
    std::snprintf(text, sizeof text,
                  "the closest of %zu runs read h2 %.4f m (%+.1f%%), u2 %.3f m/s (%+.1f%%)",
                  c.runs.size(), r.h2, 100 * (r.h2 / c.h2_target - 1), r.u2,
                  100 * (r.u2 / c.u2_target - 1));
    closest = text;
  }
  throw InputError(std::vector<InputProblem>{
      {"/tsunami", "the calibration did not reach the target within " +
                       std::to_string(static_cast<int>(100 * c.tolerance + 0.5)) + "%: " + closest +
                       "; " + c.note}});
}

}  // namespace shelter
