// One full WCSPH time step of the 3D dam break at about 100k and 300k particles (fluid + wall),
// 1 and 2 threads, in double precision and in single precision under every build of the float
// passes this CPU runs (the SIMD copies of core/pair_loop_simd.cpp, the portable one, and the
// hand-written AVX-512 one of before them): particle-steps/s, particle-neighbour interactions/s
// and bytes per particle. All run back to back in the same process, and the ratios of each size
// and thread count are printed at the end: measured in one run, since the machine is shared and
// noisy. A build run later in the same process can come out faster on the large size (1.5x seen
// on 2026-12-22, docs/performance.md): to compare two builds closely, run them in separate
// processes that alternate (--benchmark_filter='size:200/threads:2/build:N/').
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "core/float_passes.h"
#include "run/simulation.h"
#include "scene/scene_json.h"

namespace shelter {
namespace {

/// The builds measured: "double", then every float build by name.
std::vector<std::string> build_names() {
  std::vector<std::string> out{"double"};
  for (const FloatBuild& b : float_builds()) out.push_back(b.name);
  return out;
}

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

/// Args: size (50 or 200), threads, build (an index into build_names(): 0 double).
void BM_WcsphStep(benchmark::State& bs) {
  // dp = 0.0125 m gives ~41k fluid + ~62k wall particles; 0.0079 m ~163k fluid + ~152k wall.
  const double dp = bs.range(0) == 50 ? 0.0125 : 0.0079;
  const std::string build = build_names().at(static_cast<std::size_t>(bs.range(2)));
  const Scene scene = bench_scene(dp, build == "double" ? "double" : "single");
  RunOptions opt;
  opt.threads = static_cast<int>(bs.range(1));
  if (build != "double") opt.float_build = build;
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

/// Registers the step for every size, thread count and build.
void register_benchmarks() {
  auto* b = benchmark::RegisterBenchmark("BM_WcsphStep", BM_WcsphStep);
  // Every build of one size and thread count back to back, so that the host's drift over
  // minutes falls between configurations rather than between the builds compared.
  for (int size : {50, 200})
    for (int threads : {1, 2})
      for (std::size_t i = 0; i < build_names().size(); ++i)
        b->Args({size, threads, static_cast<std::int64_t>(i)});
  b->ComputeStatistics(
       "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); })
      ->ArgNames({"size", "threads", "build"})
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      // The same 30 steps (4 to 33) for every build: with a minimum time instead, the faster
      // path would run further into the dam break, where the flow is wider and a step costlier.
      ->Iterations(30)
      ->Repetitions(3)
      ->ReportAggregatesOnly(true);
}

/// The console reporter, keeping each run's time per step to print the ratios afterwards.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      const auto& a = r.run_name.args;  // "size:50/threads:1/build:0"
      int size = 0, threads = 0, build = 0;
      // The fastest of the repetitions: the one least disturbed by the rest of the machine.
      if (r.aggregate_name == "min" &&
          std::sscanf(a.c_str(), "size:%d/threads:%d/build:%d", &size, &threads, &build) == 3)
        seconds_[{size, threads}][build_names().at(static_cast<std::size_t>(build))] =
            r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  /// Prints, for every size and thread count measured in this run, each build's step time and
  /// its speed-up over double, and the ratios between float builds: AVX2 against AVX-512, the
  /// hand-written AVX-512 against Highway's, the portable against AVX2.
  void print_ratios() const {
    std::printf("\nbuilds of one step, same run (speed-up over double):\n");
    for (const auto& [key, t] : seconds_) {
      std::printf("  size %d, %d thread(s):\n", std::get<0>(key), std::get<1>(key));
      for (const auto& [name, ms] : t)
        std::printf("    %-26s %9.2f ms  %5.2fx\n", name.c_str(), ms,
                    t.count("double") ? t.at("double") / ms : 0.0);
      auto ratio = [&](const char* slow, const char* fast) {
        if (t.count(slow) && t.count(fast))
          std::printf("    %s / %s: %.2f\n", slow, fast, t.at(slow) / t.at(fast));
      };
      ratio("single-avx2", "single-avx512");
      ratio("single-avx512-intrinsics", "single-avx512");
      ratio("single-portable", "single-avx2");
    }
  }

 private:
  std::map<std::tuple<int, int>, std::map<std::string, double>> seconds_;
};

}  // namespace
}  // namespace shelter

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  shelter::register_benchmarks();
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  shelter::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
