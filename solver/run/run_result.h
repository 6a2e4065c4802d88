#pragma once
/// What a run produces, before it is written as summary.json and series.csv.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/sim_state.h"

namespace shelter {

/// How a run ended.
enum class RunStatus { Ok, Unstable, Timeout, Cancelled };

/// Name of a status as it appears in summary.json ("ok", "unstable", ...).
std::string status_name(RunStatus s);

/// Wall time spent in one effect.
struct EffectTiming {
  std::string name;        ///< registry name
  double seconds = 0;      ///< wall seconds in its own stages
  double share = 0;        ///< fraction of the time-step loop
  std::string fused_into;  ///< for pair terms: the effect whose loop evaluates it
};

/// An effect that was not built, and why.
struct SkippedEffect {
  std::string name;    ///< registry name
  std::string reason;  ///< why the scene does not need it
};

/// Particle counts by kind.
struct ParticleCounts {
  std::size_t fluid = 0;                     ///< fluid particles at t = 0
  std::size_t wall = 0;                      ///< boundary particles
  std::size_t body = 0;                      ///< shelter surface particles
  std::size_t mooring = 0;                   ///< mooring line elements
  std::size_t removed_by_outflow = 0;        ///< fluid removed through outflow faces
  std::size_t left_domain = 0;               ///< fluid that left through open faces
  std::size_t leaked = 0;                    ///< fluid that crossed a wall
  std::size_t fluid_final = 0;               ///< fluid particles at the end
  std::size_t wall_contact_corrections = 0;  ///< particle-steps projected out of a wall
};

/// The complete result of one run.
struct RunResult {
  RunStatus status = RunStatus::Ok;            ///< how it ended
  std::string reason;                          ///< why, when not ok
  std::optional<Instability> instability;      ///< step and time of an unstable end
  std::vector<EffectTiming> effects_ran;       ///< the pipeline that ran
  std::vector<SkippedEffect> effects_skipped;  ///< what the scene did not need
  ParticleCounts particles;                    ///< counts by kind
  double fluid_particle_mass = 0;              ///< kg per fluid particle
  long steps = 0;                              ///< time steps taken
  double sim_time = 0;                         ///< simulated time reached (s)
  double wall_s = 0;                           ///< wall time of the whole run (s)
  double loop_s = 0;                           ///< wall time of the time-step loop (s)
  int threads = 1;                             ///< OpenMP threads used
  std::string pair_loop;                       ///< build of the fluid pair loop ("" without fluid)
  double sound_speed = 0;                      ///< c0 used (m/s)
  double smoothing_length = 0;                 ///< h (m)
  double dt_min = 0, dt_max = 0;               ///< range of time steps taken (s)
  double bytes_per_particle =
      0;  ///< particle, grid and the effects' storage / fluid and wall particles
  std::map<std::string, double> numerics;  ///< scheme-specific figures (SimState::numerics)
  std::map<std::string, double> metrics;   ///< named metrics (docs/solver.md)
  std::vector<std::string> series_names;   ///< series columns, "t" first
  std::vector<SeriesRow> series;           ///< sampled rows
  std::string scene_hash;                  ///< sha256 of the resolved scene
};

}  // namespace shelter
