// The isph Poisson solve's tolerance as a scene field: read, written only when set, refused by
// path where it is out of range or the scheme solves no Poisson equation, and honoured by the
// solve (a looser tolerance takes fewer iterations and stops at the residual it was given).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "run/simulation.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shelter {
namespace {

const std::string kHead = R"({"domain": {"min": [0,0,0], "max": [1,0.5,0.3]},
  "fluid": {"columns": [{"min": [0,0,0], "max": [0.3,0.5,0.2]}], "scheme": )";

Scene scene_with(const std::string& scheme, const std::string& resolution) {
  return parse_scene(
      nlohmann::json::parse(kHead + "\"" + scheme + "\"}, \"resolution\": " + resolution + "}"));
}

TEST(PpeTolerance, AnIsphSceneSetsItAndEveryOtherIsRefusedByField) {
  const Scene loose = scene_with("isph", R"({"dp": 0.05, "ppe_tolerance": 1e-5})");
  ASSERT_TRUE(loose.resolution.ppe_tolerance.has_value());
  EXPECT_DOUBLE_EQ(*loose.resolution.ppe_tolerance, 1e-5);
  EXPECT_DOUBLE_EQ(scene_to_json(loose)["resolution"]["ppe_tolerance"].get<double>(), 1e-5);
  // Left out, it is not written: scenes without it keep their hashes.
  const Scene plain = scene_with("isph", R"({"dp": 0.05})");
  EXPECT_FALSE(plain.resolution.ppe_tolerance.has_value());
  EXPECT_FALSE(scene_to_json(plain)["resolution"].contains("ppe_tolerance"));
  EXPECT_NE(loose.hash, plain.hash);
  auto refused = [](const std::string& scheme, const std::string& resolution,
                    const std::string& word) {
    try {
      scene_with(scheme, resolution);
      ADD_FAILURE() << "accepted: " << scheme << " " << resolution;
    } catch (const InputError& e) {
      ASSERT_EQ(e.problems().size(), 1u) << e.what();
      EXPECT_EQ(e.problems()[0].path, "/resolution/ppe_tolerance");
      EXPECT_NE(e.problems()[0].message.find(word), std::string::npos) << e.what();
    }
  };
  refused("wcsph", R"({"dp": 0.05, "ppe_tolerance": 1e-5})", "isph");
  refused("isph", R"({"dp": 0.05, "ppe_tolerance": 0})", "0");
  refused("isph", R"({"dp": 0.05, "ppe_tolerance": 0.01})", "0.01");
}

// The quick rectangle's bore on its way to the hull (0.3 s) at two tolerances three decades apart.
TEST(PpeTolerance, TheSolveStopsAtTheResidualTheSceneGivesIt) {
  auto run = [](const std::string& tolerance) {
    const Scene s = test::load_scene("paper_rect_fixed_quick",
                                     {"/time/end=0.3", "/resolution/ppe_tolerance=" + tolerance});
    RunOptions opt;
    opt.threads = 2;
    const RunResult r = run_scene(s, opt);
    EXPECT_EQ(r.status, RunStatus::Ok) << r.reason;
    return r;
  };
  const RunResult tight = run("1e-8"), loose = run("1e-5");
  EXPECT_LE(tight.numerics.at("ppe_residual_max"), 1e-7);
  EXPECT_LE(loose.numerics.at("ppe_residual_max"), 1e-4);
  EXPECT_GT(loose.numerics.at("ppe_residual_max"), 1e-8);  // it stopped early, as it was told
  EXPECT_LT(loose.numerics.at("ppe_iterations_mean"),
            0.8 * tight.numerics.at("ppe_iterations_mean"));
}

}  // namespace
}  // namespace shelter
