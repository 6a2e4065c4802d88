// A design tsunami's column calibrated from runs of the scene (study/tsunami_calibration.h):
// the search on a test double of the bore, the store keeping each target once, and real runs of
// the quick rectangle reaching two targets within 5%.
#include "study/tsunami_calibration.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "run/simulation.h"
#include "scene/design_tsunami.h"
#include "scene/scene_error.h"
#include "store/calibration_store.h"
#include "store/study_calibration.h"
#include "study/study_resolution.h"
#include "support/cli_store_support.h"
#include "support/test_support.h"

namespace shelter {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json quick_with_tsunami(double depth, double speed) {
  json doc = test::scene_json("paper_rect_fixed_quick");
  doc["scale"] = {{"lambda", 50}};
  doc["tsunami"] = {{"depth_m", depth}, {"speed_mps", speed}};
  return doc;
}

double toe_x(const Scene& s) {
  for (const auto& p : s.probes)
    if (p.name == "toe") return p.at[0];
  return NAN;
}

/// Test double of the solver: the toe gauge reads Ritter's flow of the scene's first column at a
/// window 0.45 s after release, with 12% less depth and 8% more speed than Ritter's (as a
/// bed's friction and the front's shape would), and no water at all once the gate is further
/// than 1 m upstream of the gauge.
struct RitterBoreDouble {
  int calls = 0;
  RunResult operator()(const Scene& s) {
    ++calls;
    const WaterColumn& c = s.fluid.columns.front();
    const RitterColumn col{c.max[2] - c.min[2], c.max[0]};
    const auto flow = ritter_flow(col, toe_x(s), 0.45, s.fluid.gravity);
    const bool reaches = toe_x(s) - col.gate_x < 1.0;
    RunResult r;
    r.metrics["h2"] = reaches ? 0.88 * flow[0] : 0.0;
    r.metrics["u2"] = reaches ? 1.08 * flow[1] : 0.0;
    r.metrics["impact_start_s"] = 0.5;
    r.wall_s = 1;
    return r;
  }
};

bool on_lattice(double v, double dp) {
  return std::fabs(v / dp - std::round(v / dp)) < 1e-9;
}

TEST(TsunamiCalibration, TheSearchCorrectsRittersColumnOnTheLatticeUntilTheGaugeReadsTheTarget) {
  RitterBoreDouble bore;
  const json doc = quick_with_tsunami(4.0, 7.0);  // h2* 0.08 m, u2* 0.990 m/s at 1:50
  const TsunamiCalibration c = calibrate_tsunami(doc, std::ref(bore));
  ASSERT_TRUE(c.reached) << c.note;
  EXPECT_EQ(bore.calls, static_cast<int>(c.runs.size()));
  EXPECT_LE(c.runs.size(), 4u);
  EXPECT_NEAR(c.h2_target, 0.08, 1e-12);
  EXPECT_NEAR(c.u2_target, 7.0 / std::sqrt(50.0), 1e-12);
  const CalibrationRun& best = c.closest();
  EXPECT_LE(best.worst_error(c.h2_target, c.u2_target), 0.05);
  EXPECT_EQ(c.best, static_cast<int>(c.runs.size()) - 1);  // it stops at the first one within
  for (const auto& r : c.runs) {  // whole particle layers and columns of the 0.025 m lattice
    EXPECT_TRUE(on_lattice(r.height_m, 0.025)) << r.height_m;
    EXPECT_TRUE(on_lattice(r.gate_x_m, 0.025)) << r.gate_x_m;
  }
  // The first run is Ritter's own first guess: 0.194 m is 8 layers, the scene's gate.
  EXPECT_NEAR(c.runs[0].height_m, 0.2, 1e-12);
  EXPECT_NEAR(c.runs[0].gate_x_m, 0.8, 1e-12);
  // The calibrated scene runs the closest column, and reads as a scene.
  const Scene s = parse_scene(calibrated_scene(doc, c));
  EXPECT_NEAR(s.fluid.columns[0].max[2], best.height_m, 1e-12);
  EXPECT_NEAR(s.fluid.columns[0].max[0], best.gate_x_m, 1e-12);
  // Stored and read back, the same calibration.
  const TsunamiCalibration back = calibration_from_json(calibration_to_json(c));
  EXPECT_EQ(back.key, c.key);
  EXPECT_EQ(back.best, c.best);
  ASSERT_EQ(back.runs.size(), c.runs.size());
  EXPECT_DOUBLE_EQ(back.runs.back().u2, c.runs.back().u2);
}

TEST(TsunamiCalibration, ATargetTheChannelCannotMakeIsRefusedWithItsClosestRun) {
  RitterBoreDouble bore;
  // 10.5 m at 0.707 m/s at 1:50: h2* 0.21 m, u2* 0.1 m/s, F = 0.07. Ritter's first guess is a
  // 0.2249 m column, under the 0.2286 m top, but the double reads 12% under Ritter's depth: the
  // deepest column the channel holds, 9 layers of 0.025 m, reads at most 0.198 m (-5.7%).
  const json doc = quick_with_tsunami(10.5, 0.707);
  const TsunamiCalibration c = calibrate_tsunami(doc, std::ref(bore));
  EXPECT_FALSE(c.reached);
  EXPECT_NE(c.note.find("a column taller than the domain: the channel cannot make it"),
            std::string::npos)
      << c.note;
  for (const auto& r : c.runs) EXPECT_LE(r.height_m, 0.225 + 1e-12);
  try {
    reached_scene(doc, c);
    ADD_FAILURE() << "an unreached calibration must be refused";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].path, "/tsunami");
    EXPECT_NE(e.problems()[0].message.find("the closest of"), std::string::npos);
  }
}

