// The mooring as a designer sizes it (effects/mooring/mooring_edem.h): a line's breaking load,
// given or from its breaking strain, over the peak tension, on the four lines that hold a hull
// against a steady sideways pull in air; refused by path when it is not a load.
#include <gtest/gtest.h>

#include <string>

#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shelter {
namespace {

TEST(MooringSafety, TheFactorIsTheBreakingLoadOverThePeakTension) {
  const RunResult given =
      test::run_preset("mooring_sideways_pull", {"/time/end=1", "/mooring/breaking_load=50"});
  const auto& m = given.metrics;
  ASSERT_GT(m.at("tension_max"), 0.1);
  EXPECT_DOUBLE_EQ(m.at("line_breaking_load_N"), 50.0);
  EXPECT_DOUBLE_EQ(m.at("mooring_safety_factor"), 50.0 / m.at("tension_max"));
  // From the breaking strain: the whole line stretched to it, 298 N/m x 0.2 m x 0.5 = 29.8 N.
  const RunResult strained =
      test::run_preset("mooring_sideways_pull", {"/time/end=1", "/mooring/breaking_strain=0.5"});
  EXPECT_NEAR(strained.metrics.at("line_breaking_load_N"), 29.8, 1e-9);
  EXPECT_NEAR(strained.metrics.at("mooring_safety_factor"),
              29.8 / strained.metrics.at("tension_max"), 1e-9);
  // A line that never breaks has no factor to report.
  const RunResult unbreakable = test::run_preset("mooring_sideways_pull", {"/time/end=0.2"});
  EXPECT_EQ(unbreakable.metrics.count("mooring_safety_factor"), 0u);
  std::printf("sideways pull: peak tension %.3f N, factor %.2f against a 50 N line\n",
              m.at("tension_max"), m.at("mooring_safety_factor"));
}

TEST(MooringSafety, ABreakingLoadThatIsNotALoadIsRefusedByPath) {
  nlohmann::json doc = test::scene_json("mooring_sideways_pull");
  doc["mooring"]["breaking_load"] = -3;
  EXPECT_TRUE(test::scene_refused_at(doc, "/mooring/breaking_load"));
  doc["mooring"].erase("breaking_load");
  const std::string hash = parse_scene(doc).hash;
  doc["mooring"]["breaking_load"] = nullptr;  // unset, as if not written
  EXPECT_EQ(parse_scene(doc).hash, hash);
}

}  // namespace
}  // namespace shelter
