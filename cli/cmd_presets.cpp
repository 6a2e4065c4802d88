// `shelter presets`: the scenes in studies/scenes with their size.
#include <cstdio>

#include "commands.h"
#include "scene/scene_json.h"
#include "scene_files.h"
#include "study/scene_resolution.h"

namespace shelter::cli {

Runner add_presets_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("presets", "List the scenes in the scenes directory");
  return [cmd]() -> int {
    if (!*cmd) return -1;
    for (const auto& name : preset_names()) {
      try {
        const Scene s =
            resolve_scene(read_json_file(resolve_scene_path(name)), nlohmann::json::object(),
                          Fidelity{}, SceneLimits{})
                .scene;
        std::printf("%-32s %9.0f particles  %6.3g s  %s\n", name.c_str(), estimate_particles(s),
                    s.time.end, s.description.c_str());
      } catch (const InputError& e) {
        std::printf("%-32s invalid: %s\n", name.c_str(), e.what());
      }
    }
    return kExitOk;
  };
}

}  // namespace shelter::cli
