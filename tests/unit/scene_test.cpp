// Scene parsing: defaults, overrides, hashing, and every rejection naming its JSON path.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scene/scene_json.h"

namespace shelter {
namespace {

using nlohmann::json;

json minimal_scene() {
  return json::parse(R"({
    "domain": { "min": [0, 0, 0], "max": [0.4, 0.1, 0.2], "walls": ["x-", "x+", "y-", "y+", "z-"] },
    "fluid": { "columns": [ { "min": [0, 0, 0], "max": [0.1, 0.1, 0.1] } ] },
    "resolution": { "dp": 0.01 },
    "time": { "end": 0.1 }
  })");
}

/// The problems of parsing `doc` (empty when it parses).
std::vector<InputProblem> problems_of(const json& doc, SceneLimits limits = {}) {
  try {
    parse_scene(doc, limits);
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

bool has_problem(const std::vector<InputProblem>& ps, const std::string& path,
                 const std::string& words) {
  for (const auto& p : ps)
    if (p.path == path && p.message.find(words) != std::string::npos) return true;
  return false;
}

std::string dump(const std::vector<InputProblem>& ps) {
  std::string s;
  for (const auto& p : ps) s += p.path + ": " + p.message + "\n";
  return s;
}

TEST(Scene, MinimalSceneGetsDefaults) {
  const Scene s = parse_scene(minimal_scene());
  EXPECT_DOUBLE_EQ(s.fluid.density, 1000.0);
  EXPECT_DOUBLE_EQ(s.resolution.h_over_dp, 1.3);
  EXPECT_DOUBLE_EQ(s.resolution.cfl, 0.2);
  EXPECT_EQ(s.fluid.scheme, "wcsph");
  EXPECT_EQ(s.domain.walls.size(), 5u);
  EXPECT_EQ(s.hash.size(), 64u);
}

TEST(Scene, RejectsUnknownKeysWithTheirPath) {
  json d = minimal_scene();
  d["fluid"]["densty"] = 1000;
  d["colour"] = "blue";
  const auto ps = problems_of(d);
  EXPECT_TRUE(has_problem(ps, "/fluid/densty", "unknown key")) << dump(ps);
  EXPECT_TRUE(has_problem(ps, "/colour", "unknown key")) << dump(ps);
}

TEST(Scene, RejectsWrongTypes) {
  json d = minimal_scene();
  d["resolution"]["dp"] = "fine";
  d["domain"]["walls"] = "all";
  const auto ps = problems_of(d);
  EXPECT_TRUE(has_problem(ps, "/resolution/dp", "must be a number")) << dump(ps);
  EXPECT_TRUE(has_problem(ps, "/domain/walls", "must be an array")) << dump(ps);
}

TEST(Scene, RejectsZeroAndNegativeSizes) {
  json d = minimal_scene();
  d["domain"]["max"][1] = 0.0;
  EXPECT_TRUE(has_problem(problems_of(d), "/domain/max/1", "must be >")) << dump(problems_of(d));
  d = minimal_scene();
  d["resolution"]["dp"] = -0.01;
  EXPECT_TRUE(has_problem(problems_of(d), "/resolution/dp", "must be > 0"));
  d = minimal_scene();
  d["fluid"]["columns"][0]["max"][2] = 0.0;
  EXPECT_TRUE(has_problem(problems_of(d), "/fluid/columns/0/max/2", "must be > min"));
  d = minimal_scene();
  d["time"]["end"] = 0;
  EXPECT_TRUE(has_problem(problems_of(d), "/time/end", "must be > 0"));
}

TEST(Scene, RejectsColumnOutsideDomain) {
  json d = minimal_scene();
  d["fluid"]["columns"][0]["max"] = {0.5, 0.1, 0.1};
  EXPECT_TRUE(has_problem(problems_of(d), "/fluid/columns/0", "outside the domain"));
}

TEST(Scene, RejectsDpLargerThanDomain) {
  json d = minimal_scene();
  d["resolution"]["dp"] = 0.15;
  EXPECT_TRUE(has_problem(problems_of(d), "/resolution/dp", "larger than the domain"))
      << dump(problems_of(d));
}

TEST(Scene, RejectsSmoothingRatioAndCflOutOfRange) {
  json d = minimal_scene();
  d["resolution"]["h_over_dp"] = 0.9;
  EXPECT_TRUE(has_problem(problems_of(d), "/resolution/h_over_dp", "[1, 3]"));
  d["resolution"]["h_over_dp"] = 3.5;
  EXPECT_TRUE(has_problem(problems_of(d), "/resolution/h_over_dp", "[1, 3]"));
  d = minimal_scene();
  d["resolution"]["cfl"] = 0.0;
  EXPECT_TRUE(has_problem(problems_of(d), "/resolution/cfl", "(0, 0.5]"));
  d["resolution"]["cfl"] = 0.6;
  EXPECT_TRUE(has_problem(problems_of(d), "/resolution/cfl", "(0, 0.5]"));
  d["resolution"]["cfl"] = 0.5;
  EXPECT_TRUE(problems_of(d).empty());
}

TEST(Scene, RejectsScenesOverTheParticleCap) {
  json d = minimal_scene();
  d["resolution"]["dp"] = 0.001;  // about 1e6 fluid particles
  EXPECT_TRUE(has_problem(problems_of(d, SceneLimits{5.0e5}), "/resolution/dp", "over the cap"));
  EXPECT_TRUE(problems_of(d, SceneLimits{5.0e6}).empty()) << dump(problems_of(d));
  d["resolution"]["dp"] = 0.0005;  // about 8e6: over the default cap
  EXPECT_TRUE(has_problem(problems_of(d), "/resolution/dp", "over the cap"));
}

TEST(Scene, ReportsEveryProblemAtOnce) {
  json d = minimal_scene();
  d["resolution"]["cfl"] = 2;
  d["fluid"]["density"] = -1;
  d["probes"] = json::array({{{"name", "g1"}, {"kind", "thermometer"}, {"at", {0.1, 0.05, 0.05}}}});
  const auto ps = problems_of(d);
  EXPECT_TRUE(has_problem(ps, "/resolution/cfl", "must be in"));
  EXPECT_TRUE(has_problem(ps, "/fluid/density", "must be > 0"));
  EXPECT_TRUE(has_problem(ps, "/probes/0/kind", "must be one of"));
}

TEST(Scene, IsphRunsInDoubleAndShiftsByDefault) {
  json d = minimal_scene();
  d["fluid"]["scheme"] = "isph";
  const Scene s = parse_scene(d);
  EXPECT_EQ(s.fluid.scheme, "isph");
  EXPECT_EQ(s.resolution.precision, "double");  // the default "single" is wcsph's
  EXPECT_TRUE(s.fluid.shifting);
  EXPECT_EQ(scene_to_json(s)["fluid"]["shifting"], true);
  d["fluid"]["shifting"] = false;
  EXPECT_FALSE(parse_scene(d).fluid.shifting);
  // A wcsph scene does not shift unless asked, and its resolved form (and hash) has no key.
  json w = minimal_scene();
  EXPECT_FALSE(parse_scene(w).fluid.shifting);
  EXPECT_FALSE(scene_to_json(parse_scene(w))["fluid"].contains("shifting"));
  w["fluid"]["shifting"] = true;
  EXPECT_TRUE(parse_scene(w).fluid.shifting);
}

TEST(Scene, RefusesIsphInSinglePrecisionAndUnknownSchemes) {
  json d = minimal_scene();
  d["fluid"]["scheme"] = "isph";
  d["resolution"]["precision"] = "single";
  EXPECT_TRUE(has_problem(problems_of(d), "/resolution/precision", "isph scheme runs in double"));
  json u = minimal_scene();
  u["fluid"]["scheme"] = "mps";
  EXPECT_TRUE(has_problem(problems_of(u), "/fluid/scheme", "must be \"wcsph\" or \"isph\""));
  json b = minimal_scene();
  b["fluid"]["shifting"] = "yes";
  EXPECT_TRUE(has_problem(problems_of(b), "/fluid/shifting", "must be true or false"));
}

// With the hull's velocity an unknown of the Poisson solve, isph takes every support.
TEST(Scene, IsphTakesFreeAndMooredShelters) {
  for (const char* support : {"free", "moored"}) {
    json m = minimal_scene();
    m["fluid"]["scheme"] = "isph";
    m["domain"]["max"] = {0.8, 0.4, 0.2};
    m["shelter"] = {{"hull", {{"length", 0.1}, {"breadth", 0.1}, {"height", 0.05}}},
                    {"position", {0.4, 0.2}},
                    {"support", support},
                    {"mass", 0.2}};
    if (std::string(support) == "moored")
      m["mooring"] = {{"line_length", 0.1}, {"elements_per_line", 10}};
    const auto problems = problems_of(m);
    ASSERT_TRUE(problems.empty()) << support << ": " << dump(problems);
    EXPECT_EQ(parse_scene(m).shelter->support,
              std::string(support) == "free" ? Support::Free : Support::Moored);
  }
}

TEST(Scene, OverridesChangeFieldsAndTheHash) {
  json d = minimal_scene();
  const std::string h0 = parse_scene(d).hash;
  apply_overrides(d, {parse_override("/resolution/dp=0.02"), parse_override("time/end=0.3"),
                      parse_override("/name=renamed")});
  const Scene s = parse_scene(d);
  EXPECT_DOUBLE_EQ(s.resolution.dp, 0.02);
  EXPECT_DOUBLE_EQ(s.time.end, 0.3);
  EXPECT_EQ(s.name, "renamed");
  EXPECT_NE(s.hash, h0);
  // The hash is of the resolved scene: stating a default explicitly does not change it.
  json e = minimal_scene();
  e["resolution"]["cfl"] = 0.2;
  EXPECT_EQ(parse_scene(e).hash, h0);
}

TEST(Scene, MalformedOverrideIsRefused) {
  EXPECT_THROW(parse_override("no-equals-sign"), InputError);
  json d = minimal_scene();
  EXPECT_THROW(apply_overrides(d, {parse_override("/resolution/dp/x=1")}), InputError);
}

TEST(Scene, ResolvedJsonParsesBackToTheSameHash) {
  const Scene s = parse_scene(minimal_scene());
  const Scene t = parse_scene(scene_to_json(s));
  EXPECT_EQ(s.hash, t.hash);
}

}  // namespace
}  // namespace shelter

namespace shelter {
namespace {

nlohmann::json with_shelter() {
  nlohmann::json d = minimal_scene();
  d["shelter"] =
      nlohmann::json::parse(R"({ "hull": { "length": 0.1, "breadth": 0.04, "height": 0.02,
      "bow": { "length": 0.2, "exponent": 2 } }, "position": [0.25, 0.05], "mass": 0.1 })");
  return d;
}

TEST(SceneShelter, ParsesAndAddsTheFrontGauge) {
  const Scene s = parse_scene(with_shelter());
  ASSERT_TRUE(s.shelter.has_value());
  EXPECT_EQ(s.shelter->support, Support::Fixed);
  EXPECT_DOUBLE_EQ(s.shelter->hull.bow.exponent, 2.0);
  ASSERT_FALSE(s.probes.empty());
  EXPECT_EQ(s.probes.back().name, "front");
  EXPECT_EQ(s.probes.back().kind, ProbeKind::Bore);
  EXPECT_LT(s.probes.back().at[0], 0.25 - 0.05);  // upstream of the bow
  EXPECT_EQ(parse_scene(scene_to_json(s)).hash, s.hash);
}

TEST(SceneShelter, RejectsBadHullsAndPlacements) {
  nlohmann::json d = with_shelter();
  d["shelter"]["hull"]["breadth"] = 0;
  EXPECT_TRUE(has_problem(problems_of(d), "/shelter/hull/breadth", "must be > 0"));
  d = with_shelter();
  d["shelter"]["position"] = {0.38, 0.05};
  EXPECT_TRUE(has_problem(problems_of(d), "/shelter/position/0", "outside the domain"));
  d = with_shelter();
  d["shelter"]["hull"]["stern"] = {{"length", 0.9}};
  EXPECT_TRUE(has_problem(problems_of(d), "/shelter/hull/stern/length", "must not exceed 1"));
  d = with_shelter();
  d["shelter"]["support"] = "anchored";
  EXPECT_TRUE(has_problem(problems_of(d), "/shelter/support", "must be"));
  d = with_shelter();
  d["shelter"]["hull"]["plan_rounding"] = 0.5;
  EXPECT_TRUE(has_problem(problems_of(d), "/shelter/hull/plan_rounding", "not available yet"));
  d = with_shelter();
  d["shelter"]["hull"]["keel"] = 1;
  EXPECT_TRUE(has_problem(problems_of(d), "/shelter/hull/keel", "unknown key"));
}

nlohmann::json moored() {
  nlohmann::json d = with_shelter();
  d["shelter"]["support"] = "moored";
  d["mooring"] = {
      {"layout", "corners4"}, {"line_length", 0.04}, {"stiffness", 298}, {"elements_per_line", 8}};
  return d;
}

TEST(SceneMooring, ParsesTheLayoutAndRoundTrips) {
  const Scene s = parse_scene(moored());
  ASSERT_TRUE(s.mooring.has_value());
  EXPECT_EQ(s.shelter->support, Support::Moored);
  EXPECT_EQ(s.mooring->elements_per_line, 8);
  EXPECT_DOUBLE_EQ(s.mooring->diameter, 0.005);  // default: the seed's 5 mm
  EXPECT_FALSE(s.mooring->breaking_strain.has_value());
  EXPECT_EQ(parse_scene(scene_to_json(s)).hash, s.hash);
  nlohmann::json d = moored();
  d["mooring"]["stiffness"] = 300;
  EXPECT_NE(parse_scene(d).hash, s.hash);
  // A fixed shelter keeps a valid mooring section unused: it resolves to the unmoored scene.
  d["shelter"]["support"] = "fixed";
  EXPECT_FALSE(parse_scene(d).mooring.has_value());
  EXPECT_EQ(parse_scene(d).hash, parse_scene(with_shelter()).hash);
  d["mooring"]["stiffness"] = -1;  // but it is still checked
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring/stiffness", "must be > 0"));
}

TEST(SceneMooring, RejectsBadMooringsByPath) {
  nlohmann::json d = moored();
  d.erase("mooring");
  EXPECT_TRUE(
      has_problem(problems_of(d), "/mooring", "required when /shelter/support is \"moored\""));
  d = minimal_scene();
  d["mooring"] = moored()["mooring"];
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring", "needs a shelter"));
  d = moored();
  d["mooring"]["stiffness"] = -1;
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring/stiffness", "must be > 0"));
  d = moored();
  d["mooring"]["layout"] = "corners8";
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring/layout", "must be"));
  d = moored();
  d["mooring"]["elements_per_line"] = 2.5;
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring/elements_per_line", "whole number"));
  d = moored();
  d["mooring"]["elements_per_line"] = 40;  // 2.6 mm apart for 5 mm elements
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring/elements_per_line", "would overlap"));
  d = moored();
  d["mooring"]["breaking_strain"] = 0;
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring/breaking_strain", "must be > 0"));
  d = moored();
  d["mooring"]["material"] = {{"poisson_ratio", 0.5}};
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring/material/poisson_ratio", "[0, 0.5)"));
  d = moored();
  d["mooring"]["line_length"] = 2.0;  // anchors far outside the 0.4 m domain
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring/line_length", "outside the domain"));
  d = moored();
  d["mooring"]["lines"] = nlohmann::json::array();
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring/lines", "only with"));
  d = moored();
  d["mooring"]["layout"] = "explicit";
  d["mooring"]["lines"] = {{{"fairlead", {0, 0, 0.02}}, {"anchor", {0.1, 0.05, 5.0}}},
                           {{"anchor", {0.1, 0.05, 0}}}};
  const auto ps = problems_of(d);
  EXPECT_TRUE(has_problem(ps, "/mooring/lines/1/fairlead", "is required"));
  d["mooring"]["lines"].erase(1);
  EXPECT_TRUE(has_problem(problems_of(d), "/mooring/lines/0/anchor/2", "outside the domain"));
}

}  // namespace
}  // namespace shelter
