// One full WCSPH time step of the 3D dam break at about 100k and 300k particles (fluid + wall),
// 1 and 2 threads, in double and in single precision: particle-steps/s,
// particle-neighbour interactions/s and bytes per particle. Both precisions run back to back
// in the same process, and the single/double speed-up of each size and thread count is
// printed at the end: a ratio measured in one run, since the machine is shared and noisy.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "run/simulation.h"
#include "scene/scene_json.h"

namespace shelter {
namespace {

/// The benchmark scene at spacing dp (the column and tank as in bench_dambreak_3d.json).
Scene bench_scene(double dp, const char* precision) {
  nlohmann::json doc = read_json_file(std::string(SHELTER_SCENES_DIR) + "/bench_dambreak_3d.json");
  apply_overrides(
      doc, {{"/resolution/dp", dp}, {"/time/end", 10.0}, {"/resolution/precision", precision}});
  return parse_scene(doc);
}

/// Fluid-fluid and fluid-wall pairs within 2h, per step.
double interactions(const SimState& st) {
  double n = 0;
  for (const auto& x : st.fluid.pos) {
    st.fluid_grid.for_each_near(x, st.kernel.support(), st.fluid.pos,
                                [&](std::uint32_t, const Eigen::Vector3d&, double) { n += 1; });
    st.wall_grid.for_each_near(x, st.kernel.support(), st.wall.pos,
                               [&](std::uint32_t, const Eigen::Vector3d&, double) { n += 1; });
  }
  return n - st.fluid.size();  // not the particle itself
}

/// Args: size (50 or 200), threads, precision (0 double, 1 single).
void BM_WcsphStep(benchmark::State& bs) {
  // dp = 0.0125 m gives ~41k fluid + ~62k wall particles; 0.0079 m ~163k fluid + ~152k wall.
  const double dp = bs.range(0) == 50 ? 0.0125 : 0.0079;
  const Scene scene = bench_scene(dp, bs.range(2) ? "single" : "double");
  RunOptions opt;
  opt.threads = static_cast<int>(bs.range(1));
  Simulation sim(scene, opt);
  for (int i = 0; i < 3; ++i) sim.step();  // warm up, let the first transients pass
  const double pairs = interactions(sim.state());
  const double particles = static_cast<double>(sim.state().fluid.size() + sim.state().wall.size());
  for (auto _ : bs) sim.step();
  const RunResult r = sim.finish();
  bs.SetLabel(r.pair_loop);
  bs.counters["fluid"] = static_cast<double>(r.particles.fluid);
  bs.counters["wall"] = static_cast<double>(r.particles.wall);
  bs.counters["particle_steps_per_s"] =
      benchmark::Counter(particles, benchmark::Counter::kIsIterationInvariantRate);
  bs.counters["fluid_steps_per_s"] = benchmark::Counter(
      static_cast<double>(r.particles.fluid), benchmark::Counter::kIsIterationInvariantRate);
  bs.counters["interactions_per_s"] =
      benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  bs.counters["neighbours_per_fluid"] = pairs / static_cast<double>(r.particles.fluid);
  bs.counters["bytes_per_particle"] = r.bytes_per_particle;
}

BENCHMARK(BM_WcsphStep)
    ->ComputeStatistics("min",
                        [](const std::vector<double>& v) {
                          return *std::min_element(v.begin(), v.end());
                        })
    ->ArgNames({"size", "threads", "single"})
    ->ArgsProduct({{50, 200}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    // The same 30 steps (4 to 33) for both precisions: with a minimum time instead, the faster
    // path would run further into the dam break, where the flow is wider and a step costlier.
    ->Iterations(30)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

/// The console reporter, keeping each run's time per step to print the ratios afterwards.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      const auto& a = r.run_name.args;  // "size:50/threads:1/single:0"
      int size = 0, threads = 0, single = 0;
      // The fastest of the repetitions: the one least disturbed by the rest of the machine.
      if (r.aggregate_name == "min" &&
          std::sscanf(a.c_str(), "size:%d/threads:%d/single:%d", &size, &threads, &single) == 3)
        seconds_[{size, threads}][single] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  /// Prints single against double for every size and thread count measured in this run.
  void print_ratios() const {
    std::printf("\nsingle / double precision, same run (speed-up of one step):\n");
    for (const auto& [key, t] : seconds_)
      if (t.count(0) && t.count(1))
        std::printf("  size %d, %d thread(s): %.2f ms -> %.2f ms, %.2fx\n", std::get<0>(key),
                    std::get<1>(key), t.at(0), t.at(1), t.at(0) / t.at(1));
  }

 private:
  std::map<std::tuple<int, int>, std::map<int, double>> seconds_;
};

}  // namespace
}  // namespace shelter

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  shelter::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
