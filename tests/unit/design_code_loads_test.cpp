// The design codes' loads (effects/body/design_code_loads.h) against hand calculations, and a
// real run of the quick rectangle whose code loads are what the formulas give from its own
// toe gauge and hull.
#include "effects/body/design_code_loads.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "support/test_support.h"

namespace shelter {
namespace {

TEST(DesignCodeLoads, Asce7DragCoefficientFollowsTable6101BetweenItsRows) {
  EXPECT_DOUBLE_EQ(asce7_drag_coefficient(2.86), 1.25);  // the seed's shelter: B / H = 2.86
  EXPECT_DOUBLE_EQ(asce7_drag_coefficient(12), 1.25);
  EXPECT_DOUBLE_EQ(asce7_drag_coefficient(14), 1.275);  // halfway from 12 (1.25) to 16 (1.3)
  EXPECT_DOUBLE_EQ(asce7_drag_coefficient(16), 1.3);
  EXPECT_DOUBLE_EQ(asce7_drag_coefficient(32.5), 1.45);   // halfway from 26 (1.4) to 39 (1.5)
  EXPECT_DOUBLE_EQ(asce7_drag_coefficient(87.5), 1.775);  // halfway from 65 to 110
  EXPECT_DOUBLE_EQ(asce7_drag_coefficient(200), 2.0);
  EXPECT_DOUBLE_EQ(asce7_drag_coefficient(1e4), 2.0);
}

// A full-scale shelter 10 m wide and 5 m tall in a bore 3 m deep at 4 m/s: (h u^2)max = 48
// m^3/s^2, rho = 1000 kg/m^3 (rho_s = 1100), g = 9.81 m/s^2, its closed volume below 3 m 150 m^3.
TEST(DesignCodeLoads, EachClauseGivesItsHandCalculation) {
  CodeLoadInputs in;
  in.rho = 1000;
  in.g = 9.81;
  in.width = 10;
  in.height = 5;
  in.h = 3;
  in.hu2_max = 3 * 4.0 * 4.0;
  in.wet_volume = 150;
  const CodeLoads c = code_loads(in);
  // B / h_sx = 10 / 3 < 12: C_d = 1.25. F_dx = 1/2 1100 1.25 1 10 48 = 330 kN.
  EXPECT_DOUBLE_EQ(c.asce7_cd, 1.25);
  EXPECT_NEAR(c.asce7_drag, 330000.0, 1e-6);
  EXPECT_NEAR(c.asce7_bore, 495000.0, 1e-6);  // 1.5 F_dx
  // 1100 9.81 10 (3 * 3 - 3^2 / 2) = 485.595 kN = 1/2 rho_s g B h^2.
  EXPECT_NEAR(c.asce7_hydrostatic, 485595.0, 1e-6);
  EXPECT_NEAR(c.asce7_buoyancy, 1100 * 9.81 * 150.0, 1e-6);  // 1618.65 kN
  // FEMA P-646: 1/2 1100 2.0 10 48 = 528 kN, the surge 1.5 times it.
  EXPECT_NEAR(c.fema_drag, 528000.0, 1e-6);
  EXPECT_NEAR(c.fema_surge, 792000.0, 1e-6);
  // Japan a = 3: the pressure reaches 9 m, the front only 5: 1000 9.81 10 (9 * 5 - 25 / 2)
  // = 3188.25 kN; a = 2: (6 * 5 - 12.5) = 1716.75 kN; a = 1.5 stops at 4.5 m below the top:
  // (4.5 * 4.5 - 4.5^2 / 2) = 10.125, 993.2625 kN.
  EXPECT_NEAR(c.japan_a3, 3188250.0, 1e-6);
  EXPECT_NEAR(c.japan_a2, 1716750.0, 1e-6);
  EXPECT_NEAR(c.japan_a15, 993262.5, 1e-6);
  std::map<std::string, double> m;
  add_code_load_metrics(c, 660000.0, m);
  EXPECT_DOUBLE_EQ(m.at("code_asce7_drag_N"), c.asce7_drag);
  EXPECT_DOUBLE_EQ(m.at("fx_max_to_code_asce7_drag"), 2.0);
  EXPECT_DOUBLE_EQ(m.at("fx_max_to_code_fema_p646_surge"), 660000.0 / 792000.0);
  EXPECT_DOUBLE_EQ(m.at("fx_max_to_code_japan_a3"), 660000.0 / 3188250.0);
  EXPECT_EQ(m.count("fx_max_to_code_asce7_buoyancy"), 0u);  // vertical: no ratio
  // Dry: nothing.
  in.h = 0;
  EXPECT_EQ(code_loads(in).asce7_drag, 0.0);
}

TEST(DesignCodeLoads, OnAWallThreeDepthsTallJapansPressureIsFemaOldSurgeForce) {
  // z_t = 3 h: rho g B (3 h 3 h - 9 h^2 / 2) = 4.5 rho g B h^2 (FEMA P-646 2008, Eq. 6-7).
  const double h = 2, b = 1;
  EXPECT_NEAR(japan_guideline_force(3, 1000, 9.81, b, h, 10), 4.5 * 1000 * 9.81 * b * h * h, 1e-9);
  // Any taller and nothing more: the pressure is zero above 3 h.
  EXPECT_DOUBLE_EQ(japan_guideline_force(3, 1000, 9.81, b, h, 100),
                   japan_guideline_force(3, 1000, 9.81, b, h, 6));
}

// The quick rectangle: its code loads are the clauses applied to its own toe gauge and hull,
// and the seed's normalised force has its Japanese counterpart 3 - H / (2 h2) when the bore
// overtops the shelter.
TEST(DesignCodeLoads, ARunReportsTheClausesAppliedToItsOwnBore) {
  const RunResult r = test::run_preset("paper_rect_fixed_quick");
  const auto& m = r.metrics;
  const nlohmann::json scene = test::scene_json("paper_rect_fixed_quick");
  const double b = scene["shelter"]["hull"]["breadth"].get<double>();
  const double height = scene["shelter"]["hull"]["height"].get<double>();
  const double h2 = m.at("h2"), hu2 = m.at("hu2_max_m3ps2");
  const double rho = 1000, g = 9.81, rho_s = 1.1 * rho;
  ASSERT_GT(h2, height) << "the quick preset's bore overtops the shelter";
  EXPECT_GT(hu2, 0.5 * h2 * m.at("u2") * m.at("u2"));  // the largest flux, not the mean's
  const double cd = asce7_drag_coefficient(b / height);
  EXPECT_NEAR(m.at("code_asce7_drag_N"), 0.5 * rho_s * cd * b * hu2, 1e-9);
  EXPECT_NEAR(m.at("code_fema_p646_surge_N"), 1.5 * 0.5 * rho_s * 2.0 * b * hu2, 1e-9);
  const double japan = rho * g * b * (3 * h2 * height - 0.5 * height * height);
  EXPECT_NEAR(m.at("code_japan_a3_N"), japan, 1e-9 * japan);
  EXPECT_NEAR(m.at("fx_max_to_code_japan_a3"), m.at("fx_max") / japan, 1e-12);
  EXPECT_NEAR(japan / (rho * g * h2 * m.at("a_front_m2")), 3 - height / (2 * h2), 1e-9);
  // Overtopped, the whole closed volume is below the surface.
  EXPECT_NEAR(m.at("code_asce7_buoyancy_N"), rho_s * g * m.at("capacity_m3"),
              1e-4 * rho_s * g * m.at("capacity_m3"));
  // A scene without a stated scale reports model values only.
  for (const auto& [name, value] : m) EXPECT_NE(name.rfind("full_", 0), 0u) << name;
  EXPECT_EQ(m.count("scale_lambda"), 0u);
  std::printf(
      "quick rectangle: fx_max %.2f N; ASCE 7 drag %.2f N (ratio %.2f), bore %.2f N; "
      "FEMA P-646 surge %.2f N; Japan a = 3 %.2f N (ratio %.2f)\n",
      m.at("fx_max"), m.at("code_asce7_drag_N"), m.at("fx_max_to_code_asce7_drag"),
      m.at("code_asce7_bore_N"), m.at("code_fema_p646_surge_N"), japan,
      m.at("fx_max_to_code_japan_a3"));
}

}  // namespace
}  // namespace shelter
