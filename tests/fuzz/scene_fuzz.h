#pragma once
/// Fuzzing the scene space: a seeded generator of random valid scenes over
/// the whole space (dp, columns thrown or at rest, still water, obstacles, hull shape, support,
/// mooring layout and stiffness over four decades, CFL up to its cap), a checker that runs one
/// in a child process (a crash or a hang cannot take the fuzzer down with it), and a shrinker
/// that simplifies a failing scene while it still fails.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace shelter::fuzz {

/// A drawn scene and what it took to draw.
struct DrawnScene {
  nlohmann::json scene;  ///< valid: parse_scene accepts it
  int refused = 0;       ///< draws the parser refused before this one (each with a named field)
  std::string first_refusal;  ///< the first refusal's path and message ("" when none)
};

/// Draws scene number `index` of the stream `seed`: the same (seed, index) gives the same scene.
DrawnScene draw_scene(std::uint64_t seed, int index);

/// How one run ended, as the child reported it.
struct FuzzOutcome {
  bool passed = false;   ///< ok or unstable with a reason, finite, mass kept, in budget
  std::string status;    ///< "ok", "unstable", "timeout", "crash", "hang", "refused", ...
  std::string problem;   ///< why it did not pass ("" when it did)
  std::string reason;    ///< the solver's reason for an unstable run
  double wall_s = 0;     ///< the child's wall time (s)
  long steps = 0;        ///< time steps run
  double particles = 0;  ///< fluid + wall + body particles
  long leaked = 0;       ///< fluid particles that crossed a wall (reported, a finding)
};

/// Runs a scene in a forked child on `threads` threads with a hard limit of `limit_s` wall
/// seconds (its own time.max_wall_s is its budget; past the limit the child is killed: a hang).
FuzzOutcome run_in_child(const nlohmann::json& scene, int threads, double limit_s);

/// Simplifies a failing scene one step at a time (drop the mooring, the shelter, obstacles, a
/// column, the throw velocities; default CFL, h and precision; coarser dp; half the time),
/// keeping each step that still fails with the same status; at most `max_runs` re-runs.
nlohmann::json shrink(const nlohmann::json& scene, const FuzzOutcome& failure, int threads,
                      double limit_s, int max_runs = 30);

}  // namespace shelter::fuzz
