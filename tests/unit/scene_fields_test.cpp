// The scene's field tables: what the writer writes, the reader allows and reads back to the
// same resolved scene, for every section with every optional field set; and the limits that
// refuse no scene for its size.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scene/scene_json.h"

namespace shelter {
namespace {

using nlohmann::json;

/// A moored shelter with explicit lines, probes of every kind, an obstacle, a thrown column and
/// every optional number set.
json every_field_set() {
  return json::parse(R"({
    "name": "all", "description": "every field",
    "domain": { "min": [0, 0, 0], "max": [2, 0.6, 0.3], "walls": ["x-", "y-", "y+", "z-"],
                "outflow": ["x+"], "periodic": [], "wall_slip": "no_slip" },
    "fluid": { "density": 998, "viscosity": 1e-6, "scheme": "wcsph", "shifting": true,
               "artificial_viscosity": 0.03, "density_diffusion": 0.2, "sound_speed": 25,
               "still_water_depth": 0.01, "gravity": 9.8,
               "columns": [ { "min": [0, 0, 0], "max": [0.5, 0.6, 0.2], "velocity": [0.5, 0, 0] } ] },
    "resolution": { "dp": 0.04, "dp_body": 0.02, "h_over_dp": 1.4, "cfl": 0.25,
                    "precision": "double", "fixed_dt": 1e-4, "hull_boundary": "first_order" },
    "obstacles": [ { "min": [0.6, 0, 0], "max": [0.7, 0.1, 0.05] } ],
    "probes": [ { "name": "p", "kind": "pressure", "at": [0.1, 0.3, 0.05] },
                { "name": "e", "kind": "elevation", "at": [0.2, 0.3] },
                { "name": "v", "kind": "velocity", "at": [0.3, 0.3, 0.02] },
                { "name": "toe", "kind": "bore", "at": [0.4, 0.3] } ],
    "time": { "end": 0.2, "output_every": 0.005, "max_wall_s": 100 },
    "output": { "vtk_every": 0.05 },
    "shelter": { "hull": { "length": 0.5, "breadth": 0.14, "height": 0.05,
                           "bow": { "length": 0.25, "exponent": 2 },
                           "stern": { "length": 0.2, "exponent": 1 }, "plan_rounding": 0 },
                 "position": [1.2, 0.3], "elevation": 0.001, "heading_deg": 5, "mass": 1.5,
                 "support": "moored", "friction": 0.4,
                 "ground_contact": { "modulus": 4e6, "thickness": 0.004, "damping_ratio": 0.2 },
                 "toe_distance": 0.5, "applied_force": [0, 0.1, 0] },
    "mooring": { "layout": "explicit",
                 "lines": [ { "fairlead": [0.2, 0.05, 0.01], "anchor": [1.6, 0.45, 0.003] },
                            { "fairlead": [-0.2, -0.05, 0.01], "anchor": [0.8, 0.15, 0.003] } ],
                 "line_length": 0.3, "stiffness": 200, "diameter": 0.004,
                 "material": { "young_modulus": 4e6, "poisson_ratio": 0.4, "density": 1100 },
                 "elements_per_line": 12, "damping_ratio": 0.1, "breaking_strain": 0.5,
                 "slack": 0.1, "friction": 0.3, "drag_coefficient": 1.1 }
  })");
}

TEST(SceneFields, EveryFieldWrittenIsAllowedAndReadsBackToTheSameScene) {
  const json doc = every_field_set();
  const Scene s = parse_scene(doc);
  const json written = scene_to_json(s);
  // Everything the file set is written with the value it gave (the reader kept all of it).
  for (const auto& [section, fields] : doc.items()) {
    ASSERT_TRUE(written.contains(section)) << section;
    if (!fields.is_object()) continue;
    for (const auto& [key, value] : fields.items())
      EXPECT_EQ(written[section][key], value) << section << "/" << key;
  }
  const Scene back = parse_scene(written);  // throws on any key the reader does not allow
  EXPECT_EQ(scene_to_json(back), written);
  EXPECT_EQ(back.hash, s.hash);
}

TEST(SceneFields, UnlimitedRefusesNoSceneForItsSize) {
  json doc = every_field_set();
  doc["resolution"]["dp"] = 0.002;  // about 3e7 particles, over the default cap of 5e6
  EXPECT_THROW(parse_scene(doc), InputError);
  EXPECT_GT(estimate_particles(parse_scene(doc, SceneLimits::unlimited())), 5.0e6);
}

}  // namespace
}  // namespace shelter
