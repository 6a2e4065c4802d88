// Made-up effects in a made-up registry: how the pipeline orders, refuses and skips them.
#include <gtest/gtest.h>

#include <stdexcept>

#include "effects/state_fields.h"
#include "run/pipeline.h"
#include "support/test_support.h"

namespace shelter {
namespace {

using namespace field;

/// An effect that only declares.
class Fake : public Effect {
 public:
  Fake(std::string name, std::vector<StageAccess> access, std::vector<std::string> hosts = {})
      : name_(std::move(name)), access_(std::move(access)), hosts_(std::move(hosts)) {}
  std::string name() const override { return name_; }
  std::vector<StageAccess> access() const override { return access_; }
  std::vector<std::string> hosts() const override { return hosts_; }

 private:
  std::string name_;
  std::vector<StageAccess> access_;
  std::vector<std::string> hosts_;
};

Need yes(const RunContext&) {
  return {true, "test"};
}

/// The message of the logic_error the pipeline of these rows throws ("" when none).
std::string refusal(const std::vector<EffectEntry>& rows) {
  const Scene s = test::load_scene("hydrostatic");
  const RunOptions opt;
  try {
    Pipeline p({s, opt}, rows);
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

using Make = std::unique_ptr<Effect> (*)(const RunContext&);

#define EXPECT_HAS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << text

TEST(EffectOrderMadeUp, AReadWithNoWriterIsRefusedNamingEffectStageAndField) {
  const Make reader = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("reader",
                                  std::vector<StageAccess>{{kStageForce, {kBodyForce}, {}, {}}});
  };
  const std::string why = refusal({{"reader", yes, reader}});
  EXPECT_HAS(why, "reader reads body.force in Force");
  const Make adder = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("adder",
                                  std::vector<StageAccess>{{kStageForce, {}, {}, {kFluidP}}});
  };
  EXPECT_HAS(refusal({{"adder", yes, adder}}), "adder adds to fluid.p in Force");
  // Initial state needs no writer.
  const Make initial = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>(
        "initial", std::vector<StageAccess>{{kStageForce, {kFluidPos, kWallP}, {}, {}}});
  };
  EXPECT_EQ(refusal({{"initial", yes, initial}}), "");
}

TEST(EffectOrderMadeUp, TwoWritersOfOneFieldInOneStageAreRefused) {
  const Make a = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("a",
                                  std::vector<StageAccess>{{kStageForce, {}, {kFluidAcc}, {}}});
  };
  const Make b = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("b",
                                  std::vector<StageAccess>{{kStageForce, {}, {kFluidAcc}, {}}});
  };
  EXPECT_HAS(refusal({{"a", yes, a}, {"b", yes, b}}),
             "b writes fluid.acc in Force, which a writes too");
  // In different stages they may.
  const Make c = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("c",
                                  std::vector<StageAccess>{{kStageAdvance, {}, {kFluidAcc}, {}}});
  };
  EXPECT_EQ(refusal({{"a", yes, a}, {"c", yes, c}}), "");
}

TEST(EffectOrderMadeUp, ACycleIsRefused) {
  const Make a = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>(
        "a", std::vector<StageAccess>{{kStagePreForce, {kFluidP}, {kFluidGrid}, {}}});
  };
  const Make b = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>(
        "b", std::vector<StageAccess>{{kStagePreForce, {kFluidGrid}, {kFluidP}, {}}});
  };
  const std::string why = refusal({{"a", yes, a}, {"b", yes, b}});
  EXPECT_HAS(why, "the declarations of stage PreForce form a cycle");
  EXPECT_HAS(why, "a before b (a writes fluid.grid, which b reads)");
  EXPECT_HAS(why, "b before a (b writes fluid.p, which a reads)");
}

