#include "study/scene_presets.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "scene/scene_json.h"

namespace shelter {

namespace fs = std::filesystem;

namespace {

bool plain_name(const std::string& name) {
  return !name.empty() && name.size() <= 128 && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  }) && name.find("..") == std::string::npos;
}

}  // namespace

ScenePresets::ScenePresets(std::string dir) : dir_(std::move(dir)) {}

std::vector<std::string> ScenePresets::names() const {
  std::vector<std::string> out;
  std::error_code ec;
  if (dir_.empty() || !fs::is_directory(dir_, ec)) return out;
  for (const auto& entry : fs::directory_iterator(dir_, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      out.push_back(entry.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<std::string> ScenePresets::file(const std::string& name) const {
  const auto known = names();
  if (!plain_name(name) || std::find(known.begin(), known.end(), name) == known.end())
    return std::nullopt;
  return (fs::path(dir_) / (name + ".json")).string();
}

nlohmann::json ScenePresets::load(const std::string& name) const {
  const auto path = file(name);
  if (!path)
    throw InputError(std::vector<InputProblem>{
        {"", "\"" + name +
                 "\" is not a preset of this server (see /api/presets); give a "
                 "preset name or an inline scene"}});
  return read_json_file(*path);
}

SceneLoader ScenePresets::loader() const {
  return [this](const std::string& name) { return load(name); };
}

}  // namespace shelter
