// Froude similarity (run/prototype_metrics.h): the factors by hand at 1:50 in sea water, the
// conversions round-trip, which metrics scale and which stay, the `scale` section refused by
// path, and a run of the quick rectangle at 1:50 reporting its figures at full scale.
#include "run/prototype_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shelter {
namespace {

using nlohmann::json;

const ModelScale kFifty{50, 1025};

TEST(PrototypeScale, FroudeFactorsAtOneToFiftyInSeaWater) {
  const double r = 1025.0 / 1000.0, l = 50;
  EXPECT_DOUBLE_EQ(froude_factor(Dimension::Length, kFifty, 1000), 50);
  EXPECT_DOUBLE_EQ(froude_factor(Dimension::Area, kFifty, 1000), 2500);
  EXPECT_DOUBLE_EQ(froude_factor(Dimension::Volume, kFifty, 1000), 125000);
  EXPECT_DOUBLE_EQ(froude_factor(Dimension::Time, kFifty, 1000), std::sqrt(50.0));
  EXPECT_DOUBLE_EQ(froude_factor(Dimension::Speed, kFifty, 1000), std::sqrt(50.0));
  // 10 N on the model: 10 * 125000 * 1.025 = 1281.25 kN on the prototype.
  EXPECT_DOUBLE_EQ(to_prototype(Dimension::Force, 10, kFifty, 1000), 1281250.0);
  EXPECT_DOUBLE_EQ(froude_factor(Dimension::Impulse, kFifty, 1000), r * l * l * l * std::sqrt(l));
  EXPECT_DOUBLE_EQ(froude_factor(Dimension::MomentumFlux, kFifty, 1000), 2500);
  // The seed's 298 N/m line at 1:50: 298 * 2500 * 1.025 = 763.6 kN/m.
  EXPECT_NEAR(to_prototype(Dimension::Stiffness, 298, kFifty, 1000), 763625.0, 1e-6);
  for (Dimension d :
       {Dimension::Length, Dimension::Area, Dimension::Volume, Dimension::Time, Dimension::Speed,
        Dimension::Force, Dimension::Impulse, Dimension::MomentumFlux, Dimension::Stiffness}) {
    const double x = 3.7;
    EXPECT_NEAR(to_model(d, to_prototype(d, x, kFifty, 1000), kFifty, 1000), x, 1e-12 * x);
    EXPECT_NEAR(to_prototype(d, to_model(d, x, {30, 1030}, 998), {30, 1030}, 998), x, 1e-12 * x);
  }
  // A bore's Froude number u / sqrt(g h) is the same at both scales.
  const double h = 0.093, u = 0.86;
  const double hp = to_prototype(Dimension::Length, h, kFifty, 1000),
               up = to_prototype(Dimension::Speed, u, kFifty, 1000);
  EXPECT_NEAR(up / std::sqrt(9.81 * hp), u / std::sqrt(9.81 * h), 1e-12);
}

TEST(PrototypeScale, OnlyDimensionalMetricsScaleEachUnderItsPrototypeName) {
  EXPECT_EQ(metric_dimension("fx_max"), Dimension::Force);
  EXPECT_EQ(metric_dimension("support_max_100ms"), Dimension::Force);
  EXPECT_EQ(metric_dimension("tension_max"), Dimension::Force);
  EXPECT_EQ(metric_dimension("anchor_tension_max_3"), Dimension::Force);
  EXPECT_EQ(metric_dimension("code_japan_a3_N"), Dimension::Force);
  EXPECT_EQ(metric_dimension("fx_impulse_ns"), Dimension::Impulse);
  EXPECT_EQ(metric_dimension("h2"), Dimension::Length);
  EXPECT_EQ(metric_dimension("u2_local"), Dimension::Speed);
  EXPECT_EQ(metric_dimension("impact_start_s"), Dimension::Time);
  EXPECT_EQ(metric_dimension("capacity_m3"), Dimension::Volume);
  EXPECT_EQ(metric_dimension("hu2_max_m3ps2"), Dimension::MomentumFlux);
  EXPECT_EQ(metric_dimension("line_breaking_load_N"), Dimension::Force);
  for (const char* same :
       {"fx_max_star", "ax_max_g", "az_max_g_5hz", "roll_max_deg", "fx_max_to_code_asce7_drag",
        "hull_contact_impulse_ratio", "dp_over_length", "lines_broken", "code_asce7_cd"})
    EXPECT_FALSE(metric_dimension(same)) << same;
  EXPECT_EQ(prototype_metric_name("fx_max", Dimension::Force), "full_fx_max_kN");
  EXPECT_EQ(prototype_metric_name("code_japan_a3_N", Dimension::Force), "full_code_japan_a3_kN");
  EXPECT_EQ(prototype_metric_name("impact_start_s", Dimension::Time), "full_impact_start_s");
  std::map<std::string, double> m = {{"fx_max", 10}, {"roll_max_deg", 2}, {"h2", 0.1}};
  add_prototype_metrics(kFifty, 1000, m);
  EXPECT_DOUBLE_EQ(m.at("full_fx_max_kN"), 1281.25);
  EXPECT_DOUBLE_EQ(m.at("full_h2_m"), 5.0);
  EXPECT_DOUBLE_EQ(m.at("scale_lambda"), 50);
  EXPECT_EQ(m.count("full_roll_max_deg"), 0u);  // an angle is an angle at both scales
  EXPECT_EQ(m.size(), 6u);
}

TEST(PrototypeScale, TheScaleSectionIsRefusedByPath) {
  json doc = test::scene_json("paper_rect_fixed_quick");
  const std::string hash = parse_scene(doc).hash;
  auto problem = [&](const json& scale, const std::string& path) {
    json d = doc;
    d["scale"] = scale;
    return test::scene_refused_at(d, path);
  };
  EXPECT_TRUE(problem(json::object(), "/scale/lambda"));  // required, not a silent 1
  EXPECT_TRUE(problem({{"lambda", 0.5}}, "/scale/lambda"));
  EXPECT_TRUE(problem({{"lambda", "fifty"}}, "/scale/lambda"));
  EXPECT_TRUE(problem({{"lambda", 50}, {"prototype_density", 10}}, "/scale/prototype_density"));
  EXPECT_TRUE(problem({{"lambda", 50}, {"ratio", 2}}, "/scale/ratio"));
  json scaled = doc;
  scaled["scale"] = {{"lambda", 50}};
  const Scene s = parse_scene(scaled);
  ASSERT_TRUE(s.scale);
  EXPECT_DOUBLE_EQ(s.scale->prototype_density, 1025);
  EXPECT_NE(s.hash, hash);  // a scaled scene is another scene
  EXPECT_EQ(scene_to_json(s)["scale"]["lambda"], 50);
}

TEST(PrototypeScale, ARunAtOneToFiftyReportsItsFiguresAtFullScale) {
  const RunResult r = test::run_preset("paper_rect_fixed_quick", {"/scale/lambda=50"});
  const auto& m = r.metrics;
  const double force = 125000 * 1.025 / 1000;  // N to kN
  EXPECT_NEAR(m.at("full_fx_max_kN"), m.at("fx_max") * force, 1e-9 * m.at("full_fx_max_kN"));
  EXPECT_NEAR(m.at("full_code_asce7_drag_kN"), m.at("code_asce7_drag_N") * force,
              1e-9 * m.at("full_code_asce7_drag_kN"));
  EXPECT_NEAR(m.at("full_h2_m"), 50 * m.at("h2"), 1e-12);
  EXPECT_NEAR(m.at("full_impact_start_s"), std::sqrt(50.0) * m.at("impact_start_s"), 1e-12);
  EXPECT_NEAR(m.at("full_capacity_m3"), 125000 * m.at("capacity_m3"), 1e-9);
  EXPECT_EQ(m.count("full_fx_max_star"), 0u);
  EXPECT_DOUBLE_EQ(m.at("scale_lambda"), 50);
  std::printf("quick rectangle at 1:50: fx_max %.1f kN, h2 %.2f m, u2 %.2f m/s, impact at %.2f s\n",
              m.at("full_fx_max_kN"), m.at("full_h2_m"), m.at("full_u2_mps"),
              m.at("full_impact_start_s"));
}

}  // namespace
}  // namespace shelter