TEST(EffectOrderMadeUp, AnAdderListedBeforeItsWriterRunsAfterIt) {
  const Scene s = test::load_scene("hydrostatic");
  const RunOptions opt;
  const Make uplift = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("uplift",
                                  std::vector<StageAccess>{{kStageForce, {}, {}, {kBodyForce}}});
  };
  const Make gauge = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("gauge",
                                  std::vector<StageAccess>{{kStageForce, {kBodyForce}, {}, {}}});
  };
  const Make other = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("other",
                                  std::vector<StageAccess>{{kStageForce, {kFluidPos}, {}, {}}});
  };
  const Make force = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("force",
                                  std::vector<StageAccess>{{kStageForce, {}, {kBodyForce}, {}}});
  };
  const Pipeline p({s, opt}, {{"gauge", yes, gauge},
                              {"uplift", yes, uplift},
                              {"other", yes, other},
                              {"force", yes, force}});
  // Unforced, "other" keeps its row; gauge reads what uplift adds to, which force writes.
  EXPECT_EQ(p.order(kStageForce), (std::vector<std::string>{"other", "force", "uplift", "gauge"}));
  EXPECT_EQ(p.names(), (std::vector<std::string>{"gauge", "uplift", "other", "force"}));
  EXPECT_EQ(p.order(kStageInit), p.names());  // nothing declared for init: row order
}

TEST(EffectOrderMadeUp, SeriesColumnsMustBeNamedInTheOrderTheyAreFilled) {
  // "late" must fill its column after "early" wrote body.force, but names it first.
  const Make late = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>(
        "late", std::vector<StageAccess>{{kStageInit, {}, {}, {kSeriesNames}},
                                         {kStagePostStep, {kBodyForce}, {}, {kSeriesRow}}});
  };
  const Make early = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>(
        "early", std::vector<StageAccess>{{kStageInit, {}, {}, {kSeriesNames}},
                                          {kStagePostStep, {}, {kBodyForce}, {kSeriesRow}}});
  };
  EXPECT_HAS(refusal({{"late", yes, late}, {"early", yes, early}}),
             "the columns would not line up");
}

TEST(EffectOrderMadeUp, AFusedTermWithoutItsHostIsSkippedSayingWhy) {
  const Scene s = test::load_scene("hydrostatic");
  const RunOptions opt;
  const Make visc = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("visc", std::vector<StageAccess>{},
                                  std::vector<std::string>{"pressure_wcsph", "pressure_isph"});
  };
  const Make diffusion = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("diffusion", std::vector<StageAccess>{},
                                  std::vector<std::string>{"pressure_wcsph"});
  };
  const Make isph = [](const RunContext&) -> std::unique_ptr<Effect> {
    return std::make_unique<Fake>("pressure_isph",
                                  std::vector<StageAccess>{{kStageForce, {}, {kFluidAcc}, {}}});
  };
  RunResult r;
  Pipeline({s, opt},
           {{"visc", yes, visc}, {"diffusion", yes, diffusion}, {"pressure_isph", yes, isph}})
      .report(0, r);
  ASSERT_EQ(r.effects_ran.size(), 2u);
  EXPECT_EQ(r.effects_ran[0].name, "visc");
  EXPECT_EQ(r.effects_ran[0].fused_into, "pressure_isph");
  EXPECT_EQ(r.effects_ran[1].fused_into, "");
  ASSERT_EQ(r.effects_skipped.size(), 1u);
  EXPECT_EQ(r.effects_skipped[0].name, "diffusion");
  EXPECT_EQ(r.effects_skipped[0].reason,
            "evaluated inside the loop of pressure_wcsph, which this scene does not build");
  RunResult alone;
  Pipeline({s, opt}, {{"visc", yes, visc}}).report(0, alone);
  EXPECT_TRUE(alone.effects_ran.empty());
  ASSERT_EQ(alone.effects_skipped.size(), 1u);
  EXPECT_EQ(alone.effects_skipped[0].reason,
            "evaluated inside the loop of pressure_wcsph or pressure_isph, none of which this "
            "scene builds");
}

TEST(EffectOrderMadeUp, StagesComeFromAccess) {
  const Fake f("f", {{kStageAdvance, {}, {kDt}, {}},
                     {kStageInit, {}, {}, {kSeriesNames}},
                     {kStagePostStep, {kDt}, {}, {kSeriesRow}}});
  EXPECT_EQ(f.stages(), kStageAdvance | kStagePostStep);
  EXPECT_EQ(Fake("g", {}, {"pressure_wcsph"}).stages(), 0u);
}

}  // namespace
}  // namespace shelter
