#include "effects/effect.h"

namespace shelter {

const char* stage_name(Stage stage) {
  switch (stage) {
    case kStageAdvance:
      return "Advance";
    case kStagePreForce:
      return "PreForce";
    case kStageForce:
      return "Force";
    case kStageCorrect:
      return "Correct";
    case kStagePostStep:
      return "PostStep";
    case kStageInit:
      return "init";
  }
  return "?";
}

unsigned Effect::stages() const {
  unsigned mask = 0;
  for (const StageAccess& a : access())
    if (a.stage != kStageInit) mask |= a.stage;
  return mask;
}

}  // namespace shelter
