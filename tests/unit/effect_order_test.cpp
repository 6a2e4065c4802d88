// The pipeline orders each stage from what its effects declare they read, write and add to,
// and refuses declarations that do not close (run/effect_order.h, docs/solver.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "effects/state_fields.h"
#include "run/effect_registry.h"
#include "run/pipeline.h"
#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

using namespace field;

constexpr Stage kSteps[] = {kStageAdvance, kStagePreForce, kStageForce,
                            kStageCorrect, kStagePostStep, kStageInit};

/// Position of `name` in `order` (order.size() when absent).
std::size_t at(const std::vector<std::string>& order, const std::string& name) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), name) - order.begin());
}

/// A pipeline of a preset and the effects it built, by name.
struct Built {
  Scene scene;
  RunOptions options;
  RunContext context{scene, options};
  Pipeline pipeline{context};
  std::map<std::string, std::unique_ptr<Effect>> effects;  // rebuilt from the registry rows
  explicit Built(Scene s) : scene(std::move(s)) {
    for (const auto& e : effect_registry())
      if (e.needed(context).needed) effects[e.name] = e.make(context);
  }
};

/// Every declared field's writer runs before its adders, and both before its readers.
void expect_ordered(const Built& b) {
  for (Stage s : kSteps) {
    const auto order = b.pipeline.order(s);
    for (const auto& name : order) {
      const auto& e = *b.effects.at(name);
      for (const StageAccess& a : e.access()) {
        if (a.stage != s) continue;
        for (const auto& other : order) {
          if (other == name) continue;
          for (const StageAccess& o : b.effects.at(other)->access()) {
            if (o.stage != s) continue;
            auto has = [](const std::vector<std::string>& v, const std::string& f) {
              return std::find(v.begin(), v.end(), f) != v.end();
            };
            for (const auto& f : a.reads) {
              if (has(o.writes, f) || has(o.adds, f)) {
                EXPECT_LT(at(order, other), at(order, name))
                    << stage_name(s) << ": " << other << " changes " << f << ", read by " << name;
              }
            }
            for (const auto& f : a.adds) {
              if (has(o.writes, f)) {
                EXPECT_LT(at(order, other), at(order, name))
                    << stage_name(s) << ": " << other << " writes " << f << ", added to by "
                    << name;
              }
            }
          }
        }
      }
    }
  }
}

TEST(EffectOrder, MooredShelterStagesRunWritersThenAddersThenReaders) {
  for (const char* precision : {"\"single\"", "\"double\""}) {
    const Built b(test::load_scene("paper_stream_moored4_quick",
                                   {"/fluid/scheme=\"wcsph\"",
                                    std::string("/resolution/precision=") + precision}));
    expect_ordered(b);
    const auto force = b.pipeline.order(kStageForce);
    EXPECT_LT(at(force, "pressure_wcsph"), at(force, "fluid_body_force"));
    EXPECT_LT(at(force, "fluid_body_force"), at(force, "keel_uplift"));
    EXPECT_LT(at(force, "keel_uplift"), force.size());
    const auto pre = b.pipeline.order(kStagePreForce);
    EXPECT_LT(at(pre, "neighbour_grid"), at(pre, "wall_boundary_adami"));
    EXPECT_LT(at(pre, "pressure_wcsph"), at(pre, "wall_boundary_adami"));
    EXPECT_LT(at(pre, "pressure_wcsph"), at(pre, "body_boundary_adami"));
    EXPECT_LT(at(pre, "rigid_body_6dof"), at(pre, "body_boundary_adami"));
    EXPECT_LT(at(pre, "wall_contact"), at(pre, "neighbour_grid"));
    const auto advance = b.pipeline.order(kStageAdvance);
    EXPECT_EQ(advance, (std::vector<std::string>{"time_integration_verlet", "rigid_body_6dof"}));
    const auto init = b.pipeline.order(kStageInit);
    EXPECT_LT(at(init, "shelter_hull"), at(init, "rigid_body_6dof"));
    EXPECT_LT(at(init, "shelter_hull"), at(init, "neighbour_grid"));
  }
}

TEST(EffectOrder, FixedShelterAndDamBreakStagesAreOrdered) {
  const Built fixed(test::load_scene("paper_rect_fixed_quick", {"/fluid/scheme=\"wcsph\""}));
  expect_ordered(fixed);
  // The one change from registry row order: outflow reads the positions wall_contact corrects.
  const std::vector<std::string> pre = {"wall_contact",        "outflow",
                                        "neighbour_grid",      "pressure_wcsph",
                                        "wall_boundary_adami", "body_boundary_adami"};
  EXPECT_EQ(fixed.pipeline.order(kStagePreForce), pre);
  const std::vector<std::string> force = {"pressure_wcsph", "fluid_body_force"};
  EXPECT_EQ(fixed.pipeline.order(kStageForce), force);
  const Built dam(test::load_scene("dambreak_martin_moyce", {"/domain/wall_slip=\"no_slip\"",
                                                             "/resolution/precision=\"double\""}));
  expect_ordered(dam);
}

