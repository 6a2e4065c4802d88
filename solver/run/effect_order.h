#pragma once
/// The run order of a pipeline's effects, built from what each declares it reads, writes and
/// adds to (Effect::access, docs/solver.md "Effect order").
#include <vector>

#include "effects/effect.h"

namespace shelter {

/// For each phase (stage bit index 0..4, then init at kStageCount), the indices into `effects`
/// of those that run in it, in order: in every phase a field's writer runs before the effects
/// that add to it, and those before the ones that read it; ties keep the order of `effects`.
/// Throws std::logic_error, naming the effect, the stage and the field, when a field read or
/// added to has no writer in the pipeline and is not initial state (field::kInitial), when two
/// effects write one field in one phase, when the declarations form a cycle, or when the
/// series columns named in init would not line up with the values appended in PostStep.
std::vector<std::vector<std::size_t>> order_effects(const std::vector<const Effect*>& effects);

/// Index (0..kPhaseCount-1) of a stage or init in the result of order_effects.
int phase_index(Stage stage);

}  // namespace shelter
