#pragma once
/// Finding scene files: a path, or the name of a preset in the scenes directory.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace shelter::cli {

/// The scenes directory: $SHELTER_SCENES_DIR, else the one of the source tree.
std::string scenes_dir();
/// `arg` itself when it is a file, else scenes_dir()/arg.json when that exists, else `arg`.
std::string resolve_scene_path(const std::string& arg);
/// Loader of the scenes a study file names: a file next to the study, a file, or a preset;
/// throws InputError when none can be read.
std::function<nlohmann::json(const std::string&)> study_scene_loader(const std::string& study_file);
/// Preset names (file names without .json), sorted.
std::vector<std::string> preset_names();

}  // namespace shelter::cli
