#include <fstream>

#include "scene/scene_check.h"
#include "scene/scene_fields.h"
#include "scene/scene_json.h"

namespace shelter {

using nlohmann::json;

Scene parse_scene(const json& doc, const SceneLimits& limits) {
  std::vector<InputProblem> problems;
  JsonReader r(problems);
  Scene s;
  if (!read_section(r, scene_fields(), doc, "", s)) throw InputError(problems);
  check_scene(r, s, limits);
  if (!problems.empty()) throw InputError(problems);
  s.hash = sha256_hex(scene_to_json(s).dump());
  return s;
}

json read_json_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError({{"", "cannot open file '" + file + "'"}});
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError({{"", "'" + file + "' is not valid JSON: " + e.what()}});
  }
}

}  // namespace shelter
