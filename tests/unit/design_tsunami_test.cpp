// A design tsunami at full scale made a model bore (scene/design_tsunami.h): Ritter's column by
// hand, the scene's first column set from it, refusals by path, and a run of the quick
// rectangle asked for the bore it makes itself, reporting how close its first guess came.
#include "scene/design_tsunami.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shelter {
namespace {

using nlohmann::json;

TEST(DesignTsunami, RittersColumnForASupercriticalAndACriticalTarget) {
  const ModelScale fifty{50, 1025};
  // 5 m at 10.5 m/s at 1:50: h = 0.1 m, u = 1.4849 m/s, F = 1.4849 / sqrt(0.981) = 1.4992;
  // h0 = 0.1 (3.4992)^2 / 4 = 0.30611 m.
  ModelBore b = model_bore({5.0, 10.5, {}}, fifty, 9.81);
  EXPECT_DOUBLE_EQ(b.h2, 0.1);
  EXPECT_NEAR(b.u2, 10.5 / std::sqrt(50.0), 1e-12);
  EXPECT_NEAR(b.froude, b.u2 / std::sqrt(9.81 * 0.1), 1e-12);
  EXPECT_NEAR(b.column_h0, 0.1 * std::pow(b.froude + 2, 2) / 4, 1e-12);
  EXPECT_NEAR(b.column_h0, 0.30611, 1e-5);
  // Ritter's own flow at that point gives the target back: xi = 2 c0 (F - 1) / (F + 2).
  const double c0 = std::sqrt(9.81 * b.column_h0), xi = 2 * c0 * (b.froude - 1) / (b.froude + 2);
  EXPECT_NEAR(std::pow(2 * c0 - xi, 2) / (9 * 9.81), b.h2, 1e-12);
  EXPECT_NEAR(2 * (c0 + xi) / 3, b.u2, 1e-12);
  // A subcritical target lies upstream of the gate, in the reservoir's rarefaction: the same
  // h0 = h (F + 2)^2 / 4, here F = 0.85843 / sqrt(0.91233) = 0.89873, h0 = 0.093 (2.89873)^2 / 4.
  b = model_bore({4.65, 6.07, {}}, fifty, 9.81);
  EXPECT_LT(b.froude, 1.0);
  EXPECT_NEAR(b.froude, 0.89873, 1e-5);
  EXPECT_NEAR(b.column_h0, 0.093 * 2.89873 * 2.89873 / 4, 1e-6);
  EXPECT_LT(b.column_h0, 9.0 / 4.0 * 0.093);  // below the gate's 9 h / 4
}

// ritter_column is ritter_flow's inverse on both sides of the gate: released at the gate the
// column gives the target back at the gauge, t seconds later, with the gate upstream of the
// gauge for F > 1, at it for F = 1 and downstream for F < 1.
TEST(DesignTsunami, RittersColumnAndFlowRoundTripOnBothSidesOfTheGate) {
  const double g = 9.81, x = 0.8, t = 0.4;
  for (const double f : {0.5, 0.9, 1.0, 1.5, 2.5}) {
    const double h = 0.08, u = f * std::sqrt(g * h);
    const RitterColumn c = ritter_column(h, u, x, t, g);
    const auto flow = ritter_flow(c, x, t, g);
    EXPECT_NEAR(flow[0], h, 1e-12) << "F = " << f;
    EXPECT_NEAR(flow[1], u, 1e-12) << "F = " << f;
    EXPECT_NEAR(c.h0, h * (f + 2) * (f + 2) / 4, 1e-12);
    if (f > 1) {
      EXPECT_LT(c.gate_x, x);
    } else if (f < 1) {
      EXPECT_GT(c.gate_x, x);
    } else {
      EXPECT_NEAR(c.gate_x, x, 1e-12);
    }
  }
  // Outside the fan: undisturbed water upstream, the dry bed past the front.
  const RitterColumn c{0.2, 1.0};
  EXPECT_NEAR(ritter_flow(c, 0.1, 0.1, g)[0], 0.2, 1e-12);
  EXPECT_NEAR(ritter_flow(c, 0.1, 0.1, g)[1], 0.0, 1e-12);
  EXPECT_NEAR(ritter_flow(c, 5.0, 0.1, g)[0], 0.0, 1e-12);
}

json quick_with_tsunami(double depth, double speed) {
  json doc = test::scene_json("paper_rect_fixed_quick");
  doc["scale"] = {{"lambda", 50}};
  doc["tsunami"] = {{"depth_m", depth}, {"speed_mps", speed}};
  return doc;
}

using test::scene_refused_at;

TEST(DesignTsunami, TheColumnIsSetFromTheTargetAndAnImpossibleTargetIsRefused) {
  // 4 m at 7 m/s at 1:50: F = 1.117, h0 = 0.08 (3.117)^2 / 4 = 0.194 m, under the 0.2286 m top.
  const Scene s = parse_scene(quick_with_tsunami(4.0, 7.0));
  const double h0 = model_bore({4.0, 7.0, {}}, {50, 1025}, 9.81).column_h0;
  EXPECT_NEAR(h0, 0.1943, 1e-4);
  EXPECT_NEAR(s.fluid.columns[0].max[2] - s.fluid.columns[0].min[2], h0, 1e-12);
  // The resolved scene is a fixed point: read back, the same scene.
  EXPECT_EQ(parse_scene(scene_to_json(s)).hash, s.hash);
  EXPECT_TRUE(scene_refused_at(quick_with_tsunami(5.0, 10.5), "/tsunami/depth_m"));  // 0.306 m
  json no_scale = quick_with_tsunami(4.0, 7.0);
  no_scale.erase("scale");
  EXPECT_TRUE(scene_refused_at(no_scale, "/tsunami"));
  EXPECT_TRUE(scene_refused_at(quick_with_tsunami(30.0, 20.0), "/tsunami/depth_m"));  // too tall
  json missing = quick_with_tsunami(4.0, 7.0);
  missing["tsunami"].erase("speed_mps");
  EXPECT_TRUE(scene_refused_at(missing, "/tsunami/speed_mps"));
  EXPECT_TRUE(scene_refused_at(quick_with_tsunami(-1.0, 7.0), "/tsunami/depth_m"));
}

// A calibrated column (or a user's own) replaces Ritter's first guess, height and gate; one
// the channel cannot hold is refused by its own path.
TEST(DesignTsunami, AGivenColumnSetsTheHeightAndTheGate) {
  json doc = quick_with_tsunami(4.0, 7.0);
  doc["tsunami"]["column"] = {{"height_m", 0.175}, {"gate_x_m", 0.725}};
  const Scene s = parse_scene(doc);
  EXPECT_NEAR(s.fluid.columns[0].max[2], 0.175, 1e-12);
  EXPECT_NEAR(s.fluid.columns[0].max[0], 0.725, 1e-12);
  EXPECT_EQ(parse_scene(scene_to_json(s)).hash, s.hash);
  EXPECT_NE(s.hash, parse_scene(quick_with_tsunami(4.0, 7.0)).hash);
  json tall = doc;
  tall["tsunami"]["column"]["height_m"] = 0.3;
  EXPECT_TRUE(scene_refused_at(tall, "/tsunami/column/height_m"));
  json at_hull = doc;
  at_hull["tsunami"]["column"]["gate_x_m"] = 1.6;  // the hull's upstream end is at 1.5015 m
  EXPECT_TRUE(scene_refused_at(at_hull, "/tsunami/column/gate_x_m"));
  json no_gate = doc;
  no_gate["tsunami"]["column"].erase("gate_x_m");
  EXPECT_TRUE(scene_refused_at(no_gate, "/tsunami/column/gate_x_m"));
}

// The quick rectangle's own bore, 0.093 m at 0.859 m/s at its toe (F = 0.90), asked for at 1:50:
// Ritter puts the column at 0.1954 m against the preset's 0.2 m. At the quick preset's dp of
// 0.025 m both are 8 particle layers, so the first guess here is the preset's own bore: the
// column's height is resolved to dp, which a calibration has to work within.
TEST(DesignTsunami, ARunReportsHowCloseTheFirstGuessCame) {
  const RunResult r =
      test::run_preset("paper_rect_fixed_quick",
                       {"/scale/lambda=50", "/tsunami={\"depth_m\":4.65,\"speed_mps\":6.07}"});
  const auto& m = r.metrics;
  EXPECT_NEAR(m.at("h2_target"), 4.65 / 50, 1e-12);
  EXPECT_NEAR(m.at("u2_target"), 6.07 / std::sqrt(50.0), 1e-12);
  EXPECT_NEAR(m.at("h2_error"), m.at("h2") / m.at("h2_target") - 1, 1e-12);
  EXPECT_NEAR(m.at("u2_error"), m.at("u2") / m.at("u2_target") - 1, 1e-12);
  EXPECT_NEAR(m.at("full_h2_target_m"), 4.65, 1e-9);
  EXPECT_LT(std::fabs(m.at("h2_error")), 0.10);
  EXPECT_LT(std::fabs(m.at("u2_error")), 0.10);
  std::printf(
      "first guess for 4.65 m at 6.07 m/s (1:50): h2 %.4f m (%+.1f%%), u2 %.3f m/s (%+.1f%%)\n",
      m.at("h2"), 100 * m.at("h2_error"), m.at("u2"), 100 * m.at("u2_error"));
}

}  // namespace
}  // namespace shelter
