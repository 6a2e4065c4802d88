// The running bound pruning watches: fed a run's series as it grows, RunningMax reads the loads
// through the metrics' own filter, so at the end of an unpruned run its bound is the final
// fx_max and support_max to the last bit, and while the run goes it never passes them.
#include "execution/running_max.h"

#include <gtest/gtest.h>

#include <optional>

#include "execution/guarded_run.h"
#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

/// The quick fixed rectangle, coarse and short: the bore reaches the hull at about 0.3 s.
Scene quick_fixed_rectangle() {
  return test::load_scene("paper_rect_fixed_quick", {"/resolution/dp=0.04", "/time/end=0.45"});
}

TEST(RunningMax, AtTheEndOfAnUnprunedRunItsBoundIsTheFinalMetric) {
  const Scene scene = quick_fixed_rectangle();
  std::optional<RunningMax> fx, support;
  double fx_running = -1e300, support_running = -1e300;
  RunOptions options;
  options.threads = 2;
  options.stop_after_step = [&](const SimState& st) -> std::optional<std::string> {
    if (!fx) fx.emplace("fx_max", st.series_names), support.emplace("support_max", st.series_names);
    fx_running = fx->update(st.series);
    support_running = support->update(st.series);
    return std::nullopt;
  };
  const RunResult r = run_scene(scene, options);
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  ASSERT_TRUE(fx && support);
  const double fx_max = r.metrics.at("fx_max"), support_max = r.metrics.at("support_max");
  ASSERT_GT(fx_max, 1.0);  // the bore has struck the hull
  EXPECT_LE(fx_running, fx_max);
  EXPECT_LE(support_running, support_max);
  EXPECT_EQ(fx->finish(r.series), fx_max);
  EXPECT_EQ(support->finish(r.series), support_max);
}

TEST(RunningMax, APrunedRunStopsOnceItsBoundPassesTheThresholdAndNotAbove) {
  const Scene scene = quick_fixed_rectangle();
  const GuardedRun full = run_guarded(scene, 2, nullptr, std::nullopt, std::nullopt);
  ASSERT_EQ(full.result.status, RunStatus::Ok) << full.result.reason;
  EXPECT_FALSE(full.pruned || full.cancelled);
  const double fx_max = full.result.metrics.at("fx_max");
  const GuardedRun pruned =
      run_guarded(scene, 2, nullptr, std::nullopt, PruneRule{"fx_max", 0.5 * fx_max});
  EXPECT_TRUE(pruned.pruned);
  EXPECT_FALSE(pruned.cancelled);
  EXPECT_EQ(pruned.result.status, RunStatus::Cancelled);
  EXPECT_EQ(pruned.result.reason.rfind("pruned at t = ", 0), 0u) << pruned.result.reason;
  EXPECT_GT(pruned.bound, 0.5 * fx_max);
  EXPECT_LE(pruned.bound, fx_max);  // a value the finished run's metric reaches
  EXPECT_LT(pruned.result.sim_time, full.result.sim_time);
}

}  // namespace
}  // namespace shelter
