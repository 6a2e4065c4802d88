// The wire form shared by MPI ranks and HTTP workers: a trial and an outcome come
// back as they went, NaN as null; a malformed outcome is refused naming its field.
#include "execution/trial_wire.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scene/scene_error.h"

namespace {

using namespace shelter;
using nlohmann::json;

TrialOutcome sample_outcome() {
  TrialOutcome o;
  o.status = TrialState::Unstable;
  o.reason = "particle left the domain at t = 0.31 s";
  o.wall_s = 2.25;
  o.metrics = {{"fx_max", 41.5}, {"pitch_max_deg", std::nan("")}};
  o.series_names = {"t", "fx"};
  o.series = {{0.0, 1.5}, {0.01, std::nan("")}};
  o.summary_json = R"({"status":"unstable"})";
  return o;
}

std::string problem_path(const json& doc) {
  try {
    outcome_from_wire(doc);
  } catch (const InputError& e) {
    return e.problems().at(0).path;
  }
  return "(accepted)";
}

TEST(TrialWire, AnOutcomeComesBackAsItWentWithNanAsNull) {
  const json wire = outcome_to_wire(sample_outcome());
  EXPECT_TRUE(wire["metrics"]["pitch_max_deg"].is_null());
  const TrialOutcome back = outcome_from_wire(json::parse(wire.dump()));
  EXPECT_EQ(back.status, TrialState::Unstable);
  EXPECT_EQ(back.reason, "particle left the domain at t = 0.31 s");
  EXPECT_DOUBLE_EQ(back.wall_s, 2.25);
  EXPECT_DOUBLE_EQ(back.metrics.at("fx_max"), 41.5);
  EXPECT_TRUE(std::isnan(back.metrics.at("pitch_max_deg")));
  ASSERT_EQ(back.series.size(), 2u);
  EXPECT_DOUBLE_EQ(back.series[1][0], 0.01);
  EXPECT_TRUE(std::isnan(back.series[1][1]));
  EXPECT_EQ(json::parse(back.summary_json)["status"], "unstable");
}

TEST(TrialWire, ATrialComesBackAsItWent) {
  ClaimedTrial t;
  t.id = 42;
  t.number = 7;
  t.params = {{"/mooring/stiffness", 298}};
  t.scene = {{"name", "s"}};
  t.scene_hash = "abc";
  const ClaimedTrial back = trial_from_wire(json::parse(trial_to_wire(t).dump()));
  EXPECT_EQ(back.id, 42);
  EXPECT_EQ(back.number, 7);
  EXPECT_EQ(back.params, t.params);
  EXPECT_EQ(back.scene, t.scene);
  EXPECT_EQ(back.scene_hash, "abc");
  json no_scene = trial_to_wire(t);
  no_scene["scene"] = 3;
  EXPECT_THROW(trial_from_wire(no_scene), InputError);
}

TEST(TrialWire, AMalformedOutcomeIsRefusedByItsField) {
  const json good = outcome_to_wire(sample_outcome());
  EXPECT_EQ(problem_path(good), "(accepted)");
  json j = good;
  j["status"] = "cancelled";  // only final statuses may be posted
  EXPECT_EQ(problem_path(j), "/status");
  j = good;
  j["metrics"]["fx_max"] = "big";
  EXPECT_EQ(problem_path(j), "/metrics/fx_max");
  j = good;
  j["series"][1] = json::array({0.02});
  EXPECT_EQ(problem_path(j), "/series/1");
  j = good;
  j.erase("wall_s");
  EXPECT_EQ(problem_path(j), "/wall_s");
  j = good;
  j["wall_s"] = -1;
  EXPECT_EQ(problem_path(j), "/wall_s");
  EXPECT_EQ(problem_path(json::array()), "/");
}

TEST(TrialWire, APruneRuleTravelsWithTheTrialAndIsCheckedByField) {
  ClaimedTrial t;
  t.scene = {{"name", "s"}};
  EXPECT_FALSE(trial_to_wire(t).contains("prune"));  // a sweep's trial carries none
  EXPECT_FALSE(trial_from_wire(trial_to_wire(t)).prune.has_value());
  t.prune = PruneRule{"fx_max", 12.5};
  const ClaimedTrial back = trial_from_wire(json::parse(trial_to_wire(t).dump()));
  ASSERT_TRUE(back.prune.has_value());
  EXPECT_EQ(back.prune->metric, "fx_max");
  EXPECT_DOUBLE_EQ(back.prune->above, 12.5);
  auto path_of = [](const json& doc) {
    try {
      trial_from_wire(doc);
    } catch (const InputError& e) {
      return e.problems().at(0).path;
    }
    return std::string("(accepted)");
  };
  json j = trial_to_wire(t);
  j["prune"]["above"] = "high";
  EXPECT_EQ(path_of(j), "/prune/above");
  j = trial_to_wire(t);
  j["prune"].erase("metric");
  EXPECT_EQ(path_of(j), "/prune/metric");
}

TEST(TrialWire, APrunedOutcomeStandsOnlyForARuleSentAndABoundAboveIt) {
  TrialOutcome pruned;
  pruned.status = TrialState::Pruned;
  pruned.reason = "pruned at t = 0.2 s";
  pruned.metrics = {{"fx_max_so_far", 14.0}};
  ClaimedTrial sweep_trial;  // no rule: a forged or confused runner
  EXPECT_EQ(accepted_remote_outcome(sweep_trial, pruned).status, TrialState::Failed);
  EXPECT_NE(accepted_remote_outcome(sweep_trial, pruned).reason.find("no prune rule"),
            std::string::npos);
  ClaimedTrial search_trial;
  search_trial.prune = PruneRule{"fx_max", 12.5};
  EXPECT_EQ(accepted_remote_outcome(search_trial, pruned).status, TrialState::Pruned);
  search_trial.prune->above = 15.0;  // the bound is not above the threshold
  EXPECT_EQ(accepted_remote_outcome(search_trial, pruned).status, TrialState::Failed);
  EXPECT_EQ(outcome_from_wire(outcome_to_wire(pruned)).status, TrialState::Pruned);
  EXPECT_EQ(accepted_remote_outcome(sweep_trial, sample_outcome()).status, TrialState::Unstable);
}

}  // namespace