// The second scheme builds its own pipeline from the same declarations: the Poisson
// solve before the hull force that reads its pressure, the kick before the shift that reads the
// new velocity, and none of WCSPH's equation-of-state, density-diffusion or Adami passes.
TEST(EffectOrder, IsphPipelineIsOrderedAndHasNoWcsphPasses) {
  const Built fixed(test::load_scene("paper_rect_fixed_quick", {"/fluid/scheme=\"isph\""}));
  expect_ordered(fixed);
  const std::vector<std::string> force = {"pressure_isph", "fluid_body_force"};
  EXPECT_EQ(fixed.pipeline.order(kStageForce), force);
  const std::vector<std::string> correct = {"time_integration_isph", "particle_shifting"};
  EXPECT_EQ(fixed.pipeline.order(kStageCorrect), correct);
  const std::vector<std::string> pre = {"wall_contact", "outflow", "neighbour_grid"};
  EXPECT_EQ(fixed.pipeline.order(kStagePreForce), pre);
  RunResult planned = plan_scene(fixed.scene, fixed.options);
  std::map<std::string, std::string> skipped;
  for (const auto& e : planned.effects_skipped) skipped[e.name] = e.reason;
  for (const char* wcsph : {"pressure_wcsph", "time_integration_verlet", "wall_boundary_adami",
                            "body_boundary_adami", "density_diffusion", "artificial_viscosity"})
    EXPECT_TRUE(skipped.count(wcsph)) << wcsph << " built under isph";
  bool laminar_in_isph = false;
  for (const auto& e : planned.effects_ran)
    laminar_in_isph =
        laminar_in_isph || (e.name == "laminar_viscosity" && e.fused_into == "pressure_isph");
  EXPECT_TRUE(laminar_in_isph);
  const Built dam(test::load_scene("dambreak_martin_moyce", {"/fluid/scheme=\"isph\""}));
  expect_ordered(dam);
}

TEST(EffectOrder, EveryPresetPlansAndDeclaresOnlyKnownFields) {
  const std::set<std::string> known(kAll.begin(), kAll.end());
  for (const auto& file : std::filesystem::directory_iterator(SHELTER_SCENES_DIR)) {
    if (file.path().extension() != ".json") continue;
    const std::string name = file.path().stem().string();
    SCOPED_TRACE(name);
    // Each precision under wcsph, and the scene as it stands (a shelter's default is isph).
    for (const char* precision : {"\"single\"", "\"double\"", ""}) {
      std::vector<std::string> overrides;
      if (*precision)
        overrides = {"/fluid/scheme=\"wcsph\"", std::string("/resolution/precision=") + precision};
      std::unique_ptr<Built> b;
      ASSERT_NO_THROW(b = std::make_unique<Built>(test::load_scene(name, overrides)));
      for (const auto& [effect, e] : b->effects)
        for (const StageAccess& a : e->access())
          for (const auto* list : {&a.reads, &a.writes, &a.adds})
            for (const auto& f : *list) {
              EXPECT_TRUE(known.count(f)) << effect << ": " << f;
            }
    }
  }
}

TEST(EffectOrder, StagesAreTheStagesAccessNames) {
  // Today's stage masks, from before they were derived from access().
  const std::map<std::string, unsigned> want = {
      {"time_integration_verlet", kStageAdvance | kStageCorrect},
      {"outflow", kStagePreForce},
      {"shelter_hull", 0},
      {"rigid_body_6dof", kStageAdvance | kStagePreForce | kStagePostStep},
      {"body_ground_contact", 0},
      {"wall_contact", kStagePreForce},
      {"neighbour_grid", kStagePreForce},
      {"pressure_wcsph", kStagePreForce | kStageForce},
      {"wall_boundary_adami", kStagePreForce},
      {"body_boundary_adami", kStagePreForce},
      {"density_diffusion", 0},
      {"artificial_viscosity", 0},
      {"laminar_viscosity", 0},
      {"fluid_body_force", kStageForce},
      {"keel_uplift", kStageForce},
      {"front_tracking", kStagePostStep},
      {"probes", kStagePostStep},
      {"body_output", kStagePostStep},
      {"mooring_edem", kStagePostStep},
      {"bond_breaking", 0},
      {"mooring_hydrodynamics", kStagePostStep},
      {"health_check", kStagePostStep},
      {"vtk_output", kStagePostStep}};
  RunOptions opt;
  opt.output_dir = "/tmp/unused";
  const Scene s = test::load_scene(
      "paper_stream_moored4_quick",
      {"/fluid/scheme=\"wcsph\"", "/mooring/breaking_strain=0.5", "/output/vtk_every=0.1",
       "/probes=[{\"name\": \"p\", \"kind\": \"pressure\", \"at\": [1, 0.1, 0.05]}]"});
  const RunContext c{s, opt};
  std::size_t seen = 0;
  for (const auto& entry : effect_registry()) {
    if (!entry.needed(c).needed) continue;
    const auto e = entry.make(c);
    ASSERT_TRUE(want.count(e->name())) << e->name();
    EXPECT_EQ(e->stages(), want.at(e->name())) << e->name();
    if (!e->hosts().empty()) {
      EXPECT_TRUE(e->access().empty()) << e->name() << " is fused";
    }
    ++seen;
  }
  EXPECT_GT(seen, 15u);
}

}  // namespace
}  // namespace shelter
