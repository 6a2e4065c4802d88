#pragma once
/// The base of every effect in the time-step pipeline: the stages it runs in, the state it
/// reads, writes and adds to, and the metrics it reports.
#include <map>
#include <string>
#include <vector>

#include "core/pair_terms.h"
#include "core/sim_state.h"

namespace shelter {

/// Stages of one time step, in the order the pipeline runs them.
enum Stage : unsigned {
  kStageAdvance = 1u << 0,   ///< kick and drift of the integrator
  kStagePreForce = 1u << 1,  ///< outflow, neighbour grid, boundary pressure
  kStageForce = 1u << 2,     ///< fluid forces and density rates
  kStageCorrect = 1u << 3,   ///< second half-kick, dt for the next step
  kStagePostStep = 1u << 4,  ///< gauges, output, health checks
  kStageInit = 1u << 5,      ///< Effect::init, once before the first step (not a step stage)
};

/// Number of stages of a step (kStageInit not counted).
constexpr int kStageCount = 5;

/// Number of phases an effect can declare access for: the step's stages and init.
constexpr int kPhaseCount = kStageCount + 1;

/// "Advance", "PreForce", "Force", "Correct", "PostStep" or "init".
const char* stage_name(Stage stage);

/// What an effect does to SimState in one stage: field names of effects/state_fields.h.
struct StageAccess {
  Stage stage;                      ///< the stage (or kStageInit)
  std::vector<std::string> reads;   ///< fields it reads (after their writer and adders)
  std::vector<std::string> writes;  ///< fields it sets or overwrites
  std::vector<std::string> adds;    ///< fields it changes in place, after their writer
};

/// One physics or output effect: built only when the scene needs it.
class Effect {
 public:
  virtual ~Effect() = default;
  /// Registry name, e.g. "pressure_wcsph".
  virtual std::string name() const = 0;
  /// What it reads, writes and adds to, per stage it runs in (and in init); empty for an
  /// effect evaluated inside another's loop (its host declares the loop's access).
  virtual std::vector<StageAccess> access() const = 0;
  /// Bit mask of the step stages this effect runs in: those access() names.
  unsigned stages() const;
  /// Called once before the first step, after all effects exist.
  virtual void init(SimState&) {}
  /// Work of one stage.
  virtual void run(Stage, SimState&) {}
  /// Called once after the last step (also when the run ends early).
  virtual void finish(SimState&) {}
  /// Adds this effect's summary metrics, computed from the sampled series.
  virtual void add_metrics(const SimState&, std::map<std::string, double>&) const {}
  /// The most memory this effect's own storage held over the run (its lists, matrices and
  /// buffers; the particles' fields are counted apart), in bytes.
  virtual std::size_t bytes_held() const { return 0; }
  /// For effects evaluated inside the fluid pair loop: adds their coefficients.
  virtual void add_pair_terms(PairTerms&) const {}
  /// The effects whose loop can evaluate this one (empty when it runs on its own); it is built
  /// only when one of them is.
  virtual std::vector<std::string> hosts() const { return {}; }
  /// Receives the pair terms collected from all effects (only the pair-loop owner uses them).
  virtual void bind_pair_terms(const PairTerms&) {}
  /// Called once with every effect of the pipeline, to find the ones it works with.
  virtual void connect(const std::vector<Effect*>&) {}
};

}  // namespace shelter
