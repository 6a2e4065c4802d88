// One solid sub-step of the mooring lines (bonds, sweep-and-prune contacts, hull and floor
// contact, integration), for the seed's four- and six-point layouts and longer lines: what a
// moored scene adds to each fluid step is this cost times the sub-steps per fluid step
// (the `solid_substeps` metric over `steps`).
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/line_system.h"
#include "scene/hull_geometry.h"

namespace {

void BM_MooringSubstep(benchmark::State& state) {
  using namespace shelter;
  const int lines = static_cast<int>(state.range(0)), elements = static_cast<int>(state.range(1));
  Hull hull;  // the seed's rectangular shelter, resting on the floor
  const HullGeometry geometry(hull);
  LineProperties p;
  p.floor_z = 0.0;
  LineSystem s(p);
  std::vector<Eigen::Vector3d> fairleads;
  const double c = std::sqrt(0.5), r = p.radius;
  for (int l = 0; l < lines; ++l) {
    const double sx = l < 4 ? (l < 2 ? -1 : 1) : 0, sy = l % 2 == 0 ? -1 : 1;
    const Eigen::Vector3d f(sx * 0.5 * hull.length, sy * 0.5 * hull.breadth, r);
    const Eigen::Vector3d dir =
        l < 4 ? Eigen::Vector3d(sx * c, sy * c, 0) : Eigen::Vector3d(0, sy, 0);
    std::vector<Eigen::Vector3d> centres;
    for (int k = 0; k < elements; ++k)
      centres.push_back(f + dir * 0.2 * (1.0 - static_cast<double>(k) / (elements - 1)));
    s.add_line(centres, 0.2, ElementRole::Anchor, ElementRole::Fairlead);
    fairleads.push_back(f);
  }
  HullFrame frame;
  frame.geometry = &geometry;
  frame.cog = geometry.centroid();
  frame.velocity = Eigen::Vector3d(0.01, 0, 0.005);  // drifting, so the lines work
  const double dt = 0.2 / s.max_frequency();
  const Eigen::Vector3d g(0, 0, -9.81);
  for (auto _ : state) {
    frame.origin += dt * frame.velocity;
    frame.cog += dt * frame.velocity;
    s.attach(frame, fairleads);
    benchmark::DoNotOptimize(s.step(dt, g, frame));
  }
  state.counters["elements"] = static_cast<double>(s.x.size());
  state.counters["element_steps_per_s"] = benchmark::Counter(
      static_cast<double>(s.x.size()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["substeps_per_fluid_ms"] = 1e-3 / dt;
}

}  // namespace

BENCHMARK(BM_MooringSubstep)
    ->Args({4, 20})
    ->Args({6, 20})
    ->Args({6, 40})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
