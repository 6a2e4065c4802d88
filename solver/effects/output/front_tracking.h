#pragma once
/// Records front_x, the leading edge of the fluid in +x ignoring isolated spray:
/// the largest x of a fluid particle with at least 4 fluid neighbours within 2h.
#include "effects/effect.h"

namespace shelter {

/// Appends front_x to every sampled series row.
class FrontTracking : public Effect {
 public:
  std::string name() const override { return "front_tracking"; }
  std::vector<StageAccess> access() const override;
  void init(SimState& st) override { st.series_names.push_back("front_x"); }
  void run(Stage stage, SimState& st) override;
  /// Neighbours a particle needs to count as part of the water body.
  static constexpr int kMinNeighbours = 4;
};

}  // namespace shelter
