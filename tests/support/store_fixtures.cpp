#include "support/store_fixtures.h"

#include <unistd.h>

#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shelter::test {

namespace fs = std::filesystem;

fs::path fresh_db(const std::string& name) {
  const fs::path f =
      fs::temp_directory_path() / ("shelter_" + name + "_" + std::to_string(getpid()) + ".db");
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(f.string() + s);
  return f;
}

ResolvedStudy synthetic_study(int points, const std::string& spec_hash) {
  ResolvedStudy s;
  s.spec.name = "store";
  s.spec.source = {{"name", "store"}, {"spec", spec_hash}};
  nlohmann::json values = nlohmann::json::array();
  for (int i = 0; i < points; ++i) values.push_back(0.01 * (i + 1));
  s.spec.grid = {{"/fluid/artificial_viscosity", values}};
  s.spec_hash = spec_hash;
  for (int i = 0; i < points; ++i) {
    const auto scene = load_scene(
        "hydrostatic", {"/fluid/artificial_viscosity=" + std::to_string(0.01 * (i + 1))});
    s.points.push_back({i,
                        {{"/fluid/artificial_viscosity", 0.01 * (i + 1)}},
                        scene_to_json(scene),
                        scene.hash,
                        scene.resolution.dp,
                        scene});
  }
  return s;
}

}  // namespace shelter::test
