#pragma once
/// The one list of every effect the solver has: a plain table of
/// {name, needed(scene) with its reason, make(scene)}. No macros, no self-registration.
#include <memory>
#include <string>
#include <vector>

#include "effects/effect.h"
#include "run/run_options.h"

namespace shelter {

/// Whether an effect is needed, and why (or why not).
struct Need {
  bool needed = false;  ///< build it?
  std::string reason;   ///< shown in the summary for skipped effects
};

/// One row of the registry.
struct EffectEntry {
  const char* name;                                    ///< registry name
  Need (*needed)(const RunContext&);                   ///< decides from the scene and options
  std::unique_ptr<Effect> (*make)(const RunContext&);  ///< builds the effect
};

/// Every effect; within a stage they run in this order where their declared access
/// (Effect::access) does not force another (run/effect_order.h).
const std::vector<EffectEntry>& effect_registry();

}  // namespace shelter
