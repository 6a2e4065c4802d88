#pragma once
/// The time-step pipeline: effects built once from the registry, grouped by stage, timed.
#include <memory>
#include <string>
#include <vector>

#include "run/effect_registry.h"
#include "run/run_result.h"

namespace shelter {

/// The effects a scene needs, with per-stage call lists ordered from their declared access
/// (run/effect_order.h).
class Pipeline {
 public:
  /// Asks every registry entry whether it is needed and builds the ones that are.
  explicit Pipeline(const RunContext& context);
  /// The same from the given rows (tests give a made-up registry). A fused effect none of whose
  /// hosts is built is dropped as skipped; throws std::logic_error when the declarations of the
  /// effects built do not close (see order_effects).
  Pipeline(const RunContext& context, const std::vector<EffectEntry>& registry);
  /// Initialises every effect (after particles exist).
  void init(SimState& st);
  /// Runs every effect registered for `stage`, timing each.
  void run(Stage stage, SimState& st);
  /// Calls finish on every effect.
  void finish(SimState& st);
  /// Collects every effect's metrics.
  void add_metrics(const SimState& st, std::map<std::string, double>& metrics) const;
  /// The memory the effects' own storage held (Effect::bytes_held), in bytes.
  std::size_t bytes_held() const;
  /// Names of the effects built, in registry order.
  std::vector<std::string> names() const;
  /// Names of the effects that run in `stage` (kStageInit: every effect's init), in run order.
  std::vector<std::string> order(Stage stage) const;
  /// Timings of the effects built (shares of `loop_s`) and the skipped ones with reasons.
  void report(double loop_s, RunResult& out) const;

 private:
  std::vector<std::unique_ptr<Effect>> effects_;
  std::vector<double> seconds_;
  std::vector<std::string> hosts_;  // per effect: the host whose loop evaluates it, or ""
  std::vector<SkippedEffect> skipped_;
  std::vector<std::vector<std::size_t>> by_stage_;
};

}  // namespace shelter
