// The seed study files (studies/paper_2017_*.study.json) resolved against the real
// presets, as `shelter sweep` resolves them: how many trials each makes, that no scene is made
// twice, and that each trial is the seed case it is meant to be.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "reports/paper_cases.h"
#include "support/paper_store_fixture.h"

namespace {

using shelter::PaperCase;

std::map<std::string, std::vector<PaperCase>> cases_by_study() {
  std::map<std::string, std::vector<PaperCase>> out;
  for (const auto& name : shelter::test::paper_study_names())
    for (const auto& p : shelter::test::resolve_paper_study(name).points) {
      const auto c = shelter::classify_paper_scene(p.scene);
      EXPECT_TRUE(c) << name << " #" << p.number << " is no seed case: " << p.params.dump();
      if (c) out[name].push_back(*c);
    }
  return out;
}

int count(const std::vector<PaperCase>& cs, const std::string& holding, const std::string& line,
          double dp) {
  int n = 0;
  for (const auto& c : cs) n += c.holding == holding && c.line == line && c.dp == dp;
  return n;
}

TEST(PaperStudyFiles, EachFileMakesItsSeedCasesOnce) {
  const auto by = cases_by_study();
  ASSERT_EQ(by.size(), 4u);
  // Three shapes x two bores, fixed, at the seed's dp 0.02 m.
  EXPECT_EQ(by.at("paper_2017_fixed").size(), 6u);
  EXPECT_EQ(count(by.at("paper_2017_fixed"), "fixed", "", 0.02), 6);
  // Three shapes x {4, 6 elastic lines} x two bores.
  EXPECT_EQ(by.at("paper_2017_moored").size(), 12u);
  EXPECT_EQ(count(by.at("paper_2017_moored"), "4-point", "elastic", 0.02), 6);
  EXPECT_EQ(count(by.at("paper_2017_moored"), "6-point", "elastic", 0.02), 6);
  // The rectangular shelter on four wires and four chain-like lines, two bores.
  EXPECT_EQ(by.at("paper_2017_mooring_type").size(), 4u);
  EXPECT_EQ(count(by.at("paper_2017_mooring_type"), "4-point", "wire", 0.02), 2);
  EXPECT_EQ(count(by.at("paper_2017_mooring_type"), "4-point", "chain", 0.02), 2);
  for (const auto& c : by.at("paper_2017_mooring_type")) EXPECT_EQ(c.shape, "rectangular");
  // The three shapes fixed at dp 0.015 m, the taller bore.
  ASSERT_EQ(by.at("paper_2017_fine").size(), 3u);
  EXPECT_EQ(count(by.at("paper_2017_fine"), "fixed", "", 0.015), 3);
  EXPECT_EQ(by.at("paper_2017_fine")[0].shape, "rectangular");
  EXPECT_EQ(by.at("paper_2017_fine")[1].shape, "trapezoid");
  EXPECT_EQ(by.at("paper_2017_fine")[2].shape, "streamline");
  std::set<double> columns;
  for (const auto& [name, cs] : by)
    for (const auto& c : cs) columns.insert(c.column);
  EXPECT_EQ(columns, (std::set<double>{0.1333, 0.2}));
}

TEST(PaperStudyFiles, NoSceneIsMadeTwiceAndFixedSheltersCarryNoMooring) {
  std::map<std::string, std::string> first;  // scene hash -> where it was first made
  int trials = 0;
  for (const auto& name : shelter::test::paper_study_names())
    for (const auto& p : shelter::test::resolve_paper_study(name).points) {
      ++trials;
      const std::string here = name + " #" + std::to_string(p.number);
      const auto [it, fresh] = first.emplace(p.scene_hash, here);
      EXPECT_TRUE(fresh) << here << " repeats the scene of " << it->second;
      if (p.scene["shelter"]["support"] == "fixed")
        EXPECT_FALSE(p.scene.contains("mooring")) << here << ": a fixed shelter keeps its mooring";
      else
        EXPECT_TRUE(p.scene.contains("mooring")) << here;
    }
  EXPECT_EQ(trials, 25);  // 6 fixed, 12 moored, 4 mooring types, 3 fine
}

TEST(PaperStudyFiles, MooringTypesAreTheOnesTheStudyDescribes) {
  for (const auto& p : shelter::test::resolve_paper_study("paper_2017_mooring_type").points) {
    const auto& m = p.scene["mooring"];
    EXPECT_EQ(m["layout"], "corners4");
    EXPECT_DOUBLE_EQ(m["stiffness"].get<double>(), 29800.0);  // 100 x the elastic 298 N/m
    if (m["slack"].get<double>() > 0) {                       // chain-like: slack, heavy
      EXPECT_DOUBLE_EQ(m["slack"].get<double>(), 0.1);
      EXPECT_DOUBLE_EQ(m["material"]["density"].get<double>(), 7850.0);
    } else {
      EXPECT_DOUBLE_EQ(m["material"]["density"].get<double>(), 1150.0);  // the elastic line's
    }
  }
}

TEST(PaperCases, OtherHullsSupportsAndLinesAreNoSeedCase) {
  auto p = shelter::test::resolve_paper_study("paper_2017_moored").points.front();
  ASSERT_TRUE(shelter::classify_paper_scene(p.scene));
  auto scene = p.scene;
  scene["shelter"]["hull"]["bow"]["exponent"] = 1.9;  // rectangular: the exponent is moot
  EXPECT_TRUE(shelter::classify_paper_scene(scene));
  scene["shelter"]["hull"]["bow"]["length"] = 0.1;
  EXPECT_FALSE(shelter::classify_paper_scene(scene)) << "a rectangle with a sloped bow";
  scene = p.scene;
  scene["mooring"]["stiffness"] = 596.0;
  EXPECT_FALSE(shelter::classify_paper_scene(scene)) << "a stiffness sweep point";
  scene = p.scene;
  scene["shelter"]["support"] = "free";
  EXPECT_FALSE(shelter::classify_paper_scene(scene));
}

}  // namespace

namespace {

TEST(PaperStudyFiles, SeedStiffnessSweepIsTheQuickSweepAtTheSeedsResolution) {
  const auto quick = shelter::test::resolve_paper_study("stiffness_sweep");
  const auto seed = shelter::test::resolve_paper_study("stiffness_sweep_seed");
  ASSERT_EQ(seed.points.size(), 10u);
  ASSERT_EQ(quick.points.size(), seed.points.size());
  for (std::size_t i = 0; i < seed.points.size(); ++i) {
    EXPECT_EQ(seed.points[i].params, quick.points[i].params);
    EXPECT_DOUBLE_EQ(seed.points[i].fidelity_dp, 0.02);
    EXPECT_DOUBLE_EQ(seed.points[i].scene["domain"]["max"][1].get<double>(), 1.998);
  }
  const auto c = shelter::classify_paper_scene(seed.points[2].scene);  // 298 N/m, 4 lines
  ASSERT_TRUE(c);
  EXPECT_EQ(c->holding, "4-point");
  EXPECT_EQ(c->shape, "streamline");
}

}  // namespace
