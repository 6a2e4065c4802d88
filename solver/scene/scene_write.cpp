#include "scene/scene_fields.h"
#include "scene/scene_json.h"

namespace shelter {

nlohmann::json scene_to_json(const Scene& scene) {
  return write_section(scene_fields(), scene);
}

}  // namespace shelter
