#include "scene_files.h"

#include <cstdlib>
#include <filesystem>

#include "scene/scene_json.h"
#include "study/scene_presets.h"

namespace shelter::cli {

namespace fs = std::filesystem;

std::string scenes_dir() {
  if (const char* env = std::getenv("SHELTER_SCENES_DIR"); env && *env) return env;
  return SHELTER_DEFAULT_SCENES_DIR;
}

std::string resolve_scene_path(const std::string& arg) {
  if (fs::is_regular_file(arg)) return arg;
  return ScenePresets(scenes_dir()).file(arg).value_or(arg);
}

std::function<nlohmann::json(const std::string&)> study_scene_loader(
    const std::string& study_file) {
  const auto dir = fs::path(study_file).parent_path();
  return [dir](const std::string& name) {
    const auto local = dir / name;
    if (fs::is_regular_file(local)) return read_json_file(local.string());
    return read_json_file(resolve_scene_path(name));
  };
}

std::vector<std::string> preset_names() {
  return ScenePresets(scenes_dir()).names();
}

}  // namespace shelter::cli