TEST(TsunamiCalibration, TheStoreCalibratesATargetOnceAndItsKeyIgnoresTheColumnItFound) {
  const fs::path db =
      fs::temp_directory_path() / ("shelter_calibration_" + std::to_string(::getpid()) + ".sqlite");
  fs::remove(db);
  const json doc = quick_with_tsunami(4.0, 7.0);
  RitterBoreDouble bore;
  bool reused = true;
  TsunamiCalibration first;
  {
    StudyStore store(db.string());
    first = calibration_for(store, doc, std::ref(bore), &reused);
  }
  EXPECT_FALSE(reused);
  const int ran = bore.calls;
  EXPECT_GT(ran, 0);
  {
    StudyStore store(db.string());  // a new process would open the file again
    const TsunamiCalibration again = calibration_for(store, doc, std::ref(bore), &reused);
    EXPECT_TRUE(reused);
    EXPECT_EQ(bore.calls, ran);  // nothing ran
    EXPECT_EQ(again.key, first.key);
    EXPECT_EQ(again.best, first.best);
    EXPECT_DOUBLE_EQ(again.closest().h2, first.closest().h2);
    // Another target is calibrated afresh.
    calibration_for(store, quick_with_tsunami(3.0, 8.0), std::ref(bore), &reused);
    EXPECT_FALSE(reused);
    EXPECT_GT(bore.calls, ran);
  }
  EXPECT_EQ(calibration_key(calibrated_scene(doc, first)), first.key);
  json finer = doc;
  finer["resolution"]["dp"] = 0.02;
  EXPECT_NE(calibration_key(finer), first.key);
  fs::remove(db);
}

