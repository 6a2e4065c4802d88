#pragma once
/// The preset scenes a study may name: `NAME.json` files of one directory, by name only
/// (a request can never make the server read a file it names by path).
#include <nlohmann/json.hpp>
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
  /// The preset's document; throws InputError when there is no such preset.
  nlohmann::json load(const std::string& name) const;
  /// A loader for resolve_study that reads presets only.
  SceneLoader loader() const;

 private:
  std::string dir_;
};

}  // namespace shelter
