// The pipeline holds exactly the effects a scene calls for, and says why the rest are absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "run/effect_registry.h"
#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

std::vector<std::string> ran(const RunResult& r) {
  std::vector<std::string> out;
  for (const auto& e : r.effects_ran) out.push_back(e.name);
  return out;
}

std::string skip_reason(const RunResult& r, const std::string& name) {
  for (const auto& e : r.effects_skipped)
    if (e.name == name) return e.reason;
  return "";
}

TEST(Pipeline, DamBreakAssemblesExactlyTheFluidEffects) {
  const RunResult r = plan_scene(test::load_scene("dambreak_martin_moyce"));
  const std::vector<std::string> want = {"time_integration_verlet",
                                         "wall_contact",
                                         "neighbour_grid",
                                         "pressure_wcsph",
                                         "wall_boundary_adami",
                                         "density_diffusion",
                                         "artificial_viscosity",
                                         "laminar_viscosity",
                                         "front_tracking",
                                         "probes",
                                         "health_check"};
  EXPECT_EQ(ran(r), want);
  EXPECT_EQ(skip_reason(r, "outflow"), "no face is an outflow");
  EXPECT_EQ(skip_reason(r, "vtk_output"), "output.vtk_every is 0");
  EXPECT_EQ(r.effects_ran.size() + r.effects_skipped.size(), effect_registry().size());
  // The pair terms report the loop that evaluates them.
  for (const auto& e : r.effects_ran)
    EXPECT_EQ(e.fused_into, e.name == "density_diffusion" || e.name == "artificial_viscosity" ||
                                    e.name == "laminar_viscosity"
                                ? "pressure_wcsph"
                                : "")
        << e.name;
}

TEST(Pipeline, SceneOptionsAddAndRemoveEffects) {
  const Scene s = test::load_scene("dambreak_martin_moyce",
                                   {"/domain/outflow=[\"x+\"]", "/domain/walls=[\"x-\", \"z-\"]",
                                    "/fluid/artificial_viscosity=0", "/fluid/density_diffusion=0",
                                    "/fluid/viscosity=0", "/probes=[]"});
  const RunResult r = plan_scene(s);
  const auto names = ran(r);
  EXPECT_NE(std::find(names.begin(), names.end(), "outflow"), names.end());
  EXPECT_EQ(skip_reason(r, "artificial_viscosity"), "artificial_viscosity is 0");
  EXPECT_EQ(skip_reason(r, "density_diffusion"), "density_diffusion is 0");
  EXPECT_EQ(skip_reason(r, "laminar_viscosity"), "viscosity is 0");
  EXPECT_EQ(skip_reason(r, "probes"), "scene has no probes");
}

TEST(Pipeline, VtkNeedsAnIntervalAndADirectory) {
  const Scene s = test::load_scene("dambreak_martin_moyce", {"/output/vtk_every=0.01"});
  EXPECT_EQ(skip_reason(plan_scene(s), "vtk_output"), "no output directory for this run");
  RunOptions opt;
  opt.output_dir = "/tmp/unused";
  const auto names = ran(plan_scene(s, opt));
  EXPECT_NE(std::find(names.begin(), names.end(), "vtk_output"), names.end());
}

TEST(Pipeline, EveryRegistryNameIsUnique) {
  std::vector<std::string> names;
  for (const auto& e : effect_registry()) names.push_back(e.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
}

}  // namespace
}  // namespace shelter

namespace shelter {
namespace {

// A few steps of a tiny dam break through every fluid effect (and VTK), so that the sanitizer
// configuration exercises the whole step.
TEST(Simulation, TinyDamBreakStepsCleanly) {
  const Scene s = test::load_scene(
      "dambreak_martin_moyce",
      {"/resolution/dp=0.01", "/domain/max/1=0.08", "/fluid/columns/0/max/1=0.08",
       "/probes/0/at/1=0.04", "/probes/1/at/1=0.04", "/time/end=0.01", "/output/vtk_every=0.005",
       "/domain/outflow=[\"x+\"]", "/domain/walls=[\"x-\", \"z-\"]",
       "/probes/2={\"name\": \"u_mid\", \"kind\": \"velocity\", \"at\": [0.03, 0.04, 0.03]}"});
  RunOptions opt;
  opt.threads = 2;
  opt.output_dir = ::testing::TempDir() + "/tiny_dambreak";
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  EXPECT_GT(r.steps, 10);
  EXPECT_EQ(r.particles.fluid_final, r.particles.fluid);
  const std::vector<std::string> cols = {"t",       "front_x", "residual", "p_bottom",
                                         "u_mid_u", "u_mid_v", "u_mid_w"};
  EXPECT_EQ(r.series_names, cols);
  for (const auto& row : r.series) {
    ASSERT_EQ(row.size(), cols.size());
    for (double v : row) EXPECT_TRUE(std::isfinite(v));
  }
  // The column starts to fall: the velocity probe sees downward and forward motion.
  const auto& last = r.series.back();
  EXPECT_LT(last[6], 0.0);
}

}  // namespace
}  // namespace shelter