// A study's document carries its base's calibrated column in its overrides (the study's, or the
// variant's whose base asks for a tsunami), so that its hash and every resume hold it; a study
// that varies the bore it calibrates once is refused at the variable's path.
TEST(TsunamiCalibration, AStudyDocumentCarriesItsBasesColumnInItsOverrides) {
  const fs::path db = fs::temp_directory_path() /
                      ("shelter_study_calibration_" + std::to_string(::getpid()) + ".sqlite");
  fs::remove(db);
  StudyStore opened(db.string());
  const StoreOpener store = [&]() -> StudyStore& { return opened; };
  RitterBoreDouble bore;
  const SceneLoader load = [](const std::string& name) { return test::scene_json(name); };
  const json tsunami = {{"depth_m", 4.0}, {"speed_mps", 7.0}};
  json sweep = {
      {"kind", "sweep"},
      {"name", "variants"},
      {"base_scene", "paper_rect_fixed_quick"},
      {"grid", {{"/fluid/artificial_viscosity", {0.02}}}},
      {"variants",
       {{{"name", "design_tsunami"}, {"overrides", {{"/scale/lambda", 50}, {"/tsunami", tsunami}}}},
        {{"name", "seed_bore"}}}}};
  const auto done = calibrate_study_document(sweep, load, store, std::ref(bore));
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].where, "design_tsunami");
  EXPECT_FALSE(done[0].reused);
  const json& column = sweep["variants"][0]["overrides"]["/tsunami/column"];
  EXPECT_DOUBLE_EQ(column["height_m"].get<double>(), done[0].calibration.closest().height_m);
  EXPECT_FALSE(sweep["variants"][1].contains("overrides"));
  const ResolvedStudy resolved = resolve_study(parse_study_spec(sweep), load);
  EXPECT_NEAR(resolved.points[0].parsed.fluid.columns[0].max[0],
              done[0].calibration.closest().gate_x_m, 1e-12);

  json optimize = test::tiny_optimize_study(
      "bore", {{"/shelter/hull/bow/length", {{"min", 0.0}, {"max", 0.2}}}});
  optimize["base_scene"] = "paper_rect_fixed_quick";
  optimize["overrides"] = {{"/scale/lambda", 50}, {"/tsunami", tsunami}};
  const int calls = bore.calls;
  const auto again = calibrate_study_document(optimize, load, store, std::ref(bore));
  ASSERT_EQ(again.size(), 1u);
  EXPECT_TRUE(again[0].reused);  // the same base scene, target and dp: the stored calibration
  EXPECT_EQ(bore.calls, calls);
  EXPECT_EQ(optimize["overrides"]["/tsunami/column"], column);

  json varied =
      test::tiny_optimize_study("range", {{"/tsunami/speed_mps", {{"min", 6.0}, {"max", 8.0}}}});
  varied["base_scene"] = "paper_rect_fixed_quick";
  varied["overrides"] = {{"/scale/lambda", 50}, {"/tsunami", tsunami}};
  try {
    calibrate_study_document(varied, load, store, std::ref(bore));
    ADD_FAILURE() << "a study over the tsunami it calibrates once must be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().at(0).path, "/variables/~1tsunami~1speed_mps");
  }
  fs::remove(db);
}

// Real runs of the quick rectangle (dp 0.025 m) at 1:50: a bore shallower and faster than the
// preset's own, and one shallower and faster still (F = 1.12 and 1.47).
TEST(TsunamiCalibration, RunsOfTheQuickRectangleReachTwoTargetsWithinFivePercent) {
  const BoreRunner run = [](const Scene& s) {
    RunOptions opt;
    opt.threads = 2;
    return run_scene(s, opt);
  };
  for (const auto& [depth, speed] : {std::pair{4.0, 7.0}, std::pair{3.0, 8.0}}) {
    const TsunamiCalibration c = calibrate_tsunami(quick_with_tsunami(depth, speed), run);
    ASSERT_TRUE(c.reached) << depth << " m at " << speed << " m/s: " << c.note;
    const CalibrationRun& r = c.closest();
    EXPECT_LE(std::fabs(r.h2 / c.h2_target - 1), 0.05);
    EXPECT_LE(std::fabs(r.u2 / c.u2_target - 1), 0.05);
    EXPECT_GT(c.runs.size(), 1u);  // the first guess was not within: the search did the work
    std::printf(
        "%.1f m at %.1f m/s: %zu runs, column %.3f m, gate %.3f m: h2 %+.1f%%, u2 %+.1f%%\n", depth,
        speed, c.runs.size(), r.height_m, r.gate_x_m, 100 * (r.h2 / c.h2_target - 1),
        100 * (r.u2 / c.u2_target - 1));
  }
}

}  // namespace
}  // namespace shelter
