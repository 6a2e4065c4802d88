#pragma once
/// Study files: the spec of a sweep, read strictly with problems by JSON path.
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "scene/scene_json.h"
#include "study/grid_axis.h"

namespace shelter {

/// Most grid points a sweep may have; a larger grid is refused before anything runs.
constexpr std::size_t kMaxGridPoints = 10000;

/// One named case of a sweep: its own base scene (or the study's) and overrides, run at every
/// grid point. A study of variants compares set-ups that a grid cannot span, such as a dam
/// break and a shelter at several resolutions (studies/accuracy_cost.study.json).
struct StudyVariant {
  std::string name;                 ///< unique within the study; stored as the trial's "variant"
  nlohmann::json base_scene;        ///< null: the study's base scene
  std::vector<Override> overrides;  ///< applied after the study's overrides
  nlohmann::json labels;            ///< {key: string or number}, stored in the trial's params
};

/// A sweep as written in a study file.
struct StudySpec {
  std::string kind = "sweep";          ///< "sweep" (optimisation studies: optimize_spec.h)
  std::string name;                    ///< short identifier
  std::string description;             ///< free text
  nlohmann::json base_scene;           ///< a preset name or file (string), or an inline scene
  std::vector<Override> overrides;     ///< applied to the base scene before the grid
  std::vector<GridAxis> grid;          ///< the variables, in key order (JSON objects are sorted)
  std::vector<StudyVariant> variants;  ///< empty: one implicit case, the base scene itself
  std::vector<std::string> record;     ///< metrics shown per trial and exported (empty = all)
  nlohmann::json source;               ///< the document as read
};

/// Reads the optional `overrides` object of a study document (problems under /overrides).
void read_study_overrides(const nlohmann::json& doc, std::vector<InputProblem>& problems,
                          std::vector<Override>& overrides);

/// Throws InputError unless `doc` is an object; a key not in `allowed` is a problem.
void require_study_object(const nlohmann::json& doc, std::vector<InputProblem>& problems,
                          const std::set<std::string>& allowed);

/// Reads the `name` (required, not empty) and `description` every study kind has.
void read_study_name(const nlohmann::json& doc, std::vector<InputProblem>& problems,
                     std::string& name, std::string& description);

/// Reads `base_scene` (a preset name, a file or an inline scene) into `base`; its absence is a
/// problem saying `when_absent`, or none when that is empty.
void read_base_scene(const nlohmann::json& doc, std::vector<InputProblem>& problems,
                     nlohmann::json& base, const std::string& when_absent);

/// Reads a study document; throws InputError listing every problem with its JSON path.
StudySpec parse_study_spec(const nlohmann::json& doc);

}  // namespace shelter