namespace shelter {
namespace {

TEST(Pipeline, FixedShelterAssemblesHullEffectsAndNoMotion) {
  const RunResult r =
      plan_scene(test::load_scene("paper_rect_fixed_quick", {"/fluid/scheme=\"wcsph\""}));
  const auto names = ran(r);
  for (const char* e :
       {"shelter_hull", "body_boundary_adami", "fluid_body_force", "body_output", "outflow"})
    EXPECT_NE(std::find(names.begin(), names.end(), e), names.end()) << e;
  // Left to its default, a scene with a shelter runs the incompressible scheme; one without
  // a shelter, and one that names its scheme, keep theirs.
  const RunResult isph = plan_scene(test::load_scene("paper_rect_fixed_quick"));
  const auto isph_names = ran(isph);
  EXPECT_NE(std::find(isph_names.begin(), isph_names.end(), "pressure_isph"), isph_names.end());
  EXPECT_EQ(skip_reason(isph, "pressure_wcsph"), "fluid scheme is not wcsph");
  EXPECT_EQ(test::load_scene("paper_rect_fixed_quick").fluid.scheme, "isph");
  EXPECT_EQ(test::load_scene("paper_rect_fixed_quick").resolution.precision, "double");
  EXPECT_EQ(test::load_scene("dambreak_martin_moyce").fluid.scheme, "wcsph");
  EXPECT_EQ(skip_reason(r, "rigid_body_6dof"), "shelter support is fixed");
  EXPECT_EQ(skip_reason(r, "body_ground_contact"), "shelter support is fixed");
  // A free shelter in air runs only the body: no SPH at all.
  const RunResult air = plan_scene(test::load_scene("shelter_on_ground"));
  const std::vector<std::string> body_only = {"rigid_body_6dof", "body_ground_contact",
                                              "body_output", "health_check"};
  EXPECT_EQ(ran(air), body_only);
  // The dam break has no shelter: its hull effects are skipped, saying why.
  const RunResult d = plan_scene(test::load_scene("dambreak_martin_moyce"));
  EXPECT_EQ(skip_reason(d, "shelter_hull"), "scene has no shelter");
  EXPECT_EQ(skip_reason(d, "fluid_body_force"), "scene has no shelter");
  EXPECT_EQ(skip_reason(d, "body_output"), "scene has no shelter");
  // A fixed shelter never touches mooring code.
  EXPECT_EQ(skip_reason(r, "mooring_edem"), "shelter support is fixed");
  EXPECT_EQ(skip_reason(r, "keel_uplift"), "shelter support is fixed");
}

TEST(Pipeline, AMooredSceneAssemblesTheMooringAndOnlyWhatItNeeds) {
  const RunResult wet = plan_scene(test::load_scene("paper_stream_moored4_quick"));
  const auto names = ran(wet);
  for (const char* e : {"rigid_body_6dof", "body_ground_contact", "keel_uplift", "mooring_edem",
                        "mooring_hydrodynamics"})
    EXPECT_NE(std::find(names.begin(), names.end(), e), names.end()) << e;
  EXPECT_EQ(skip_reason(wet, "bond_breaking"), "mooring breaking_strain is not set");
  EXPECT_EQ(
      plan_scene(test::load_scene("paper_stream_moored4_quick", {"/mooring/breaking_strain=0.5"}))
          .effects_ran.size(),
      wet.effects_ran.size() + 1);
  // Lines in air: no SPH, no line hydrodynamics, no floor contact without a floor.
  const RunResult air = plan_scene(test::load_scene("mooring_hanging_mass"));
  const std::vector<std::string> lines_only = {"rigid_body_6dof", "body_output", "mooring_edem",
                                               "health_check"};
  EXPECT_EQ(ran(air), lines_only);
  EXPECT_EQ(skip_reason(air, "mooring_hydrodynamics"), "scene has no fluid");
  EXPECT_EQ(air.particles.mooring, 20u);
}

}  // namespace
}  // namespace shelter
