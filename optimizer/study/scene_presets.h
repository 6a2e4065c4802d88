#pragma once
/// The preset scenes: `NAME.json` files of one directory, found by name only (a request can
/// never make the server read a file it names by path). The one list of presets for the CLI
/// (`shelter presets`, a scene or base scene given by name) and the server (/api/presets).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study/study_resolution.h"

namespace shelter {

/// Preset scenes of one directory.
class ScenePresets {
 public:
  /// Presets in `dir` (may be empty or absent: then there are none).
  explicit ScenePresets(std::string dir);
  /// Preset names (file names without .json), sorted.
  std::vector<std::string> names() const;
  /// The file of the preset `name`; empty when there is no such preset.
  std::optional<std::string> file(const std::string& name) const;
  /// The preset's document; throws InputError when there is no such preset.
  nlohmann::json load(const std::string& name) const;
  /// A loader for resolve_study that reads presets only.
  SceneLoader loader() const;

 private:
  std::string dir_;
};

}  // namespace shelter
