#include "run/simulation.h"

#include <omp.h>

#include <algorithm>

#include "run/prototype_metrics.h"
#include "run/scene_builder.h"
#include "scene/mooring_layout.h"

namespace shelter {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void metrics_from_series(RunResult& r) {
  for (std::size_t c = 1; c < r.series_names.size(); ++c) {
    if (r.series_names[c] != "front_x" || r.series.empty()) continue;
    double mx = -1e300;
    for (const auto& row : r.series) mx = std::max(mx, row[c]);
    r.metrics["front_x_max"] = mx;
    r.metrics["front_x_final"] = r.series.back()[c];
  }
}

}  // namespace

int resolve_threads(int requested) {
  return requested > 0 ? requested : std::max(1, omp_get_num_procs());
}

Simulation::Simulation(const Scene& scene, const RunOptions& options)
    : scene_(scene),
      options_(options),
      context_{scene, options},
      state_(smoothing_length(scene), scene.fluid.density, sound_speed(scene), scene.fluid.gravity),
      pipeline_(context_),
      t_start_(Clock::now()) {
  SimState& st = state_;
  st.threads = resolve_threads(options.threads);
  build_particles(scene, st);
  st.series_names.push_back("t");
  pipeline_.init(st);
  // Forces at t = 0, then the first sample.
  pipeline_.run(kStagePreForce, st);
  pipeline_.run(kStageForce, st);
  st.sample_now = true;
  st.pending_row = {st.t};
  pipeline_.run(kStagePostStep, st);
  st.series.push_back(st.pending_row);
  next_output_ = scene.time.output_every;
  t_loop_ = Clock::now();
}

bool Simulation::done() const {
  return state_.unstable || state_.t >= scene_.time.end - 1e-12;
}

void Simulation::step() {
  SimState& st = state_;
  pipeline_.run(kStageAdvance, st);  // chooses st.dt for this step
  const double dt_used = st.dt;
  dt_min_ = std::min(dt_min_, dt_used);
  dt_max_ = std::max(dt_max_, dt_used);
  pipeline_.run(kStagePreForce, st);
  pipeline_.run(kStageForce, st);
  pipeline_.run(kStageCorrect, st);
  st.t += dt_used;
  ++st.step;
  const double end = scene_.time.end;
  st.sample_now = st.t + 1e-12 >= next_output_ || st.t >= end - 1e-12;
  if (st.sample_now) {
    st.pending_row = {st.t};
    while (next_output_ <= st.t + 1e-12) next_output_ += scene_.time.output_every;
  }
  pipeline_.run(kStagePostStep, st);
  if (st.sample_now && !st.unstable) st.series.push_back(st.pending_row);
}

RunResult Simulation::finish(RunStatus status, const std::string& reason) {
  SimState& st = state_;
  RunResult r;
  r.status = status;
  r.reason = reason;
  r.loop_s = seconds_since(t_loop_);
  pipeline_.finish(st);
  if (st.unstable) {
    r.status = RunStatus::Unstable;
    r.instability = st.unstable;
    r.reason = st.unstable->reason + " (step " + std::to_string(st.unstable->step) +
               ", t = " + std::to_string(st.unstable->time) + " s)";
  }
  pipeline_.report(r.loop_s, r);
  r.scene_hash = scene_.hash;
  r.threads = st.threads;
  r.pair_loop = st.pair_loop;
  r.numerics = st.numerics;
  r.dt_min = dt_max_ > 0 ? dt_min_ : 0;
  r.dt_max = dt_max_;
  r.particles.fluid = st.initial_fluid;
  r.particles.wall = st.wall.size();
  r.particles.body = st.body.size();
  r.particles.mooring = st.mooring_elements;
  r.particles.removed_by_outflow = st.removed_by_outflow;
  r.particles.left_domain = st.left_domain;
  r.particles.leaked = st.leaked;
  r.particles.fluid_final = st.fluid.size();
  r.particles.wall_contact_corrections = st.wall_contact_corrections;
  r.fluid_particle_mass = st.fluid.mass;
  r.steps = st.step;
  r.sim_time = st.t;
  r.sound_speed = scene_.fluid.scheme == "isph" ? 0.0 : st.eos.c0();  // isph has none
  r.smoothing_length = st.kernel.h();
  const double n = static_cast<double>(st.initial_fluid + st.wall.size());
  // Particle fields, the sort buffers (order, cell, scratch vector), the two cell tables, the
  // float copies of single precision, the hull's part of the fluid's acceleration (WCSPH with
  // a hull) and what the effects held (isph's lists and matrix).
  const double bytes = static_cast<double>(st.initial_fluid * FluidParticles::bytes_per_particle() +
                                           st.wall.bytes()) +
                       st.initial_fluid * (4.0 + 4.0 + 24.0) + 2.0 * 4.0 * st.geometry.cells() +
                       static_cast<double>(st.fluid_f32.bytes() + st.wall_f32.bytes()) +
                       static_cast<double>(st.fluid_hull_acc.capacity() * sizeof(double)) +
                       static_cast<double>(pipeline_.bytes_held());
  r.bytes_per_particle = n > 0 ? bytes / n : 0;
  pipeline_.add_metrics(st, r.metrics);
  r.series_names = st.series_names;
  r.series = std::move(st.series);
  metrics_from_series(r);
  // A scene that states the prototype it models reports each figure at that scale too.
  if (scene_.scale) add_prototype_metrics(*scene_.scale, scene_.fluid.density, r.metrics);
  r.wall_s = seconds_since(t_start_);
  return r;
}

RunResult plan_scene(const Scene& scene, const RunOptions& options) {
  RunContext ctx{scene, options};
  Pipeline pipeline(ctx);
  RunResult r;
  pipeline.report(0, r);
  if (scene.mooring)
    r.particles.mooring = mooring_anchorages(scene).size() *
                          static_cast<std::size_t>(scene.mooring->elements_per_line);
  r.scene_hash = scene.hash;
  return r;
}

RunResult run_scene(const Scene& scene, const RunOptions& options, LoopEnd* ended) {
  const auto t0 = Clock::now();
  Simulation sim(scene, options);
  double next_progress = options.progress_every_s;
  auto end = [&](LoopEnd how, RunStatus status, const std::string& reason) {
    if (ended) *ended = how;
    return sim.finish(status, reason);
  };
  while (!sim.done()) {
    sim.step();
    const double wall = seconds_since(t0);
    if (options.on_progress && wall >= next_progress) {
      options.on_progress({sim.state().t, scene.time.end, sim.state().step, wall});
      next_progress = wall + options.progress_every_s;
    }
    if ((options.cancel && options.cancel->load()) ||
        (options.deadline && Clock::now() >= *options.deadline))
      return end(LoopEnd::kCancelled, RunStatus::Cancelled, "cancelled");
    if (wall > scene.time.max_wall_s)
      return end(LoopEnd::kTimeout, RunStatus::Timeout,
                 "wall-time budget of " + std::to_string(scene.time.max_wall_s) +
                     " s spent at t = " + std::to_string(sim.state().t) + " s");
    if (options.stop_after_step)
      if (auto reason = options.stop_after_step(sim.state()))
        return end(LoopEnd::kStopHook, RunStatus::Cancelled, *reason);
  }
  return end(LoopEnd::kEnd, RunStatus::Ok, "");
}

}  // namespace shelter
